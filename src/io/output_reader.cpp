#include "viabot/io/output_reader.hpp"

#include <cmath>
#include <optional>
#include <string_view>
#include <system_error>

#include "output_format.hpp"
#include "viabot/core/format.hpp"
#include "viabot/core/numeric.hpp"
#include "viabot/io/output_writer.hpp"

namespace viabot {
namespace fs = std::filesystem;
using output_format::CsvRecord;
using output_format::parse_double;

namespace {

// The coordinate ranges of what viabot writes, so that a file read back
// holds nothing a run could not have made (a tampered or foreign file would
// otherwise reach the plot, whose drawing library fails on values near the
// largest double with a message of its own, and draws unreadable axes well
// before that).
//
// A robot's position: within kMaxCoordinate plus the micrometre of rounding
// a step may add (Simulation stops a run whose robot goes farther:
// simulation.cpp, the same bound).
constexpr double kMaxRobotCoordinate = kMaxCoordinate + 1e-6;
// An unbounded set is written as its part within its clip box, the drawing
// box, which the scenario builder keeps within kMaxCoordinate: the box's
// corners are within it exactly, the vertices to rounding.
constexpr double kMaxClipCoordinate = kMaxCoordinate;
constexpr double kMaxClippedVertex = kMaxCoordinate + 1e-6;
// A bounded set's vertex is the crossing of two of its edges, and a set's
// edges lie within kMaxCoordinate of the origin, but two edges at a sharp
// corner cross farther: a valid scenario's set of half-planes reaches
// 5e17 m. Polytope::vertices_2d() takes two edges as parallel when the sine
// of their angle is at most kEps, so a crossing lies within
// 2·kMaxCoordinate/kEps + kMaxCoordinate ≈ 9.007e21 m; 1e22 is above that.
constexpr double kMaxBoundedSetVertex = 1e22;
static_assert(kMaxBoundedSetVertex > kMaxCoordinate + 2.0 * kMaxCoordinate / kEps);

// "|x| <= 1000000.000001 m".
std::string at_most(std::string_view what, std::string_view limit) {
  // Built piecewise: GCC 12 warns falsely (-Wrestrict) on the one-line
  // concatenation once this is inlined into the scene's checks.
  std::string text = "|";
  text += what;
  text += "| <= ";
  text += limit;
  text += " m";
  return text;
}
// The limits as the messages write them (each reads back as the limit).
constexpr std::string_view kMaxRobotCoordinateText = "1000000.000001";
constexpr std::string_view kMaxCoordinateText = "1e6";
constexpr std::string_view kMaxBoundedSetVertexText = "1e22";

void check_robot_coordinate(double v, const std::string& text, const std::string& file, int line,
                            std::string_view field) {
  if (std::abs(v) <= kMaxRobotCoordinate) return;
  throw OutputError(file + ":" + std::to_string(line) + ": field '" + std::string(field) + "' is '" + text +
                    "', beyond the coordinate range; allowed: " + at_most(field, kMaxRobotCoordinateText) +
                    " (kMaxCoordinate = 1e6 m, and 1e-6 m of rounding a robot's step may add)");
}

// A set's clip box and vertices against the ranges above; `where` is
// "FILE: set K (robot 'R', behavior 'B')".
void check_set_coordinates(const SetSnapshot& s, const std::string& where) {
  const double clip[] = {s.clip.x_min, s.clip.y_min, s.clip.x_max, s.clip.y_max};
  for (int k = 0; k < 4; ++k) {
    if (std::abs(clip[k]) <= kMaxClipCoordinate) continue;
    throw OutputError(where + ": 'clip'[" + std::to_string(k) + "] is " + format_exact(clip[k]) +
                      ", beyond the coordinate range; allowed: " + at_most("value", kMaxCoordinateText) +
                      " (kMaxCoordinate: the drawing box an unbounded set is clipped to lies within it)");
  }
  const double limit = s.unbounded ? kMaxClippedVertex : kMaxBoundedSetVertex;
  const std::string_view limit_text = s.unbounded ? kMaxRobotCoordinateText : kMaxBoundedSetVertexText;
  for (std::size_t i = 0; i < s.vertices.size(); ++i) {
    for (int k = 0; k < 2; ++k) {
      const double v = s.vertices[i][k];
      if (std::abs(v) <= limit) continue;
      throw OutputError(
          where + ": 'vertices'[" + std::to_string(i) + "][" + std::to_string(k) + "] is " + format_exact(v) +
          ", beyond what a set of viabot's can reach; allowed: " + at_most(k == 0 ? "x" : "y", limit_text) +
          (s.unbounded ? " for an unbounded set (its part within its clip box, which lies within kMaxCoordinate "
                         "= 1e6 m, and 1e-6 m of rounding)"
                       : " for a bounded set (the farthest that two of its edges, each within kMaxCoordinate = "
                         "1e6 m of the origin, can cross)"));
    }
  }
}

// The scene (scene_from_json's overlay, in sets.json or a user's
// scene.json) holds what the scenario gave, which the loader keeps within
// kMaxCoordinate, and what a run computed from it:
//  - an intruder's true position interpolates its waypoints (to the
//    micrometre of rounding, as a robot's);
//  - an estimate is that position plus noise·(z0, z1), with noise <=
//    kMaxCoordinate and each z at most sqrt(-2 ln 2^-53) < 8.58 in size
//    (counter_normal_pair: its uniform 1 - u is at least 2^-53), so
//    within 9.58e6 m; 1e7 is above that;
//  - an estimate's radius is 3·noise.
constexpr double kMaxEstimateCoordinate = 1e7;
static_assert(kMaxEstimateCoordinate > kMaxCoordinate + 8.58 * kMaxCoordinate);
constexpr double kMaxEstimateRadius = 3.0 * kMaxCoordinate;

// Checks of the scene's values. The names in a refusal are built only when
// one is thrown: a run's scene holds an estimate per sensing instant.
class SceneChecks {
 public:
  explicit SceneChecks(const std::string& where) : where_(where) {}

