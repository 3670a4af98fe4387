#pragma once
// Simulated runs of a stabilizer with held inputs (advance at dt), for the
// unicycle and car tests.
#include <functional>

#include "viabot/models/robot_model.hpp"

namespace viabot::test {

struct RunResult {
  bool reached = false;
  double time = 0.0;  // first sample time within the radius
  bool inputs_in_set = true;
};

/// Holds the stabilizer's command for dt from q0 until the position is within
/// `radius` of target(t), or t_max. target(t) moves at the constant velocity c.
inline RunResult run_stabilizer(const RobotModel& m, StateVector q, const Vector2& target0, const Vector2& c,
                                double radius, double dt, double t_max,
                                const std::function<bool(const InputVector&)>& in_set) {
  RunResult out;
  StabilizerMemory mem;
  const int steps = static_cast<int>(t_max / dt);
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    const Vector2 target = target0 + t * c;
    if ((RobotModel::position(q) - target).norm() <= radius) {
      out.reached = true;
      out.time = t;
      return out;
    }
    const InputVector u = m.stabilizing_input(q, target, c, dt, mem);
    if (!in_set(u)) out.inputs_in_set = false;
    q = m.advance(q, u, dt);
  }
  return out;
}

}  // namespace viabot::test
