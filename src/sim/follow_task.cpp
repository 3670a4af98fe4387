#include "viabot/sim/follow_task.hpp"

#include <cmath>
#include <vector>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"

namespace viabot {

namespace {

// The rows (a1, a2, b) of `set` placed at `at` and turned by θ:
// {y : a·R(θ)ᵀ(y − at) ≤ b}  =  {y : (R(θ)a)·y ≤ b + (R(θ)a)·at}.
void rows_in_frame(const Polytope& set, const Vector2& at, double theta, std::vector<Eigen::Vector3d>& rows) {
  const double c = std::cos(theta), s = std::sin(theta);
  const Polytope::RowsView A = set.A();
  const Polytope::OffsetsView b = set.b();
  rows.resize(static_cast<std::size_t>(set.num_facets()));
  for (int i = 0; i < set.num_facets(); ++i) {
    const double a0 = A(i, 0), a1 = A(i, 1);
    const double r0 = c * a0 - s * a1, r1 = s * a0 + c * a1;
    rows[static_cast<std::size_t>(i)] = Eigen::Vector3d(r0, r1, b[i] + r0 * at.x() + r1 * at.y());
  }
}

}  // namespace

Polytope place_in_frame(const Polytope& set, const Vector2& at, double theta) {
  std::vector<Eigen::Vector3d> rows;
  rows_in_frame(set, at, theta, rows);
  return Polytope::from_halfplanes(rows);
}

FollowTask::FollowTask(int leader, Vector2 offset, Polytope slot_set, double delay, double heading_gain)
    : leader_(leader), offset_(offset), slot_set_(std::move(slot_set)), delay_(delay), heading_gain_(heading_gain) {
  if (!(delay >= 0) || !std::isfinite(delay)) {
    throw InputError("follow: delay must be a finite number >= 0 s (got " + format_value(delay) + ")");
  }
  if (!offset.allFinite()) throw InputError("follow: offset must be finite");
  if (!(heading_gain >= 0) || !std::isfinite(heading_gain)) {
    throw InputError("follow: heading_gain must be a finite number >= 0 1/s (got " + format_value(heading_gain) + ")");
  }
  if (!slot_set_.is_bounded() || slot_set_.is_empty()) {
    throw InputError("follow: the slot set must be a bounded, non-empty polygon");
  }
}

TaskOutput FollowTask::update(const SupervisorView& view) {
  TaskOutput out;
  update_into(view, out);
  return out;
}

void FollowTask::update_into(const SupervisorView& view, TaskOutput& out) {
  const RobotSnapshot& leader = view.delayed(leader_, delay_);
  const double theta = leader.q[2];
  const double c = std::cos(theta), s = std::sin(theta);
  const Vector2 arm(c * offset_.x() - s * offset_.y(), s * offset_.x() + c * offset_.y());
  const Vector2 slot = RobotModel::position(leader.q) + arm;
  // The leader's velocity f(q, u) over the interval it is holding: the pose
  // comes first in every model's state, so (ẋ, ẏ, θ̇) are its first three.
  const double w = leader.velocity[2];
  const Vector2 slot_velocity = Vector2(leader.velocity[0], leader.velocity[1]) + w * Vector2(-arm.y(), arm.x());

  rows_in_frame(slot_set_, slot, theta, rows_);
  out.soft.assign_halfplanes(rows_);
  out.hard.assign_halfplanes({});
  out.profile.assign_track(slot_velocity, w, heading_gain_);
  out.set_velocity = slot_velocity;
  out.label.clear();
}

}  // namespace viabot