  // Both coordinates of `p`, LIST[i]'s MEMBER[j] (its x at tuple index
  // `first`: 1 after a time), within ±limit.
  void point(const Vector2& p, double limit, std::string_view limit_text, const char* list, std::size_t i,
             const char* member, std::size_t j, int first, std::string_view why) const {
    for (int c = 0; c < 2; ++c) {
      if (std::abs(p[c]) <= limit) continue;
      refuse(p[c], at_most("value", limit_text), list, i,
             std::string(member) + "[" + std::to_string(j) + "][" + std::to_string(first + c) + "]", why);
    }
  }
  // A point a scenario gave (an obstacle's, a route's), MEMBER[j].
  void scenario_point(const Vector2& p, const char* list, std::size_t i, const char* member, std::size_t j) const {
    point(p, kMaxCoordinate, kMaxCoordinateText, list, i, member, j, 0,
          "kMaxCoordinate: a scenario's points lie within it");
  }
  void scenario_points(const std::vector<Vector2>& ps, const char* list, std::size_t i, const char* member) const {
    for (std::size_t j = 0; j < ps.size(); ++j) scenario_point(ps[j], list, i, member, j);
  }
  // A length in [0, hi]: LIST[i]'s MEMBER, or with a tuple index j its
  // MEMBER[j][element].
  void length(double v, double hi, std::string_view hi_text, const char* list, std::size_t i, const char* member,
              std::string_view why, std::optional<std::size_t> j = std::nullopt, int element = 0) const {
    if (v >= 0.0 && v <= hi) return;
    std::string allowed = "0 <= value <= ";
    allowed += hi_text;
    allowed += " m";
    std::string name = member;
    if (j) name += "[" + std::to_string(*j) + "][" + std::to_string(element) + "]";
    refuse(v, allowed, list, i, name, why);
  }
  void distance(double v, const char* list, std::size_t i, const char* member) const {
    length(v, kMaxCoordinate, kMaxCoordinateText, list, i, member,
           "a scenario's distances are at most kMaxCoordinate");
  }

