#include "viabot/sim/avoid_robots_task.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>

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


// The headings that would close in on near neighbours: per neighbour j, the
// cone of half-width asin((2r + margin)/d) about its bearing (relative to
// the robot's heading), with its urgency. A fixed capacity keeps compute()
// allocation-free; beyond it, the least urgent cone gives way.
//
// A cone is added as vectors, without its angles: whether the current
// heading is inside it needs no trigonometry (blocking_urgency()), and
// only a blocked robot, which must find its way out, pays for the atan2 and
// asin of every cone (exit()). Most robots most of the time are not
// blocked.
struct Cone {
  double cos_bearing;  // n·h, n the unit vector to the neighbour, h the heading
  double sin_bearing;  // h × n (counter-clockwise from the heading)
  double sin_half;     // sin of the half-width, in (0, 1]
  double urgency;      // in (0, 1]
  // Filled by ConeSet::resolve_angles():
  double bearing;     // atan2(sin_bearing, cos_bearing) [rad]
  double half_width;  // asin(sin_half) [rad], in (0, π/2]
  // Set when the cone is made, like the first four: the neighbour's index
  // in the view's robots.
  int neighbour;
};

class ConeSet {
 public:
  void add(const Cone& c) {
    if (count_ < kCapacity) {
      cones_[count_++] = c;
      return;
    }
    int weakest = 0;
    for (int k = 1; k < count_; ++k)
      if (cones_[k].urgency < cones_[weakest].urgency) weakest = k;
    if (c.urgency > cones_[weakest].urgency) cones_[weakest] = c;
  }
  /// The largest urgency of the cones that contain the current heading:
  /// |bearing| < half-width, i.e. the neighbour is ahead (cos > 0) and
  /// sin|bearing| < sin(half-width), compared squared over the (unit to
  /// rounding) length of (cos, sin).
  double blocking_urgency() const {
    double u = 0.0;
    for (int k = 0; k < count_; ++k) {
      const Cone& c = cones_[k];
      const double s2 = c.sin_bearing * c.sin_bearing;
      const double len2 = c.cos_bearing * c.cos_bearing + s2;
      if (c.cos_bearing > 0.0 && s2 < c.sin_half * c.sin_half * len2) u = std::max(u, c.urgency);
    }
    return u;
  }
  /// blocking_urgency() for cones widened by `widen` > 0 on both sides
  /// (the hysteresis of a committed robot). Needs resolve_angles().
  double blocking_urgency(double widen) const {
    double u = 0.0;
    for (int k = 0; k < count_; ++k) {
      if (contains(cones_[k], 0.0, widen)) u = std::max(u, cones_[k].urgency);
    }
    return u;
  }
  /// The cones' angles, which exit() needs.
  void resolve_angles() {
    for (int k = 0; k < count_; ++k) {
      Cone& c = cones_[k];
      c.bearing = std::atan2(c.sin_bearing, c.cos_bearing);
      c.half_width = std::asin(c.sin_half);
    }
  }
  /// How far [rad] the heading must turn to the side (−1 right, +1 left)
  /// to leave every cone, past each edge by `margin`: from cone to
  /// overlapping cone. 2π when they close the circle (or the walk is long).
  /// With `widen` ∈ [0, margin], a heading within `widen` past an edge
  /// still counts as inside, and the exit is the same: past the edge by
  /// `margin`. Needs resolve_angles().
  double exit(double side, double margin, double widen = 0.0) const {
    double a = 0.0;
    for (int step = 0; step <= kCapacity; ++step) {
      double move = 0.0;
      for (int k = 0; k < count_; ++k) {
        const Cone& c = cones_[k];
        if (contains(c, a, widen)) move = std::max(move, c.half_width - side * wrap_angle(a - c.bearing) + margin);
      }
      if (move == 0.0) return std::abs(a);
      a += side * move;
      if (std::abs(a) >= 2 * std::numbers::pi) break;
    }
    return 2 * std::numbers::pi;
  }

  /// Whether some cone satisfies `pred`.
  template <class Pred>
  bool any_of(Pred pred) const {
    return std::any_of(cones_.begin(), cones_.begin() + count_, pred);
  }

