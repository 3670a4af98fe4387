// A controller built on an installed viabot, as a user's own program would be
// (find_package(viabot) or pkg-config; see CMakeLists.txt here).
//
// 1. The controller: a unicycle must reach a room and stay in it. Its
//    behavior composes three (Def. 6, g = sum, Eq. (16)):
//      reach  soft set: the room; profile: go to the room's middle
//      wall   hard set: y ≤ 0.45 (safety, enforced in both modes)
//      weave  a custom profile, a user function: a slow heading oscillation
//    and one BehaviorAutomaton steps it. The program prints where the robot
//    entered the room (the located crossing time) and checks, at 8 instants
//    inside every interval after that, that it never left it nor crossed the
//    wall.
// 2. With an argument DIR, also a whole scenario run through the installed
//    library into DIR with the MAT and JSON exports, which exercises every
//    library viabot links (yaml-cpp, Cairo, libmatio).
//
// Exit status 0 when everything holds, 1 otherwise.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "viabot/app/run_scenario.hpp"
#include "viabot/behavior/behavior_automaton.hpp"
#include "viabot/io/scenario.hpp"
#include "viabot/models/unicycle.hpp"

namespace {

bool run_controller() {
  using namespace viabot;
  const Unicycle robot(/*v_max=*/0.2, /*w_max=*/2.0);
  const Polytope room = Polytope::box(Vector2(1.0, -0.4), Vector2(1.8, 0.4));
  const std::array<Eigen::Vector3d, 1> wall_rows = {Eigen::Vector3d(0.0, 1.0, 0.45)};  // y <= 0.45
  const Polytope wall = Polytope::from_halfplanes(wall_rows);

  const Behavior reach{"reach", room, Polytope(2), VelocityProfile::go_to(Vector2(1.4, 0.0), 0.15), {}};
  const Behavior keep_off{"wall", Polytope(2), wall, VelocityProfile::zero(), {}};
  const Behavior weave{"weave", Polytope(2), Polytope(2),
                       VelocityProfile::callable("weave",
                                                 [](double t, const StateVector&) {
                                                   StateVector p(3);
                                                   p << 0.0, 0.0, 0.3 * std::sin(0.5 * t);
                                                   return p;
                                                 }),
                       {}};
  const std::array parts{reach, keep_off, weave};
  const Behavior controller = compose(parts, "controller");

  const double dt = 0.02;
  BehaviorAutomaton automaton(robot, controller, dt);
  StateVector q(3);
  q << 0.0, 0.3, -0.5;
  automaton.reset(0.0, q);
  std::printf("controller: start (%.2f, %.2f), mode %s\n", q[0], q[1], to_string(automaton.mode()));
  double entered_at = -1.0, worst_room = 0.0, worst_wall = 0.0;
  for (int k = 0; k < 1500; ++k) {
    const double t = k * dt;
    const StepResult step = automaton.step(t, q);
    if (step.has(StepStatus::kEnteredSet) && entered_at < 0) {
      entered_at = step.event_time;
      std::printf("controller: entered the room at t = %.6f s, first sample inside at (%.4f, %.4f)\n", entered_at,
                  q[0], q[1]);
    }
    for (int s = 0; s <= 8; ++s) {
      const StateVector x = robot.advance(q, step.u, dt * s / 8);
      const Vector2 p(x[0], x[1]);
      worst_wall = std::max(worst_wall, wall.max_violation(p));
      if (entered_at >= 0) worst_room = std::max(worst_room, room.max_violation(p));
    }
    q = robot.advance(q, step.u, dt);
  }
  const bool ok = entered_at >= 0 && worst_room <= 1e-9 && worst_wall <= 1e-9;
  std::printf("controller: end (%.4f, %.4f), mode %s; largest excursion out of the room after entering %.3g m, "
              "past the wall %.3g m -> %s\n",
              q[0], q[1], to_string(automaton.mode()), worst_room, worst_wall, ok ? "ok" : "FAILED");
  return ok;
}

bool run_scenario_with_exports(const std::filesystem::path& out) {
  using namespace viabot;
  constexpr const char* kScenario = R"(
description: consumer run
dt: 0.05
duration: 10
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward:  {set: arena, profile: forward}
  left:     {set: arena, profile: turn_left}
  elliptic: {compose: [forward, left]}
robots:
  - {name: robot, model: {type: unicycle, v_max: 0.1, w_max: 1.0}, start: [0.45, 0.1, 3.0], behavior: elliptic}
)";
  RunRequest request;
  request.out = out;
  request.plot = true;
  request.formats = {"mat,json"};
  const RunResult result = run_scenario(io::parse_scenario(kScenario, "consumer.yaml"), request);
  bool ok = result.stats.completed;
  for (const char* name : {"trajectory.csv", "trajectory.mat", "trajectory.json", "plot.png", "summary.json"})
    ok = ok && std::filesystem::exists(out / name);
  std::printf("scenario: %lld steps into %s -> %s\n", static_cast<long long>(result.stats.steps), out.c_str(),
              ok ? "ok" : "FAILED");
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    bool ok = run_controller();
    if (argc > 1) ok = run_scenario_with_exports(argv[1]) && ok;
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "viabot consumer: %s\n", e.what());
    return 1;
  }
}
