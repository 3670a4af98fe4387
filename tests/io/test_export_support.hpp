#pragma once
// Shared by the export tests: records with awkward values, and a real run of
// a small scenario (two robots, a moving hard set, mode switches) with the
// exports asked for.
#include <bit>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "test_output_support.hpp"
#include "viabot/app/run_scenario.hpp"
#include "viabot/io/output_reader.hpp"
#include "viabot/io/scenario.hpp"

namespace viabot::testing {

// Equal as bit patterns (so -0.0 differs from 0.0, and no tolerance hides a
// rounded digit).
inline bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

inline TrajectoryRow row(double t, std::string robot, double x, double y, double theta, double v = 0.0,
                         double w = 0.0) {
  TrajectoryRow r;
  r.t = t;
  r.robot = std::move(robot);
  r.x = x;
  r.y = y;
  r.theta = theta;
  r.v = v;
  r.w = w;
  return r;
}

// Doubles that a decimal round-trip gets wrong when it is careless.
inline std::vector<double> awkward_doubles() {
  return {0.1,
          -0.0,
          1.0 / 3.0,
          5e-324,  // the smallest subnormal
          2.2250738585072014e-308,
          std::numeric_limits<double>::max(),
          -std::numeric_limits<double>::max(),
          9007199254740993.0,  // 2^53 + 1 rounds to 2^53
          123456789.12345679,
          std::nextafter(1.0, 2.0),
          1e21,
          1e-7};
}

// Two robots whose rows interleave, with names and behaviors that need
// quoting, a second behavior name for one robot, events and sets.
inline RunOutput awkward_run() {
  RunOutput run;
  const auto values = awkward_doubles();
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (int r = 0; r < 2; ++r) {
      TrajectoryRow row;
      row.t = 0.01 * static_cast<double>(i);
      row.robot = r == 0 ? "leader" : "f,1 \"é\"";
      row.x = values[i];
      row.y = -values[(i + 1) % values.size()];
      row.theta = values[(i + 2) % values.size()];
      row.v = r == 0 ? 0.0 : values[(i + 3) % values.size()];
      row.w = -0.0;
      row.mode = (i + r) % 3 == 0 ? TrajectoryRow::Mode::kNotViable : TrajectoryRow::Mode::kViable;
      row.behavior = r == 0 ? "elliptic" : (i < 5 ? "follow" : "");
      run.trajectory.push_back(row);
    }
  }
  run.events.push_back({0.0, "", "warning", "a comma, a \"quote\"\nand a newline"});
  run.events.push_back({1.0 / 3.0, "leader", "mode_switch", "not_viable -> viable"});
  SetSnapshot bounded;
  bounded.robot = "leader";
  bounded.behavior = "elliptic";
  bounded.t = 0.0;
  bounded.vertices = {Vector2(0.1, 0.0), Vector2(0.0, 1.0 / 3.0), Vector2(-0.1, -5e-324)};
  run.sets.push_back(bounded);
  SetSnapshot unbounded;
  unbounded.robot = "f,1 \"é\"";
  unbounded.behavior = "avoid";
  unbounded.role = SetRole::kHard;
  unbounded.t = 0.02;
  unbounded.vertices = {Vector2(-2, -2), Vector2(2, -2), Vector2(2, 0.5), Vector2(-2, 0.5)};
  unbounded.unbounded = true;
  unbounded.clip = {-2, -2, 2, 2};
  run.sets.push_back(unbounded);
  SetSnapshot empty;  // an empty intersection drawn as no polygon
  empty.robot = "leader";
  empty.behavior = "elliptic";
  empty.t = 0.5;
  run.sets.push_back(empty);
  run.scene.point_obstacles.push_back({Vector2(0.3, 0.1), 0.05});
  return run;
}

inline constexpr const char* kExportScenario = R"(
description: export test
dt: 0.05
duration: 6
seed: 7
sets:
  arena: {polygon: {facets: 7, radius: 0.3, center: [0, 0]}}
behaviors:
  forward:  {set: arena, profile: forward}
  left:     {set: arena, profile: turn_left}
  elliptic: {compose: [forward, left]}
  avoid:    {obstacle_avoidance: {obstacles: [[0.1, 0.1]], safety_distance: 0.05, width: 0.2}}
  careful:  {compose: [elliptic, avoid]}
robots:
  - name: a
    model: {type: unicycle, v_max: 0.2, w_max: 1.0}
    start: [0.45, 0.05, 3.1]
    behavior: careful
  - name: b
    model: {type: unicycle, v_max: 0.2, w_max: 2.0}
    start: [-0.1, 0.0, 3.0]
    behavior: elliptic
)";

// Runs kExportScenario into `out` with `formats` (values of --format).
inline RunResult run_export_scenario(const std::filesystem::path& out, std::vector<std::string> formats,
                                     bool force = false) {
  const auto spec = io::parse_scenario(kExportScenario, "export_test.yaml");
  RunRequest request;
  request.out = out;
  request.formats = std::move(formats);
  request.force = force;
  return run_scenario(spec, request);
}

}  // namespace viabot::testing
