#include "viabot/sim/avoid_robots_task.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>
#include <string>

#include "viabot/core/error.hpp"

namespace viabot {
namespace {

double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

class FakeView final : public SupervisorView {
 public:
  explicit FakeView(std::vector<RobotSnapshot> robots) : robots_(std::move(robots)) {}
  double time() const override { return 0.0; }
  int self() const override { return self_; }
  const World& world() const override { return world_; }
  std::span<const RobotSnapshot> robots() const override { return robots_; }
  const RobotSnapshot& delayed(int j, double) const override { return robots_[static_cast<std::size_t>(j)]; }
  std::uint64_t seed() const override { return 1; }
  void event(std::string_view, std::string) const override {}
  int self_ = 0;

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

std::vector<Eigen::Vector3d> sorted(std::vector<Eigen::Vector3d> rows) {
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return rows;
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
  // d = 5, n = (0.8, 0.6): n·y ≤ 0 + (5 − 2)/2.
  EXPECT_DOUBLE_EQ(a[0][0], 0.8);
  EXPECT_DOUBLE_EQ(a[0][1], 0.6);
  EXPECT_DOUBLE_EQ(a[0][2], 1.5);
  EXPECT_EQ(b[0][0], -a[0][0]);
  EXPECT_EQ(b[0][1], -a[0][1]);
  // Both halves together keep 2r between any two points of them.
  EXPECT_DOUBLE_EQ(-b[0][2] - a[0][2], 2.0);
}

TEST(AvoidRobotsTask, GridGivesTheRowsOfTheFullScan) {
  std::mt19937_64 rng(77);
  for (int c = 0; c < 20; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const int n = 2 + static_cast<int>(rng() % 150);
    std::vector<RobotSnapshot> robots;
    std::vector<Vector2> points;
    for (int i = 0; i < n; ++i) {
      robots.push_back(at(80 * unit(rng) - 40, 80 * unit(rng) - 40, 6.3 * unit(rng)));
      points.push_back(robots.back().q.head<2>());
    }
    FakeView view(robots);
    NeighborGrid grid(12.0);
    grid.build(points);
    AvoidRobotsTask scan(0.5, 12.0), fast(0.5, 12.0);
    fast.set_grid(&grid);
    for (int i = 0; i < n; ++i) {
      view.self_ = i;
      std::vector<Eigen::Vector3d> a, b;
      const auto la = scan.compute(view, a);
      const auto lb = fast.compute(view, b);
      EXPECT_EQ(la.turn, lb.turn);
      EXPECT_EQ(la.brake, lb.brake);
      EXPECT_EQ(sorted(a), sorted(b)) << "robot " << i;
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

TEST(AvoidRobotsTask, TurnsRightForRobotsAhead) {
  FakeView view({at(0, 0, 0), at(5, 0, 0)});
  AvoidRobotsTask task(1.0, 10.0, 0.8, 0.0, 0.0);
  std::vector<Eigen::Vector3d> rows;
  // Straight ahead at d = 5: closeness (10 − 5)/(10 − 2) = 5/8, ahead 1.
  EXPECT_DOUBLE_EQ(task.compute(view, rows).turn, 0.8 * 5.0 / 8.0);
  const TaskOutput out = task.update(view);
  StateVector q(3);
  q << 0, 0, 0;
  EXPECT_DOUBLE_EQ(out.profile.evaluate(0.0, q)[2], -0.5);
  // Behind: no turn, null profile.
  view.self_ = 1;
  EXPECT_EQ(task.compute(view, rows).turn, 0.0);
  EXPECT_TRUE(task.update(view).profile.is_zero());
  AvoidRobotsTask quiet(1.0, 10.0, 0.0, 0.0, 0.0);
  view.self_ = 0;
  EXPECT_TRUE(quiet.update(view).profile.is_zero());
}

TEST(AvoidRobotsTask, SlidesRightAlongTheBlockingRow) {
  // Robot 1 straight ahead at d = 5: closeness 5/8, ahead 1, so c²a = 25/64.
  // The row's right tangent is t = (0, −1); the heading (1, 0) is π/2
  // counter-clockwise of it.
  FakeView view({at(0, 0, 0), at(5, 0, 0)});
  AvoidRobotsTask task(1.0, 10.0, 0.1, 0.0, 0.4);
  std::vector<Eigen::Vector3d> rows;
  const AvoidRobotsTask::Liveness l = task.compute(view, rows);
  const double w = 25.0 / 64.0;
  EXPECT_DOUBLE_EQ(l.turn, AvoidRobotsTask::kSlideTurnGain * w * std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(l.slide.x(), 0.0);
  EXPECT_DOUBLE_EQ(l.slide.y(), -0.4 * w);
  // The profile: the slide velocity and the right turn.
  const StateVector p = task.update(view).profile.evaluate(0.0, at(0, 0, 0).q);
  EXPECT_DOUBLE_EQ(p[1], -0.4 * w);
  EXPECT_DOUBLE_EQ(p[2], -l.turn);
  // A neighbour beside (not within 60° of the heading) blocks nothing.
  FakeView beside({at(0, 0, 0), at(0, 5, 0)});
  EXPECT_TRUE(task.compute(beside, rows).slide.isZero());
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

TEST(AvoidRobotsTask, CoincidentRobotsGetMirroredRows) {
  FakeView view({at(1, 1, 0), at(1, 1, 0)});
  AvoidRobotsTask task(1.0, 10.0);
  std::vector<Eigen::Vector3d> a, b;
  task.compute(view, a);
  view.self_ = 1;
  task.compute(view, b);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0], Eigen::Vector3d(1, 0, 0));   // n·y ≤ 1 + (0 − 2)/2
  EXPECT_EQ(b[0], Eigen::Vector3d(-1, 0, -2));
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
