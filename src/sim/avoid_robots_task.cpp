#include "viabot/sim/avoid_robots_task.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"
#include "viabot/core/heading_trig.hpp"

namespace viabot {
namespace {

// A fixed pseudo-random priority per robot index (splitmix64's finalizer):
// who yields to whom, the same on every run and for every thread count.
std::uint64_t priority(int index) {
  std::uint64_t z = static_cast<std::uint64_t>(index) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

AvoidRobotsTask::AvoidRobotsTask(double radius, double range, double pass_gain, double yield_gain,
                                 double slide_speed)
    : radius_(radius), range_(range), pass_gain_(pass_gain), yield_gain_(yield_gain), slide_speed_(slide_speed),
      reach_(std::numeric_limits<double>::infinity()) {
  if (!(radius > 0) || !std::isfinite(radius)) {
    throw InputError("avoid_robots: radius must be a finite number > 0 m (got " + format_value(radius) + ")");
  }
  if (!(range > 2 * radius) || !std::isfinite(range)) {
    throw InputError("avoid_robots: range must be a finite number > 2·radius = " + format_value(2 * radius) +
                     " m (got " + format_value(range) + ")");
  }
  if (!(pass_gain >= 0) || !std::isfinite(pass_gain)) {
    throw InputError("avoid_robots: pass_gain must be a finite number >= 0 rad/s (got " + format_value(pass_gain) +
                     ")");
  }
  if (!(yield_gain >= 0) || !std::isfinite(yield_gain)) {
    throw InputError("avoid_robots: yield_gain must be a finite number >= 0 m/s (got " +
                     format_value(yield_gain) + ")");
  }
  if (!(slide_speed >= 0) || !std::isfinite(slide_speed)) {
    throw InputError("avoid_robots: slide_speed must be a finite number >= 0 m/s (got " +
                     format_value(slide_speed) + ")");
  }
}

AvoidRobotsTask::Liveness AvoidRobotsTask::compute(const SupervisorView& view,
                                                   std::vector<Eigen::Vector3d>& rows) const {
  rows.clear();
  const auto robots = view.robots();
  const int self = view.self();
  const StateVector& q = robots[static_cast<std::size_t>(self)].q;
  const Vector2 x = RobotModel::position(q);
  const SinCos h = heading_sincos(q[2]);
  const Vector2 heading(h.cos, h.sin);
  const std::uint64_t mine = priority(self);
  double turn = 0.0, yield = 0.0;
  // The most blocking neighbour: the largest close²·ahead.
  double block = 0.0;
  Vector2 block_normal = Vector2::Zero();
  auto visit = [&](int j) {
    if (j == self) return;
    const Vector2 gap = RobotModel::position(robots[static_cast<std::size_t>(j)].q) - x;
    const double d = gap.norm();
    if (d >= range_) return;
    // Coincident robots have no separating direction; split along +x by
    // index so that the two rows are mirror images.
    const Vector2 n = d > 0 ? Vector2(gap / d) : Vector2(j > self ? 1.0 : -1.0, 0.0);
    const double slack = 0.5 * (d - 2.0 * radius_);
    if (slack <= reach_) rows.emplace_back(n.x(), n.y(), n.dot(x) + slack);
    const double along = n.dot(heading);
    const double close = std::min(1.0, (range_ - d) / (range_ - 2.0 * radius_));
    const double ahead = 2.0 * along - 1.0;
    if (ahead > 0) turn = std::max(turn, close * ahead);
    if (along > 0 && priority(j) > mine) yield = std::max(yield, close);
    if (ahead > 0 && close * close * ahead > block) {
      block = close * close * ahead;
      block_normal = n;
    }
  };
  if (grid_ != nullptr) {
    grid_->for_each_within(x, range_, [&](int j, double) { visit(j); });
  } else {
    for (int j = 0; j < static_cast<int>(robots.size()); ++j) visit(j);
  }
  Liveness out{pass_gain_ * turn, yield_gain_ * yield, Vector2::Zero()};
  if (block > 0.0 && slide_speed_ > 0.0) {
    // Slide to the right along the blocking neighbour's row: turn towards
    // its right tangent t and push along it.
    const Vector2 t(block_normal.y(), -block_normal.x());
    const double off = std::atan2(t.x() * heading.y() - t.y() * heading.x(), t.dot(heading));  // h from t, CCW
    const double w = block;
    if (off > 0) out.turn = std::max(out.turn, kSlideTurnGain * w * off);
    out.slide = slide_speed_ * w * t;
  }
  return out;
}

TaskOutput AvoidRobotsTask::update(const SupervisorView& view) {
  const Liveness l = compute(view, rows_);
  TaskOutput out;
  if (!rows_.empty()) out.hard = Polytope::from_halfplanes(rows_);
  if (l.turn > 0 || l.brake > 0 || !l.slide.isZero()) {
    const StateVector& q = view.robots()[static_cast<std::size_t>(view.self())].q;
    StateVector p = StateVector::Zero(q.size());
    const SinCos h = heading_sincos(q[2]);
    p[0] = -l.brake * h.cos + l.slide.x();
    p[1] = -l.brake * h.sin + l.slide.y();
    p[2] = -l.turn;
    out.profile = VelocityProfile::constant(p);
  }
  return out;
}

}  // namespace viabot