 private:
  static constexpr int kCapacity = 32;
  static bool contains(const Cone& c, double a, double widen = 0.0) {
    return std::abs(wrap_angle(a - c.bearing)) < c.half_width + widen;
  }
  std::array<Cone, kCapacity> cones_;
  int count_ = 0;
};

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

AvoidRobotsTask::Liveness AvoidRobotsTask::compute(const SupervisorView& view, std::vector<Eigen::Vector3d>& rows,
                                                   int side) const {
  rows.clear();
  const auto robots = view.robots();
  const int self = view.self();
  const StateVector& q = robots[static_cast<std::size_t>(self)].q;
  const Vector2 x = RobotModel::position(q);
  const SinCos h = view.self_heading_sincos(q[2]);
  const Vector2 heading(h.cos, h.sin);
  // The robot's own priority, hashed when a neighbour first asks for it (in
  // free flow, none does: the closing speed decides first, below).
  std::optional<std::uint64_t> mine;
  auto outranks_me = [&](int j) {
    if (!mine) mine = priority(self);
    return priority(j) > *mine;
  };
  const double lookahead = kLookaheadRadii * radius_;
  // How fast the gap to j shrinks along n, from the snapshot's velocities; a
  // robot without one yet (the first instant) counts as closing in.
  const StateVector& own_velocity = robots[static_cast<std::size_t>(self)].velocity;
  const bool own_velocity_known = own_velocity.size() >= 2;
  auto closing_speed = [&](const RobotSnapshot& other, const Vector2& n) {
    if (!own_velocity_known || other.velocity.size() < 2) return std::numeric_limits<double>::infinity();
    return n.x() * (own_velocity[0] - other.velocity[0]) + n.y() * (own_velocity[1] - other.velocity[1]);
  };
  double yield = 0.0;
  ConeSet cones;
  // Inlined into both loops below: it runs for every neighbour (six in a
  // free-flowing Circle, dozens in its crowd), and a call per neighbour
  // cost a fifth of its work.
  auto visit = [&](int j, const Vector2& other) __attribute__((always_inline)) {
    if (j == self) return;
    const Vector2 gap = other - x;
    const double d = gap.norm();
    if (d >= range_) return;
    // Coincident robots have no separating direction; split along +x by
    // index so that the two rows are mirror images.
    const Vector2 n = d > 0 ? Vector2(gap / d) : Vector2(j > self ? 1.0 : -1.0, 0.0);
    const double contact_gap = d - 2.0 * radius_;
    const double slack = 0.5 * contact_gap;
    if (slack <= reach_) rows.emplace_back(n.x(), n.y(), n.dot(x) + slack - rounding_margin(x, other));
    const double along = n.dot(heading);
    // The closing speed before the priority: in free flow most neighbours
    // ahead do not close in, and the priority's hash, which the compiler
    // computes without a branch, cost 16 instructions per neighbour.
    if (along > 0 && closing_speed(robots[static_cast<std::size_t>(j)], n) > kRestSpeed && outranks_me(j))
      yield = std::max(yield, std::min(1.0, (range_ - d) / (range_ - 2.0 * radius_)));
    // Beyond the lookahead the urgency below is ≤ 0 (the quotient is ≥ 1),
    // so its division is skipped there: most neighbours are that far.
    if (d > 0 && contact_gap < lookahead) {
      const double urgency = 1.0 - contact_gap / lookahead;
      if (urgency > 0) {
        cones.add({along, heading.x() * n.y() - heading.y() * n.x(),
                   std::min(1.0, (2.0 + kConeMarginRadii) * radius_ / d), std::min(1.0, urgency), 0.0, 0.0, j});
      }
    }
  };
  if (lists_ != nullptr) {
    for (const std::uint32_t j : lists_->of(static_cast<std::size_t>(self))) visit(static_cast<int>(j), lists_->point(j));
  } else {
    for (int j = 0; j < static_cast<int>(robots.size()); ++j)
      visit(j, RobotModel::position(robots[static_cast<std::size_t>(j)].q));
  }
  Liveness out;
  out.brake = yield_gain_ * yield;
  // Hysteresis: a robot at rest that took a side at the last instant stays
  // blocked until its heading is past the exit by the whole margin. Without it, the
  // first turn step out of the cone ends the escape, its own profile turns
  // it back in, and it swings across the edge with no room to move: a
  // head-on pair stopped face to face for good.
  const bool committed_at_rest =
      side != 0 && own_velocity_known && Vector2(own_velocity[0], own_velocity[1]).norm() < kRestSpeed;
  const double widen = committed_at_rest ? kEscapeMargin : 0.0;
  if (widen > 0.0) cones.resolve_angles();
  const double blocking = widen > 0.0 ? cones.blocking_urgency(widen) : cones.blocking_urgency();
  if (blocking > 0.0) {
    if (widen == 0.0) cones.resolve_angles();
    const double right = cones.exit(-1.0, kEscapeMargin, widen), left = cones.exit(+1.0, kEscapeMargin, widen);
    if (side == 0) {
      // A neighbour with a cone, ahead on the right, moving to the left:
      // it crosses the robot's path, and the robot gives way (header
      // comment). Asked only when it decides: in a free-flowing Circle
      // most neighbours have a cone, and reading their velocities cost
      // 31 instructions per robot-step.
      auto crosses_from_the_right = [&](const Cone& c) {
        const StateVector& v = robots[static_cast<std::size_t>(c.neighbour)].velocity;
        return c.sin_bearing < 0 && c.cos_bearing > 0 && v.size() >= 2 &&
               heading.x() * v[1] - heading.y() * v[0] > kCrossingSpeed;
      };
      side = right <= kRightBias * left || cones.any_of(crosses_from_the_right) ? -1 : +1;
    }
    out.side = side;
    const double escape = side < 0 ? -right : left;
    out.turn = pass_gain_ * blocking * std::tanh(escape / kTurnSaturation);
    const SinCos e = heading_sincos(q[2] + escape);
    out.drive = slide_speed_ * blocking * Vector2(e.cos, e.sin);
  }
  return out;
}

