// The paper's first simulation (Sec. 5.1, Fig. 4) with the library alone:
// one unicycle, the "elliptic" behavior = go forward ⊙ turn left (Eq. (17))
// in a 15-facet polygon of radius 0.3 m, starting outside it.
//
// Prints when and where the robot entered the set (the located crossing
// time) and checks, at every sample and at 16 instants inside every
// interval, that it never left it afterwards.
#include <array>
#include <cstdio>

#include "viabot/behavior/behavior_automaton.hpp"
#include "viabot/models/unicycle.hpp"

int main() {
  using namespace viabot;
  const Unicycle robot(/*v_max=*/0.1, /*w_max=*/1.0);  // ω bounded by ½·w_max, Eq. (12)
  const Polytope arena = Polytope::regular_polygon(15, 0.3);
  Behavior forward{"forward", arena, Polytope(2), VelocityProfile::forward(), {}};
  Behavior left{"left", arena, Polytope(2), VelocityProfile::turn_left(), {}};
  const std::array parts{forward, left};
  const Behavior elliptic = compose(parts, "elliptic");  // Def. 6 with g = sum

  const double dt = 0.01;
  BehaviorAutomaton automaton(robot, elliptic, dt);
  StateVector q(3);
  q << 0.6, 0.4, 0.0;
  automaton.reset(0.0, q);
  std::printf("start (%.3f, %.3f), mode %s\n", q[0], q[1], to_string(automaton.mode()));

  double entered_at = -1.0, worst_after = -1.0;
  for (int k = 0; k <= 4000; ++k) {
    const double t = k * dt;
    const StepResult step = automaton.step(t, q);
    if (step.has(StepStatus::kEnteredSet)) {
      entered_at = step.event_time;
      std::printf("entered the set at t = %.9f s (located crossing time; first sample inside: t = %.2f s at "
                  "(%.4f, %.4f))\n",
                  entered_at, t, q[0], q[1]);
    }
    if (entered_at >= 0) {
      for (int s = 0; s <= 16; ++s) {
        const StateVector x = robot.advance(q, step.u, dt * s / 16);
        worst_after = std::max(worst_after, arena.max_violation(Vector2(x[0], x[1])));
      }
    }
    q = robot.advance(q, step.u, dt);
  }
  if (entered_at < 0) {
    std::printf("the robot never entered the set\n");
    return 1;
  }
  std::printf("after entering, the largest excursion past the border was %.3g m: %s\n", std::max(worst_after, 0.0),
              worst_after <= 1e-9 ? "it never left the set" : "IT LEFT THE SET");
  return worst_after <= 1e-9 ? 0 : 1;
}
