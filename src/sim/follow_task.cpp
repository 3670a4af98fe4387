#include "viabot/sim/follow_task.hpp"

#include <cmath>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"

namespace viabot {

Polytope place_in_frame(const Polytope& set, const Vector2& at, double theta) {
  // {y : a·R(θ)ᵀ(y − at) ≤ b}  =  {y : (R(θ)a)·y ≤ b + (R(θ)a)·at}.
  const double c = std::cos(theta), s = std::sin(theta);
  Polytope::Matrix A(set.num_facets(), 2);
  Vector b(set.num_facets());
  for (int i = 0; i < set.num_facets(); ++i) {
    const double a0 = set.A()(i, 0), a1 = set.A()(i, 1);
    const double r0 = c * a0 - s * a1, r1 = s * a0 + c * a1;
    A(i, 0) = r0;
    A(i, 1) = r1;
    b[i] = set.b()[i] + r0 * at.x() + r1 * at.y();
  }
  return Polytope::from_halfspaces(A, b);
}

FollowTask::FollowTask(int leader, Vector2 offset, Polytope slot_set, double delay, double heading_gain)
    : leader_(leader), offset_(offset), slot_set_(std::move(slot_set)), delay_(delay), heading_gain_(heading_gain) {
  if (!(delay >= 0) || !std::isfinite(delay)) {
    throw InputError("follow: delay must be a finite number >= 0 s (got " + format_value(delay) + ")");
  }
  if (!offset.allFinite()) throw InputError("follow: offset must be finite");
  if (!slot_set_.is_bounded() || slot_set_.is_empty()) {
    throw InputError("follow: the slot set must be a bounded, non-empty polygon");
  }
}

TaskOutput FollowTask::update(const SupervisorView& view) {
  const RobotSnapshot& leader = view.delayed(leader_, delay_);
  const double theta = leader.q[2];
  const double c = std::cos(theta), s = std::sin(theta);
  const Vector2 arm(c * offset_.x() - s * offset_.y(), s * offset_.x() + c * offset_.y());
  const Vector2 slot = RobotModel::position(leader.q) + arm;
  // The leader's velocity f(q, u) over the interval it is holding: the pose
  // comes first in every model's state, so (ẋ, ẏ, θ̇) are its first three.
  const double w = leader.velocity[2];
  const Vector2 slot_velocity = Vector2(leader.velocity[0], leader.velocity[1]) + w * Vector2(-arm.y(), arm.x());

  TaskOutput out;
  out.soft = place_in_frame(slot_set_, slot, theta);
  out.profile = VelocityProfile::track(slot_velocity, w, heading_gain_);
  out.set_velocity = slot_velocity;
  return out;
}

}  // namespace viabot