TaskOutput AvoidRobotsTask::update(const SupervisorView& view) {
  TaskOutput out;
  update_into(view, out);
  return out;
}

void AvoidRobotsTask::update_into(const SupervisorView& view, TaskOutput& out) {
  // The rows' buffer is the thread's: out.hard keeps them.
  thread_local std::vector<Eigen::Vector3d> rows;
  StateVector p;
  if (update_rows(view, p, rows)) {
    out.profile.assign_constant(p);
  } else {
    out.profile.clear();
  }
  out.soft.assign_halfplanes({});
  out.hard.assign_halfplanes(rows);
  out.set_velocity.setZero();
  out.label.clear();
}

bool AvoidRobotsTask::update_rows(const SupervisorView& view, StateVector& profile,
                                  std::vector<Eigen::Vector3d>& rows) {
  Liveness l = compute(view, rows, side_);
  // The view is asked once per question (its calls are virtual), and for
  // the robot's velocity only when it is blocked.
  const double now = view.time();
  const double elapsed = now - last_time_;
  last_time_ = now;
  if (l.side == 0) {
    side_ = 0;
    rest_time_ = 0.0;
  } else {
    const StateVector& velocity = view.robots()[static_cast<std::size_t>(view.self())].velocity;
    // A snapshot without a velocity (none known yet) counts as moving.
    const bool at_rest = velocity.size() >= 2 && Vector2(velocity[0], velocity[1]).norm() < kRestSpeed;
    rest_time_ = at_rest ? rest_time_ + elapsed : 0.0;
    side_ = l.side;
    if (rest_time_ >= kFlipTime) {
      side_ = -l.side;
      rest_time_ = 0.0;
      l = compute(view, rows, side_);  // rare: the switch takes effect now
    }
  }
  if (l.turn == 0 && !(l.brake > 0) && l.drive.isZero()) return false;
  const StateVector& q = view.robots()[static_cast<std::size_t>(view.self())].q;
  profile.setZero(q.size());
  const SinCos h = view.self_heading_sincos(q[2]);
  profile[0] = -l.brake * h.cos + l.drive.x();
  profile[1] = -l.brake * h.sin + l.drive.y();
  profile[2] = l.turn;
  return true;
}

}  // namespace viabot