 private:
  [[noreturn]] void refuse(double v, const std::string& allowed, const char* list, std::size_t i,
                           const std::string& member, std::string_view why) const {
    throw OutputError(where_ + ": " + list + "[" + std::to_string(i) + "]: " + member + " is " + format_exact(v) +
                      ", beyond what a run of viabot's writes there; allowed: " + allowed + " (" +
                      std::string(why) + ")");
  }
  const std::string& where_;
};

// `where` is "FILE: scene" for sets.json, "FILE" for scene.json.
void check_scene_coordinates(const SceneOverlay& scene, const std::string& where) {
  const SceneChecks check(where);
  for (std::size_t i = 0; i < scene.point_obstacles.size(); ++i) {
    const PointObstacle& o = scene.point_obstacles[i];
    check.scenario_point(o.center, "point_obstacles", i, "'center'", 0);
    check.distance(o.safety_distance, "point_obstacles", i, "'safety_distance'");
  }
  for (std::size_t i = 0; i < scene.polygon_obstacles.size(); ++i) {
    check.scenario_points(scene.polygon_obstacles[i].vertices, "polygon_obstacles", i, "'vertices'");
    check.distance(scene.polygon_obstacles[i].safety_distance, "polygon_obstacles", i, "'safety_distance'");
  }
  for (std::size_t i = 0; i < scene.routes.size(); ++i) {
    check.scenario_points(scene.routes[i].waypoints, "routes", i, "'waypoints'");
    check.distance(scene.routes[i].corridor_width, "routes", i, "'corridor_width'");
  }
  for (std::size_t i = 0; i < scene.intruders.size(); ++i) {
    const IntruderTrack& track = scene.intruders[i];
    for (std::size_t k = 0; k < track.path.size(); ++k)
      check.point(track.path[k].p, kMaxRobotCoordinate, kMaxRobotCoordinateText, "intruders", i, "'path'", k, 1,
                  "an intruder's waypoints lie within kMaxCoordinate = 1e6 m, and 1e-6 m of rounding");
    for (std::size_t k = 0; k < track.estimates.size(); ++k) {
      const IntruderEstimate& e = track.estimates[k];
      check.point(e.p, kMaxEstimateCoordinate, "1e7", "intruders", i, "'estimates'", k, 1,
                  "an intruder's position within kMaxCoordinate = 1e6 m plus the sensing noise, at most "
                  "kMaxCoordinate times a normal draw below 8.58");
      check.length(e.radius, kMaxEstimateRadius, "3e6", "intruders", i, "'estimates'",
                   "3 times the sensing noise, which is at most kMaxCoordinate = 1e6 m", k, 3);
    }
  }
}

std::vector<CsvRecord> read_csv(const fs::path& file, std::string_view header, std::size_t fields) {
  const std::string name = file.string();
  const std::string text = output_format::read_file(name);
  auto records = output_format::parse_csv(text, name);
  if (records.empty()) throw OutputError(name + ":1: the file is empty; expected the header '" + std::string(header) + "'");
  std::string got;
  for (std::size_t i = 0; i < records[0].fields.size(); ++i) got += (i ? "," : "") + records[0].fields[i];
  if (got != header)
    throw OutputError(name + ":1: the header is '" + got + "', expected '" + std::string(header) + "'");
  for (std::size_t r = 1; r < records.size(); ++r)
    if (records[r].fields.size() != fields)
      throw OutputError(name + ":" + std::to_string(records[r].line) + ": " +
                        std::to_string(records[r].fields.size()) + " fields, expected " + std::to_string(fields) +
                        " (" + std::string(header) + ")");
  return records;
}

nlohmann::json parse_json(const std::string& text, const std::string& name) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based; turn it into line:column for the message.
    int line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string what = e.what();
    if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    throw OutputError(name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": malformed JSON: " + what);
  }
}

}  // namespace

