#pragma once
// Scenario files: YAML text → a validated, plain-data ScenarioSpec.
//
// The loader only parses and validates; it builds no robot, behavior or
// automaton. Another layer turns the spec into a simulation. Every key, its
// unit, default and allowed range is documented in docs/scenarios.md.
//
// Guarantees:
//  - Validation is complete before anything runs: a spec returned by
//    load_scenario_file() / parse_scenario() has every number finite and in
//    its documented range, every coordinate within ±kMaxCoordinate, every name
//    defined and unique, no reference cycle (compose, follower chains), every
//    set a non-empty polytope built by the geometry layer, every composition's
//    static sets and time windows with a non-empty intersection (Def. 6), and
//    the run within its resource limits (robot-samples, robots, facets,
//    estimated output size).
//  - Bad input throws one ScenarioError, for the first fault found, formatted
//        FILE:LINE:COLUMN: <what is wrong>; <what is allowed>
//    LINE and COLUMN are 1-based; the message names the element by its path
//    in the file ("behaviors.careful.compose[1]", "robots[2].model.v_max").
//  - Refused before any value is read: unreadable files, files larger than
//    16 MiB, invalid UTF-8 or binary data, tab characters, YAML syntax errors,
//    duplicate keys (which yaml-cpp itself accepts silently), nesting deeper
//    than 64 levels, more than one YAML document, tags, alias expansion beyond
//    10⁶ nodes.
//  - Deterministic: the spec lists sets, behaviors, robots and intruders in
//    file order.
//
// Frames and units follow DESIGN.md point 9: SI units, world frame with θ
// counter-clockwise from the x axis.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "viabot/core/error.hpp"
#include "viabot/core/numeric.hpp"
#include "viabot/geometry/polytope.hpp"
#include "viabot/io/heap_optional.hpp"

namespace viabot::io {

/// A place in a file; line and column are 1-based (0 = unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  /// "FILE:LINE:COLUMN".
  std::string to_string() const;
};

/// A scenario (or a file it references) is invalid. what() is the full
/// formatted message "FILE:LINE:COLUMN: message"; message() is the part after
/// the location.
class ScenarioError : public InputError {
 public:
  ScenarioError(SourceLocation where, const std::string& message);
  const std::string& file() const { return where_.file; }
  int line() const { return where_.line; }
  int column() const { return where_.column; }
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

/// Resource limits, enforced at load time (issue 4). Precedence: these
/// defaults, then the file's `limits:` mapping, then LoadOptions overrides
/// (the command line).
struct Limits {
  static constexpr std::int64_t kDefaultMaxSamples = 50'000'000;
  static constexpr std::int64_t kDefaultMaxRobots = 10'000;
  static constexpr std::int64_t kDefaultMaxFacets = 4'096;
  static constexpr std::int64_t kDefaultMaxOutputBytes = 10'000'000'000;
  /// Bytes one trajectory.csv row is estimated to take (six numbers at 17
  /// significant digits plus mode and behavior), used to check
  /// max_output_bytes before running.
  static constexpr std::int64_t kEstimatedBytesPerSample = 160;

