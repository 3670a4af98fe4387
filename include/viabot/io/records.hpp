#pragma once
// The records of a run's output folder, as plain values. The simulator fills
// them; the writers of output_writer.hpp put them on disk and the readers of
// output_reader.hpp give them back bit for bit (doubles are written with 17
// significant digits, which round-trips every finite IEEE-754 double).
//
// Units are SI and the frame is the world frame of DESIGN.md point 9: x, y in
// metres, θ in radians counter-clockwise from the world x axis, v in m/s, ω in
// rad/s, t in seconds from the start of the run.
//
// No record may hold a NaN or an infinity: the writers refuse them
// (NonFiniteValueError) rather than put garbage in a file.
#include <array>
#include <string>
#include <vector>

#include "viabot/core/numeric.hpp"

namespace viabot {

/// One row of trajectory.csv: robot `robot` at sample time t, with the input
/// (v, ω) held from t until its next sample (DESIGN.md, "trajectory.csv").
struct TrajectoryRow {
  /// The behavior automaton's discrete state, Eq. (8): z0 viable, z1 not viable.
  enum class Mode { kViable, kNotViable };

  double t = 0.0;
  std::string robot;
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  double v = 0.0;
  double w = 0.0;
  Mode mode = Mode::kViable;
  std::string behavior;

  bool operator==(const TrajectoryRow&) const = default;
};

/// "viable" or "not_viable", the words of trajectory.csv.
const char* to_string(TrajectoryRow::Mode mode);

/// One row of events.csv. `kind` is a short machine word chosen by the
/// simulator (e.g. "mode_switch"); `detail` is free text, quoted in the file
/// when it needs to be (RFC 4180), so it may hold commas, quotes and newlines.
struct EventRow {
  double t = 0.0;
  std::string robot;
  std::string kind;
  std::string detail;

  bool operator==(const EventRow&) const = default;
};

/// Soft sets are the task (the automaton's mode refers to them), hard sets are
/// safety and hold in both modes (DESIGN.md point 10).
enum class SetRole { kSoft, kHard };
/// "soft" or "hard".
const char* to_string(SetRole role);

/// An axis-aligned box [x_min, x_max] × [y_min, y_max] in metres.
struct Box2 {
  double x_min = 0.0;
  double y_min = 0.0;
  double x_max = 0.0;
  double y_max = 0.0;

  bool operator==(const Box2&) const = default;
};

/// One set a robot used, as the polygon to draw, and the time it was set.
/// A snapshot holds from `t` until the next snapshot with the same
/// (robot, behavior, role); several snapshots of one key are a moving set.
///
/// Drawing box: an unbounded set (a half-plane of obstacle avoidance, the
/// whole plane) cannot be drawn as it is. Its `vertices` are those of
/// C ∩ `clip` and `unbounded` is true; `clip` is the box it was clipped to.
/// The simulator picks the box; the convention is the scenario's content
/// (starts, sets, obstacles, waypoints) grown by its larger side on every side,
/// so that the clipping edges lie outside any sensible view, and kept within
/// |c| <= kMaxCoordinate. Edges of the
/// polygon that lie on `clip` are not facets of C, and plots do not stroke them.
/// For a bounded set `clip` is ignored (written as zeros).
struct SetSnapshot {
  std::string robot;
  std::string behavior;
  SetRole role = SetRole::kSoft;
  double t = 0.0;
  std::vector<Vector2> vertices;  ///< counter-clockwise, no repeats; may be empty
  bool unbounded = false;
  Box2 clip;

  bool operator==(const SetSnapshot&) const = default;
};

/// A point obstacle of the paper (Sec. 4.3) with its safety distance [m].
struct PointObstacle {
  Vector2 center = Vector2::Zero();
  double safety_distance = 0.0;

  bool operator==(const PointObstacle&) const = default;
};

/// A convex polygonal obstacle (a wall, a box), vertices counter-clockwise.
struct PolygonObstacle {
  std::vector<Vector2> vertices;
  double safety_distance = 0.0;

  bool operator==(const PolygonObstacle&) const = default;
};

/// A patrol route: waypoints in the order they are visited.
struct WaypointRoute {
  std::string robot;  ///< who patrols it (may be empty)
  std::vector<Vector2> waypoints;
  bool closed = false;          ///< the last leg returns to the first waypoint
  double corridor_width = 0.0;  ///< full width of each leg's corridor [m]; 0: not drawn

  bool operator==(const WaypointRoute&) const = default;
};

/// A position at a time.
struct TimedPoint {
  double t = 0.0;
  Vector2 p = Vector2::Zero();

  bool operator==(const TimedPoint&) const = default;
};

/// An estimate of the intruder's position and the radius of its uncertainty [m].
struct IntruderEstimate {
  double t = 0.0;
  Vector2 p = Vector2::Zero();
  double radius = 0.0;

  bool operator==(const IntruderEstimate&) const = default;
};

/// The intruder of interception: its true path (which viabot's robots never
/// see) and the estimates they were given.
struct IntruderTrack {
  std::string name;
  std::vector<TimedPoint> path;
  std::vector<IntruderEstimate> estimates;

  bool operator==(const IntruderTrack&) const = default;
};

/// Leader–follower pairs, drawn as thin links at sampled instants (the
/// "relative distance" lines of the paper's Fig. 6).
struct FormationLink {
  std::string leader;
  std::string follower;

  bool operator==(const FormationLink&) const = default;
};

/// What the scene holds besides the robots and their sets. Written into
/// sets.json under "scene" (and optionally as scene.json, see
/// output_writer.hpp) so that `viabot plot DIR` can redraw it.
struct SceneOverlay {
  std::vector<PointObstacle> point_obstacles;
  std::vector<PolygonObstacle> polygon_obstacles;
  std::vector<WaypointRoute> routes;
  std::vector<IntruderTrack> intruders;
  std::vector<FormationLink> formation_links;

  bool operator==(const SceneOverlay&) const = default;
};

}  // namespace viabot