std::vector<TrajectoryRow> read_trajectory_csv(const fs::path& file) {
  const std::string name = file.string();
  const auto records = read_csv(file, kTrajectoryHeader, 9);
  std::vector<TrajectoryRow> rows;
  rows.reserve(records.size() - 1);
  for (std::size_t r = 1; r < records.size(); ++r) {
    const auto& f = records[r].fields;
    const int line = records[r].line;
    TrajectoryRow row;
    row.t = parse_double(f[0], name, line, "t");
    row.robot = f[1];
    row.x = parse_double(f[2], name, line, "x");
    check_robot_coordinate(row.x, f[2], name, line, "x");
    row.y = parse_double(f[3], name, line, "y");
    check_robot_coordinate(row.y, f[3], name, line, "y");
    row.theta = parse_double(f[4], name, line, "theta");
    row.v = parse_double(f[5], name, line, "v");
    row.w = parse_double(f[6], name, line, "w");
    if (f[7] == "viable") {
      row.mode = TrajectoryRow::Mode::kViable;
    } else if (f[7] == "not_viable") {
      row.mode = TrajectoryRow::Mode::kNotViable;
    } else {
      throw OutputError(name + ":" + std::to_string(line) + ": field 'mode' is '" + f[7] +
                        "', expected 'viable' or 'not_viable'");
    }
    row.behavior = f[8];
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<EventRow> read_events_csv(const fs::path& file) {
  const std::string name = file.string();
  const auto records = read_csv(file, kEventsHeader, 4);
  std::vector<EventRow> rows;
  rows.reserve(records.size() - 1);
  for (std::size_t r = 1; r < records.size(); ++r) {
    const auto& f = records[r].fields;
    rows.push_back({parse_double(f[0], name, records[r].line, "t"), f[1], f[2], f[3]});
  }
  return rows;
}

nlohmann::json read_json_file(const fs::path& file) {
  const std::string name = file.string();
  return parse_json(output_format::read_file(name), name);
}

SetsFile read_sets_json(const fs::path& file) {
  const std::string name = file.string();
  const nlohmann::json j = read_json_file(file);
  if (!j.is_object() || j.value("format", std::string()) != "viabot-sets")
    throw OutputError(name + ": not a viabot sets file (expected an object with \"format\": \"viabot-sets\")");
  if (!j.contains("version") || j["version"] != 1)
    throw OutputError(name + ": unsupported version " + (j.contains("version") ? j["version"].dump() : "(none)") +
                      ", this viabot reads version 1");
  SetsFile out;
  if (!j.contains("sets") || !j["sets"].is_array()) throw OutputError(name + ": 'sets' must be an array");
  const auto& sets = j["sets"];
  out.sets.reserve(sets.size());
  for (std::size_t i = 0; i < sets.size(); ++i) {
    out.sets.push_back(output_format::set_from_json(sets[i], name + ": set " + std::to_string(i)));
    const SetSnapshot& s = out.sets.back();
    check_set_coordinates(s, name + ": set " + std::to_string(i) + " (robot '" + s.robot + "', behavior '" +
                                 s.behavior + "')");
  }
  if (j.contains("scene")) {
    out.scene = output_format::scene_from_json(j["scene"], name + ": scene");
    check_scene_coordinates(out.scene, name + ": scene");
  }
  return out;
}

SceneOverlay read_scene_json(const fs::path& file) {
  SceneOverlay scene = output_format::scene_from_json(read_json_file(file), file.string());
  check_scene_coordinates(scene, file.string());
  return scene;
}

RunOutput read_output_directory(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw OutputError("output directory '" + dir.string() + "' does not exist");
  RunOutput out;
  out.trajectory = read_trajectory_csv(dir / "trajectory.csv");
  if (fs::exists(dir / "events.csv", ec)) out.events = read_events_csv(dir / "events.csv");
  SetsFile sets = read_sets_json(dir / "sets.json");
  out.sets = std::move(sets.sets);
  out.scene = fs::exists(dir / "scene.json", ec) ? read_scene_json(dir / "scene.json") : std::move(sets.scene);
  if (fs::exists(dir / "summary.json", ec)) out.summary = read_json_file(dir / "summary.json");
  return out;
}

}  // namespace viabot