  /// Largest robots × samples_per_robot: the robot-samples simulated,
  /// however many are recorded (it bounds the run's work).
  std::int64_t max_samples = kDefaultMaxSamples;
  /// Largest number of robots.
  std::int64_t max_robots = kDefaultMaxRobots;
  /// Largest number of facets, vertices or rows in one set or obstacle, and
  /// of waypoints, slots or obstacles in one behavior.
  std::int64_t max_facets = kDefaultMaxFacets;
  /// Largest estimated size of the outputs, in bytes: the trajectory rows
  /// that will be written (LoadOptions::record_every and trajectory) ×
  /// kEstimatedBytesPerSample. The output writer enforces it again on the
  /// real size.
  std::int64_t max_output_bytes = kDefaultMaxOutputBytes;
};

/// How the loader is called.
struct LoadOptions {
  /// Overrides of the file's limits (e.g. from the command line).
  std::optional<std::int64_t> max_samples;
  std::optional<std::int64_t> max_robots;
  std::optional<std::int64_t> max_facets;
  std::optional<std::int64_t> max_output_bytes;
  /// Directory relative `trajectory_file` paths are resolved against. Empty:
  /// the scenario file's directory (the current directory for parse_scenario
  /// with a bare name).
  std::filesystem::path base_directory;
  /// If false, a `trajectory_file` is refused instead of read (for fuzzing).
  bool allow_external_files = true;
  /// The trajectory rows the run will write, for the max_output_bytes
  /// estimate: every `record_every`-th sample (≥ 1) and the last, or none
  /// when `trajectory` is false. The defaults are every sample.
  std::int64_t record_every = 1;
  bool trajectory = true;
};

// ---------------------------------------------------------------- sets ----

/// `polygon`: the regular polygon inscribed in the circle of `radius` about
/// `center`, vertex k at center + radius·(cos a_k, sin a_k),
/// a_k = 2πk/facets + rotation.
struct PolygonShape {
  int facets = 0;          ///< 3 ≤ facets ≤ limits.max_facets
  double radius = 0.0;     ///< m, > 0
  Vector2 center = Vector2::Zero();  ///< m, default (0, 0)
  double rotation = 0.0;   ///< rad, default 0
};
/// `vertices`: the convex hull of the points (≥ 3, not all collinear).
struct VerticesShape {
  std::vector<Vector2> points;  ///< m, as written
};
/// `halfplanes`: rows (a1, a2, b) meaning a1·x + a2·y ≤ b; no rows is the
/// whole plane.
struct HalfplanesShape {
  std::vector<Eigen::Vector3d> rows;  ///< as written (not normalized)
};
/// `box`: the axis-aligned box min ≤ (x, y) ≤ max, min < max componentwise.
struct BoxShape {
  Vector2 min = Vector2::Zero();
  Vector2 max = Vector2::Zero();
};
using SetShape = std::variant<PolygonShape, VerticesShape, HalfplanesShape, BoxShape>;

/// A viable set C (Def. 2) as written, and the polytope it denotes.
struct SetSpec {
  std::string name;   ///< name under `sets:`; empty for a set written inline
  SetShape shape;
  bool hard = false;  ///< `hard: true`: enforced in both modes (DESIGN.md point 10)
  /// The set, built by the geometry layer from `shape` and known non-empty.
  Polytope polytope;
  SourceLocation where;
};

// ------------------------------------------------------------ profiles ----

/// A velocity profile p(t, q) (Eq. (5)) as written. A tree: `sum` has one or
/// more terms, `scale` exactly one.
struct ProfileSpec {
  enum class Kind {
    kZero,      ///< p = 0 (the null profile)
    kForward,   ///< p = R(q)[1 0 0]' (Eq. (17))
    kTurnLeft,  ///< p = R(q)[0 0 1]' (Eq. (17))
    kConstant,  ///< p = constant, world frame [ẋ ẏ θ̇]
    kGoto,      ///< p = [s·ê, gain·wrap(β − θ)] toward `point` (DESIGN.md point 11)
    kSum,       ///< p = Σ terms (Eq. (16)); `elliptic` is {sum: [forward, turn_left]}
    kScale,     ///< p = factor · terms[0]
  };
  Kind kind = Kind::kZero;
  Eigen::Vector3d constant = Eigen::Vector3d::Zero();  ///< kConstant: m/s, m/s, rad/s
  Vector2 point = Vector2::Zero();  ///< kGoto: goal, m
  double speed = 0.0;               ///< kGoto: m/s, > 0
  double gain = 1.0;                ///< kGoto: heading gain k, 1/s, > 0, default 1
  double slow_radius = 0.1;         ///< kGoto: m, > 0, speed reduced within it, default 0.1
  double factor = 1.0;              ///< kScale: dimensionless
  std::vector<ProfileSpec> terms;   ///< kSum, kScale
  SourceLocation where;
};

// ----------------------------------------------------------- behaviors ----

/// A time window τ = [t0, t1] (Def. 2), s, 0 ≤ t0 < t1.
struct TimeWindow {
  double t0 = 0.0;
  double t1 = 0.0;
};

/// {set, profile, window, hard_set}: the paper's behavior ⟨C_τ, p, Γ⟩.
/// The sets are held on the heap (HeapOptional): most behaviors have none,
/// and every composition that names one holds a copy of it.
struct BasicBehavior {
  HeapOptional<SetSpec> set;        ///< absent: the whole plane
  ProfileSpec profile;              ///< absent: zero
  std::optional<TimeWindow> window; ///< absent: always
  HeapOptional<SetSpec> hard_set;   ///< extra hard constraint (point 10)
};

struct BehaviorSpec;

/// {compose: [names...]} (Def. 6), with the named behaviors resolved, in the
/// order written. Non-empty; no cycles; the static sets and windows of the
/// flattened parts intersect.
struct ComposeBehavior {
  std::vector<std::string> names;
  std::vector<BehaviorSpec> parts;
};

/// A convex polygonal obstacle: the hull of its vertices.
struct ObstaclePolygon {
  std::vector<Vector2> vertices;  ///< as written, m
  Polytope polytope;              ///< their convex hull
};

/// {obstacle_avoidance: ...} (DESIGN.md point 7): the set of half-planes
/// excluding each obstacle's safety region, for obstacles within
/// safety_distance + width of the robot. Hard. Null profile.
struct ObstacleAvoidanceBehavior {
  std::vector<Vector2> points;          ///< point obstacles, m
  std::vector<ObstaclePolygon> polygons;
  double safety_distance = 0.0;         ///< m, > 0
  double width = 0.0;                   ///< m, > 0
};

/// {avoid_robots: ...}: other robots' safety disks of `radius` excluded when
/// within `range`. Hard. Its profile is liveness only (AvoidRobotsTask in the
/// sim layer, whose defaults the three gains repeat: the app layer checks
/// that they agree).
struct AvoidRobotsBehavior {
  double radius = 0.0;       ///< m, > 0
  double range = 0.0;        ///< m, > 2·radius
  double pass_gain = 4.0;    ///< rad/s, ≥ 0: the largest escape turn
  double yield_gain = 0.3;   ///< m/s, ≥ 0: the largest braking
  double slide_speed = 1.5;  ///< m/s, ≥ 0: the largest drive along the escape heading
};

/// {follow: ...} (DESIGN.md point 8). `set` is in the slot frame: origin at
/// leader + R(θ_L)·offset, axes of the leader. The profile is the slot's
/// motion, plus `profile` if given.
struct FollowBehavior {
  std::string leader;                 ///< a robot's name, not the follower's own
  Vector2 offset = Vector2::Zero();   ///< m, leader frame
  SetSpec set;                        ///< slot frame
  double delay = 0.0;                 ///< s, ≥ 0, link delay of the leader's state
  HeapOptional<ProfileSpec> profile;  ///< added to the slot motion
  SourceLocation leader_where;
};

/// {patrol: ...}: a corridor of `width` along each leg of the route.
struct PatrolBehavior {
  std::vector<Vector2> waypoints;  ///< m, ≥ 2, consecutive ones distinct
  bool closed = true;              ///< last → first is a leg too
  double width = 0.0;              ///< m, > 0, corridor width
  double speed = 0.0;              ///< m/s, > 0
  double tolerance = 0.0;          ///< m, > 0, "visited" radius; default width/2
};

/// {intercept: ...}: sets around the estimate of an intruder.
struct InterceptBehavior {
  std::string intruder;       ///< an intruder's name
  std::vector<Vector2> slots; ///< offsets from the estimate, m; empty: one slot at it
  double radius = 0.0;        ///< m, > 0, radius of each slot's polygon
  int facets = 8;             ///< 3 ≤ facets ≤ limits.max_facets
  SourceLocation intruder_where;
};

struct BehaviorSpec {
  using Kind = std::variant<BasicBehavior, ComposeBehavior, ObstacleAvoidanceBehavior,
                            AvoidRobotsBehavior, FollowBehavior, PatrolBehavior, InterceptBehavior>;
  std::string name;  ///< name under `behaviors:`; empty when written inline
  Kind kind;
  SourceLocation where;
};

// -------------------------------------------------------------- robots ----

/// Unicycle (Eq. (11)), U = [0, v_max] × w_scale·[−w_max, w_max] (Eq. (12)).
struct UnicycleModelSpec {
  double v_max = 0.0;    ///< m/s, (0, 1000]
  double w_max = 0.0;    ///< rad/s, (0, 1000]
  double w_scale = 0.5;  ///< (0, 1], default 0.5 as Eq. (12)
  auto operator<=>(const UnicycleModelSpec&) const = default;
};
/// Car-like: forward speed in [0, v_max], turning radius ≥ r_min.
struct CarModelSpec {
  double v_max = 0.0;  ///< m/s, (0, 1000]
  double r_min = 0.0;  ///< m, (0, 1e6]
  auto operator<=>(const CarModelSpec&) const = default;
};
using ModelSpec = std::variant<UnicycleModelSpec, CarModelSpec>;

struct RobotSpec {
  std::string name;  ///< unique among robots and intruders
  ModelSpec model;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< x [m], y [m], θ [rad]
  BehaviorSpec behavior;  ///< resolved (named or inline)
  SourceLocation where;
};

/// A scripted intruder: either waypoints at a constant speed, or a
/// trajectory file of samples (t, x, y) interpolated linearly.
struct IntruderSpec {
  std::string name;
  std::vector<Vector2> waypoints;  ///< m; empty iff trajectory_file is used
  double speed = 0.0;              ///< m/s, > 0 when there are ≥ 2 waypoints
  bool loop = false;               ///< back to the first waypoint and on
  std::filesystem::path trajectory_file;  ///< resolved path; empty if waypoints
  std::vector<Eigen::Vector3d> trajectory; ///< (t [s], x [m], y [m]), t strictly increasing
  SourceLocation where;
};

/// How the interceptors see intruders: estimates every `period`, with
/// Gaussian noise of std dev `noise`, and a set inflated by
/// `uncertainty_radius`.
struct SensingSpec {
  double period = 0.0;              ///< s, > 0; default supervisor_period
  double noise = 0.0;               ///< m, ≥ 0, default 0
  double uncertainty_radius = 0.0;  ///< m, ≥ 0, default 3·noise
};

/// The paper's remedy for the trivial trajectory (DESIGN.md point 5).
struct RemedySpec {
  bool enabled = false;
  double stuck_time = 1.0;  ///< s, > 0
};

/// A condition worth telling the user that does not make the file invalid.
struct ScenarioWarning {
  SourceLocation where;
  std::string message;
  /// "FILE:LINE:COLUMN: warning: message".
  std::string to_string() const;
};

struct ScenarioSpec {
  std::string file;         ///< as given to the loader
  std::string description;  ///< optional free text
  double dt = 0.0;          ///< s, control period
  double duration = 0.0;    ///< s
  std::uint64_t seed = 0;   ///< default 0
  double supervisor_period = 0.0;  ///< s, a multiple of dt; default dt
  Limits limits;            ///< effective limits
  std::vector<SetSpec> sets;            ///< named sets, file order
  std::vector<BehaviorSpec> behaviors;  ///< named behaviors, file order, resolved
  std::vector<RobotSpec> robots;        ///< ≥ 1
  std::vector<IntruderSpec> intruders;
  SensingSpec sensing;
  RemedySpec remedy;
  std::vector<ScenarioWarning> warnings;
  /// Samples per robot: steps + 1, steps = ceil(duration / dt).
  std::int64_t samples_per_robot = 0;

  const SetSpec* find_set(std::string_view name) const;
  const BehaviorSpec* find_behavior(std::string_view name) const;
  const RobotSpec* find_robot(std::string_view name) const;
  const IntruderSpec* find_intruder(std::string_view name) const;
};

/// Reads and validates a scenario file. Throws ScenarioError (also for a file
/// that cannot be read).
ScenarioSpec load_scenario_file(const std::filesystem::path& path, const LoadOptions& options = {});

/// Validates scenario text; `file_name` is used in messages and, unless
/// options.base_directory is set, to resolve relative trajectory files.
ScenarioSpec parse_scenario(std::string_view text, const std::string& file_name,
                            const LoadOptions& options = {});

}  // namespace viabot::io
