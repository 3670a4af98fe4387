#include "viabot/sim/avoid_robots_task.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "support/test_seed.hpp"
#include "viabot/core/error.hpp"

namespace viabot {
namespace {

double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

class FakeView final : public SupervisorView {
 public:
  explicit FakeView(std::vector<RobotSnapshot> robots) : robots_(std::move(robots)) {}
  double time() const override { return time_; }
  int self() const override { return self_; }
  const World& world() const override { return world_; }
  std::span<const RobotSnapshot> robots() const override { return robots_; }
  const RobotSnapshot& delayed(int j, double) const override { return robots_[static_cast<std::size_t>(j)]; }
  std::uint64_t seed() const override { return 1; }
  void event(std::string_view, std::string) const override {}
  int self_ = 0;
  double time_ = 0.0;

 private:
  std::vector<RobotSnapshot> robots_;
  World world_;
};

RobotSnapshot at(double x, double y, double theta) {
  RobotSnapshot s;
  s.q = StateVector(3);
  s.q << x, y, theta;
  return s;
}

TEST(AvoidRobotsTask, RowsSplitTheGapEvenlyAndMirror) {
  FakeView view({at(0, 0, 0), at(4, 3, 0)});
  AvoidRobotsTask task(1.0, 10.0);
  std::vector<Eigen::Vector3d> a, b;
  task.compute(view, a);
  view.self_ = 1;
  task.compute(view, b);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  // d = 5, n = (0.8, 0.6): n·y ≤ 0 + (5 − 2)/2 − μ, μ the rounding margin
  // of coordinates up to 4 m and range 10 m.
  const double margin = scaled_tolerance(2 * 4.0 + 10.0);
  EXPECT_EQ(task.rounding_margin(Vector2(0, 0), Vector2(4, 3)), margin);
  EXPECT_EQ(task.rounding_margin(Vector2(4, 3), Vector2(0, 0)), margin);
  EXPECT_DOUBLE_EQ(a[0][0], 0.8);
  EXPECT_DOUBLE_EQ(a[0][1], 0.6);
  EXPECT_DOUBLE_EQ(a[0][2] + margin, 1.5);
  EXPECT_LT(a[0][2], 1.5);
  EXPECT_EQ(b[0][0], -a[0][0]);
  EXPECT_EQ(b[0][1], -a[0][1]);
  // Both halves together keep 2r between any two points of them, and the
  // two margins more: rounding cannot eat into 2r.
  EXPECT_GT(-b[0][2] - a[0][2], 2.0);
  EXPECT_DOUBLE_EQ(-b[0][2] - a[0][2], 2.0 + 2 * margin);
}

TEST(AvoidRobotsTask, NeighborListsGiveTheRowsOfTheFullScan) {
  std::mt19937_64 rng(viabot::test_support::test_seed(77));
  for (int c = 0; c < 20; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const int n = 2 + static_cast<int>(rng() % 150);
    std::vector<RobotSnapshot> robots;
    std::vector<Vector2> points;
    for (int i = 0; i < n; ++i) {
      const double x = 80 * unit(rng) - 40, y = 80 * unit(rng) - 40, theta = 6.3 * unit(rng);
      robots.push_back(at(x, y, theta));
      points.push_back(robots.back().q.head<2>());
    }
    FakeView view(robots);
    // As the simulator does: lists of a larger radius (its separation
    // cutoff), with a skin, filled in two parts.
    NeighborLists lists;
    lists.configure(15.0, 4.0);
    lists.start_instant(points, 2);
    lists.fill(0, static_cast<std::size_t>(n / 2), 0);
    lists.fill(static_cast<std::size_t>(n / 2), static_cast<std::size_t>(n), 1);
    AvoidRobotsTask scan(0.5, 12.0), fast(0.5, 12.0);
    fast.set_neighbors(&lists);
    for (int i = 0; i < n; ++i) {
      view.self_ = i;
      std::vector<Eigen::Vector3d> a, b;
      const auto la = scan.compute(view, a);
      const auto lb = fast.compute(view, b);
      EXPECT_EQ(la.turn, lb.turn);
      EXPECT_EQ(la.brake, lb.brake);
      EXPECT_EQ(la.drive, lb.drive);
      EXPECT_EQ(la.side, lb.side);
      // The lists are in index order, as the scan is: the same rows in the
      // same order.
      EXPECT_EQ(a, b) << "robot " << i;
    }
  }
}

TEST(AvoidRobotsTask, RowsOutOfReachAreLeftOut) {
  FakeView view({at(0, 0, 0), at(4, 0, 0), at(0, 10, 0)});
  AvoidRobotsTask task(1.0, 15.0);
  task.bind(0.5);  // slack 1 and 4 both beyond reach
  std::vector<Eigen::Vector3d> rows;
  task.compute(view, rows);
  EXPECT_TRUE(rows.empty());
  task.bind(1.0);
  task.compute(view, rows);
  EXPECT_EQ(rows.size(), 1u);
  EXPECT_TRUE(task.update(view).hard.num_facets() == 1);
}

// r = 1, so the lookahead is L = 2 m past contact and a neighbour at d = 3
// has urgency 1 − (3 − 2)/2 = 1/2 and blocks the headings within
// asin(2.3/3) of its bearing.
const double kHalfWidthAt3 = std::asin(2.3 / 3.0);

TEST(AvoidRobotsTask, TurnsRightForARobotStraightAhead) {
  FakeView view({at(0, 0, 0), at(3, 0, 0)});
  AvoidRobotsTask task(1.0, 10.0, 4.0, 0.0, 1.5);
  std::vector<Eigen::Vector3d> rows;
  const AvoidRobotsTask::Liveness l = task.compute(view, rows);
  // Both exits are as far: the right-hand rule takes the right one.
  const double escape = -(kHalfWidthAt3 + AvoidRobotsTask::kEscapeMargin);
  EXPECT_EQ(l.side, -1);
  EXPECT_DOUBLE_EQ(l.turn, 4.0 * 0.5 * std::tanh(escape / AvoidRobotsTask::kTurnSaturation));
  EXPECT_DOUBLE_EQ(l.drive.x(), 1.5 * 0.5 * std::cos(escape));
  EXPECT_DOUBLE_EQ(l.drive.y(), 1.5 * 0.5 * std::sin(escape));
  // The profile: the drive velocity and the turn.
  const StateVector p = task.update(view).profile.evaluate(0.0, at(0, 0, 0).q);
  EXPECT_DOUBLE_EQ(p[0], l.drive.x());
  EXPECT_DOUBLE_EQ(p[2], l.turn);
  // Behind: the heading is free, no turn, null profile.
  view.self_ = 1;
  EXPECT_EQ(task.compute(view, rows).turn, 0.0);
  EXPECT_EQ(task.compute(view, rows).side, 0);
  EXPECT_TRUE(task.update(view).profile.is_zero());
  // Zero gains: the null profile.
  AvoidRobotsTask quiet(1.0, 10.0, 0.0, 0.0, 0.0);
  view.self_ = 0;
  EXPECT_TRUE(quiet.update(view).profile.is_zero());
  // Beyond the lookahead nothing blocks.
  FakeView far({at(0, 0, 0), at(4.5, 0, 0)});
  EXPECT_EQ(task.compute(far, rows).side, 0);
}

TEST(AvoidRobotsTask, TakesTheLeftExitWhenTheRightIsMuchLonger) {
  AvoidRobotsTask task(1.0, 10.0, 4.0, 0.0, 1.5);
  std::vector<Eigen::Vector3d> rows;
  // A neighbour 0.6 rad right of the heading: the left exit is
  // hw − 0.6 + margin, the right one hw + 0.6 + margin, over 1.5 times it.
  FakeView right_of({at(0, 0, 0), at(3 * std::cos(-0.6), 3 * std::sin(-0.6), 0)});
  const AvoidRobotsTask::Liveness l = task.compute(right_of, rows);
  EXPECT_EQ(l.side, +1);
  EXPECT_GT(l.turn, 0.0);
  EXPECT_NEAR(std::atan2(l.drive.y(), l.drive.x()), kHalfWidthAt3 - 0.6 + AvoidRobotsTask::kEscapeMargin, 1e-12);
  // 0.2 rad right: the right exit is within 1.5 times the left one.
  FakeView nearly_ahead({at(0, 0, 0), at(3 * std::cos(-0.2), 3 * std::sin(-0.2), 0)});
  EXPECT_EQ(task.compute(nearly_ahead, rows).side, -1);
}

// The neighbour of TakesTheLeftExit… 0.6 rad right of the heading, now
// with a velocity: moving to the robot's left it crosses the robot's path
// from the right, and the robot gives way, taking the long right exit
// (behind it), not the short left one (across its bow).
TEST(AvoidRobotsTask, GivesWayToARobotCrossingFromTheRight) {
  AvoidRobotsTask task(1.0, 10.0, 4.0, 0.0, 1.5);
  std::vector<Eigen::Vector3d> rows;
  auto moving = [](RobotSnapshot s, double vx, double vy) {
    s.velocity = StateVector(3);
    s.velocity << vx, vy, 0.0;
    return s;
  };
  const RobotSnapshot self = moving(at(0, 0, 0), 1.0, 0.0);
  const RobotSnapshot right = at(3 * std::cos(-0.6), 3 * std::sin(-0.6), 0);
  const double half_width = kHalfWidthAt3, margin = AvoidRobotsTask::kEscapeMargin;
  const double cross = AvoidRobotsTask::kCrossingSpeed;
  // Crossing to the left: the right exit, hw + 0.6 + margin.
  for (const double vy : {1.0, 2 * cross, 1.01 * cross}) {
    FakeView view({self, moving(right, 0.0, vy)});
    const AvoidRobotsTask::Liveness l = task.compute(view, rows);
    EXPECT_EQ(l.side, -1) << vy;
    EXPECT_LT(l.turn, 0.0);
    EXPECT_NEAR(std::atan2(l.drive.y(), l.drive.x()), -(half_width + 0.6 + margin), 1e-12);
  }
  // Across the heading counts, not along it: coming at the robot head-on
  // while drifting left is crossing too; drifting left no faster than the
  // threshold, at rest, moving right or moving along are not.
  FakeView drifting({self, moving(right, -1.0, 0.5)});
  EXPECT_EQ(task.compute(drifting, rows).side, -1);
  for (const Vector2& v : {Vector2(0.0, cross), Vector2(0.0, 0.0), Vector2(0.0, -1.0), Vector2(1.0, 0.0)}) {
    FakeView view({self, moving(right, v.x(), v.y())});
    EXPECT_EQ(task.compute(view, rows).side, +1) << v.transpose();
  }
  // On the left, moving to the right: the robot is the one on the other's
  // right; it keeps the right-hand rule (here the short right exit), and
  // the other gives way.
  const RobotSnapshot left = at(3 * std::cos(0.6), 3 * std::sin(0.6), 0);
  FakeView from_left({self, moving(left, 0.0, -1.0)});
  EXPECT_EQ(task.compute(from_left, rows).side, -1);
  // Once committed, the side is the commitment's, as for every escape.
  FakeView committed({self, moving(right, 0.0, 1.0)});
  EXPECT_EQ(task.compute(committed, rows, +1).side, +1);
}

TEST(AvoidRobotsTask, TheExitClearsOverlappingCones) {
  // Neighbours straight ahead and 60° to the right, both at d = 3: leaving
  // the first cone to the right lands in the second, so the right exit is
  // past the second cone's far edge.
  const double a = -std::numbers::pi / 3;
  FakeView view({at(0, 0, 0), at(3, 0, 0), at(3 * std::cos(a), 3 * std::sin(a), 0)});
  AvoidRobotsTask task(1.0, 10.0, 4.0, 0.0, 1.5);
  std::vector<Eigen::Vector3d> rows;
  const AvoidRobotsTask::Liveness right = task.compute(view, rows, -1);
  EXPECT_NEAR(std::atan2(right.drive.y(), right.drive.x()),
              a - kHalfWidthAt3 - AvoidRobotsTask::kEscapeMargin, 1e-12);
  // Left is the single cone's edge, much shorter: the rule takes it.
  EXPECT_EQ(task.compute(view, rows).side, +1);
}

TEST(AvoidRobotsTask, KeepsItsSideAndSwitchesAfterRestingBlocked) {
  std::vector<RobotSnapshot> robots{at(0, 0, 0), at(3, 0, 0)};
  robots[0].velocity = StateVector::Zero(3);
  FakeView view(robots);
  AvoidRobotsTask task(1.0, 10.0);
  const StateVector q = at(0, 0, 0).q;
  EXPECT_LT(task.update(view).profile.evaluate(0.0, q)[2], 0.0);  // right
  for (int k = 1; view.time_ < AvoidRobotsTask::kFlipTime - 0.3; ++k) {
    view.time_ = 0.25 * k;
    EXPECT_LT(task.update(view).profile.evaluate(0.0, q)[2], 0.0) << view.time_;
  }
  view.time_ += 0.5;  // at rest for longer than kFlipTime: the left
  EXPECT_GT(task.update(view).profile.evaluate(0.0, q)[2], 0.0);
  view.time_ += 0.25;  // and it keeps the left while blocked
  EXPECT_GT(task.update(view).profile.evaluate(0.0, q)[2], 0.0);

  // A robot that moves does not switch.
  robots[0].velocity << 0.5, 0.0, 0.0;
  FakeView moving(robots);
  AvoidRobotsTask other(1.0, 10.0);
  for (int k = 0; k < 40; ++k) {
    moving.time_ = 0.25 * k;
    EXPECT_LT(other.update(moving).profile.evaluate(0.0, q)[2], 0.0) << moving.time_;
  }
}

// A robot at rest that took a side stays blocked until its heading is past
// the cone's edge by the whole escape margin, and turns on to that exit;
// one that took no side, or moves, is free as soon as it is out of the cone.
TEST(AvoidRobotsTask, ARestingRobotKeepsEscapingUntilPastTheMargin) {
  AvoidRobotsTask task(1.0, 10.0, 4.0, 0.0, 1.5);
  std::vector<Eigen::Vector3d> rows;
  // The neighbour's bearing lies half the margin beyond the cone's right
  // edge (seen from the heading, it is to the left): outside the cone.
  const double bearing = kHalfWidthAt3 + 0.5 * AvoidRobotsTask::kEscapeMargin;
  std::vector<RobotSnapshot> robots{at(0, 0, 0), at(3 * std::cos(bearing), 3 * std::sin(bearing), 0)};
  robots[0].velocity = StateVector::Zero(3);
  robots[1].velocity = StateVector::Zero(3);
  FakeView resting(robots);
  EXPECT_EQ(task.compute(resting, rows, 0).side, 0);  // no side taken: free
  const AvoidRobotsTask::Liveness l = task.compute(resting, rows, -1);
  EXPECT_EQ(l.side, -1);
  // The rest of the way to the exit: half the margin, to the right.
  EXPECT_NEAR(std::atan2(l.drive.y(), l.drive.x()), -0.5 * AvoidRobotsTask::kEscapeMargin, 1e-12);
  EXPECT_LT(l.turn, 0.0);
  // Past the whole margin: free.
  const double beyond = kHalfWidthAt3 + 1.01 * AvoidRobotsTask::kEscapeMargin;
  robots[1] = at(3 * std::cos(beyond), 3 * std::sin(beyond), 0);
  robots[1].velocity = StateVector::Zero(3);
  EXPECT_EQ(task.compute(FakeView(robots), rows, -1).side, 0);
  // Moving, the side taken does not widen the cone.
  robots[0].velocity << 0.5, 0.0, 0.0;
  robots[1] = at(3 * std::cos(bearing), 3 * std::sin(bearing), 0);
  robots[1].velocity = StateVector::Zero(3);
  EXPECT_EQ(task.compute(FakeView(robots), rows, -1).side, 0);
}

TEST(AvoidRobotsTask, ExactlyOneOfTwoSideBySideRobotsYields) {
  // Side by side, both heading +y, each slightly ahead of the other's
  // heading line is impossible; put them on a line tilted forward so that
  // each lies in the other's forward half-plane.
  FakeView view({at(0, 0, 0), at(0.2, 5, 0)});
  AvoidRobotsTask task(1.0, 10.0, 0.0, 0.5);
  std::vector<Eigen::Vector3d> rows;
  // Headings (1, 0): robot 0 sees robot 1 at n·h = 0.04 > 0; robot 1 sees
  // robot 0 at n·h < 0: only robot 0 can yield, and only if robot 1 has the
  // higher priority.
  const double b0 = task.compute(view, rows).brake;
  view.self_ = 1;
  const double b1 = task.compute(view, rows).brake;
  EXPECT_EQ(b1, 0.0);
  EXPECT_TRUE(b0 == 0.0 || b0 == 0.5 * 5.0 / 8.0) << b0;
}

TEST(AvoidRobotsTask, YieldsOnlyToRobotsItClosesIn) {
  // The yielding robot y at the origin heading +x, the other 4 m ahead.
  // Which index yields is the fixed priority's choice: find it first, with
  // no velocities known (every neighbour then counts as closing in).
  AvoidRobotsTask task(1.0, 10.0, 0.0, 0.5);
  std::vector<Eigen::Vector3d> rows;
  auto brake = [&](int yielder, const Vector2& v_yielder, const Vector2& v_other) {
    auto moving = [](double x, const Vector2& v) {
      RobotSnapshot r = at(x, 0, 0);
      r.u = InputVector::Zero(2);
      r.velocity = StateVector::Zero(3);
      if (std::isfinite(v.x())) {
        r.velocity << v.x(), v.y(), 0.0;
      } else {
        r.velocity.resize(0);  // unknown
      }
      return r;
    };
    std::vector<RobotSnapshot> robots;
    robots.push_back(yielder == 0 ? moving(0, v_yielder) : moving(4, v_other));
    robots.push_back(yielder == 0 ? moving(4, v_other) : moving(0, v_yielder));
    FakeView view(robots);
    view.self_ = yielder;
    return task.compute(view, rows).brake;
  };
  const Vector2 unknown(std::numeric_limits<double>::quiet_NaN(), 0.0);
  const int yielder = brake(0, unknown, unknown) > 0 ? 0 : 1;
  ASSERT_GT(brake(yielder, unknown, unknown), 0.0);
  EXPECT_EQ(brake(1 - yielder, unknown, unknown), 0.0);  // the other has the robot behind it
  EXPECT_GT(brake(yielder, Vector2(1, 0), Vector2(0, 0)), 0.0);  // closing in at 1 m/s
  EXPECT_EQ(brake(yielder, Vector2(1, 0), Vector2(1, 0)), 0.0);  // moving together (a formation)
  EXPECT_EQ(brake(yielder, Vector2(0, 0), Vector2(1, 0)), 0.0);  // the other pulls away
  EXPECT_EQ(brake(yielder, Vector2(1, 0), Vector2(0.96, 0)), 0.0);  // closing below kRestSpeed
}

TEST(AvoidRobotsTask, CoincidentRobotsGetMirroredRows) {
  FakeView view({at(1, 1, 0), at(1, 1, 0)});
  AvoidRobotsTask task(1.0, 10.0);
  std::vector<Eigen::Vector3d> a, b;
  task.compute(view, a);
  view.self_ = 1;
  task.compute(view, b);
  ASSERT_EQ(a.size(), 1u);
  const double margin = task.rounding_margin(Vector2(1, 1), Vector2(1, 1));
  EXPECT_EQ(a[0], Eigen::Vector3d(1, 0, 0 - margin));  // n·y ≤ 1 + (0 − 2)/2 − μ
  EXPECT_EQ(b[0], Eigen::Vector3d(-1, 0, -2 - margin));
}

TEST(AvoidRobotsTask, RefusesBadParameters) {
  auto message = [](auto make) {
    try {
      make();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_EQ(message([] { AvoidRobotsTask(0.0, 1.0); }),
            "avoid_robots: radius must be a finite number > 0 m (got 0)");
  EXPECT_EQ(message([] { AvoidRobotsTask(1.0, 2.0); }),
            "avoid_robots: range must be a finite number > 2·radius = 2 m (got 2)");
  EXPECT_EQ(message([] { AvoidRobotsTask(1.0, 3.0, -1.0); }),
            "avoid_robots: pass_gain must be a finite number >= 0 rad/s (got -1)");
  EXPECT_EQ(message([] { AvoidRobotsTask(1.0, 3.0, 1.0, -2.0); }),
            "avoid_robots: yield_gain must be a finite number >= 0 m/s (got -2)");
  EXPECT_EQ(message([] { AvoidRobotsTask(1.0, 10.0, 1.0, 1.0, -0.5); }),
            "avoid_robots: slide_speed must be a finite number >= 0 m/s (got -0.5)");
}

}  // namespace
}  // namespace viabot
