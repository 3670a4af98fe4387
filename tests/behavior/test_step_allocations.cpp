// Issue 2, point 5: the per-step path (BehaviorAutomaton::step → the
// controller → the exact motion RobotModel::advance) allocates nothing in
// steady state. Counted with the counting allocator of
// tests/support/counting_allocator.hpp, which replaces malloc and every
// operator new in this program.
//
// Steady state: the automaton is built and reset, and its sets are loaded,
// before counting starts (construction and update_sets() may allocate; they
// run at the supervisor's rate). Every step after that is counted, across
// mode switches and searched commands.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "support/counting_allocator.hpp"
#include "viabot/behavior/behavior_automaton.hpp"
#include "viabot/models/car_like.hpp"
#include "viabot/models/unicycle.hpp"

namespace viabot {
namespace {

using viabot::testing::AllocationCounter;

constexpr double kDt = 0.01;

StateVector pose(double x, double y, double theta) {
  StateVector q(3);
  q << x, y, theta;
  return q;
}

Behavior elliptic_in(const Polytope& set, const Polytope& hard = Polytope(2)) {
  Behavior forward{"forward", set, hard, VelocityProfile::forward(), {}};
  Behavior left{"left", set, hard, VelocityProfile::turn_left(), {}};
  const std::array parts{forward, left};
  return compose(parts, "elliptic");
}

struct Counted {
  std::size_t allocations = 0;
  std::size_t bytes = 0;
  int steps = 0;
  int searched = 0;  // z0 steps whose command is not the projection
  int viable = 0;
  int not_viable = 0;
  int switches = 0;
};

// Runs `steps` steps from q, counting allocations of step() and advance()
// only (the bookkeeping of this test is outside the counted region).
Counted run_counted(const RobotModel& model, BehaviorAutomaton& automaton, StateVector q, int steps) {
  Counted c;
  automaton.reset(0.0, q);
  for (int k = 0; k < steps; ++k) {
    AllocationCounter counter;
    const StepResult r = automaton.step(k * kDt, q);
    const StateVector next = model.advance(q, r.u, kDt);
    c.allocations += counter.allocations();
    c.bytes += counter.bytes();
    ++c.steps;
    if (r.mode == Mode::kViable) {
      ++c.viable;
      const InputVector proj =
          model.project_velocity(q, automaton.behavior().profile.evaluate(k * kDt, q));
      if (r.u != proj) ++c.searched;
    } else {
      ++c.not_viable;
    }
    if (r.has(StepStatus::kEnteredSet) || r.has(StepStatus::kLeftSet)) ++c.switches;
    q = next;
  }
  return c;
}

class StepAllocations : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(viabot::testing::counting_allocator_linked()); }
};

TEST_F(StepAllocations, CounterSeesAnAllocation) {
  // The harness itself: a heap vector is counted, so zero below means zero.
  AllocationCounter counter;
  std::vector<double>* v = new std::vector<double>(100, 1.0);
  const std::size_t seen = counter.allocations();
  delete v;
  EXPECT_GE(seen, 1u);
}

TEST_F(StepAllocations, Fig4SequenceUnicycle) {
  // The paper's Fig. 4: from outside (z1, stabilizer), entry (crossing
  // located by bisection), then z0 circling and grazing the border.
  const Unicycle model(0.1, 1.0);
  BehaviorAutomaton automaton(model, elliptic_in(Polytope::regular_polygon(15, 0.3)), kDt);
  const Counted c = run_counted(model, automaton, pose(0.6, 0.4, 0.0), 4000);
  EXPECT_EQ(c.allocations, 0u) << c.bytes << " bytes";
  EXPECT_GT(c.not_viable, 0);
  EXPECT_GT(c.viable, 1000);
  EXPECT_GE(c.switches, 1);
}

TEST_F(StepAllocations, InteriorSteps) {
  // Deep inside a large set: no facet within reach.
  const Unicycle model(0.1, 1.0);
  BehaviorAutomaton automaton(model, elliptic_in(Polytope::regular_polygon(15, 3.0)), kDt);
  const Counted c = run_counted(model, automaton, pose(0.0, 0.0, 0.0), 1000);
  EXPECT_EQ(c.allocations, 0u) << c.bytes << " bytes";
  EXPECT_EQ(c.viable, 1000);
  EXPECT_EQ(c.searched, 0);
}

TEST_F(StepAllocations, BorderStepsAreSearchedAndAllocateNothing) {
  // On a facet, heading outward: the command must be searched at each step
  // until the heading has turned along the border. Several facets and a
  // vertex, several headings.
  const Unicycle model(0.1, 1.0);
  const Polytope arena = Polytope::regular_polygon(15, 0.3);
  BehaviorAutomaton automaton(model, elliptic_in(arena), kDt);
  int searched = 0;
  for (int j = 0; j < 8; ++j) {
    SCOPED_TRACE(j);
    const int i = 2 * j;
    const Vector2 n(arena.A()(i, 0), arena.A()(i, 1));
    const Vector2 tangent(-n.y(), n.x());
    const double half = arena.b()[i] * std::tan(std::numbers::pi / 15);
    const Vector2 x = arena.b()[i] * n + (j == 7 ? half : 0.2 * (j - 3) * half) * tangent;
    const double heading = std::atan2(tangent.y(), tangent.x()) - (0.05 + 0.05 * j);
    const Counted c = run_counted(model, automaton, pose(x.x(), x.y(), heading), 200);
    EXPECT_EQ(c.allocations, 0u) << c.bytes << " bytes";
    EXPECT_EQ(c.not_viable, 0);
    searched += c.searched;
  }
  EXPECT_GT(searched, 100);  // the search did run
}

TEST_F(StepAllocations, NotViableWithAHardSet) {
  // z1 with a hard set: the stabilizer's command replaced by the admissible
  // input nearest to it with respect to the hard set (a wall the straight
  // way to the target crosses).
  const Unicycle model(0.1, 1.0);
  const Polytope soft = Polytope::regular_polygon(15, 0.3);
  const Eigen::Vector3d wall[] = {{0.0, 1.0, 0.45}};  // y ≤ 0.45
  const Polytope hard = Polytope::from_halfplanes(wall);
  BehaviorAutomaton automaton(model, elliptic_in(soft, hard), kDt);
  const Counted c = run_counted(model, automaton, pose(1.2, 0.45, 2.5), 3000);
  EXPECT_EQ(c.allocations, 0u) << c.bytes << " bytes";
  EXPECT_GT(c.not_viable, 100);
}

TEST_F(StepAllocations, CarFig4Sequence) {
  const CarLike model(0.1, 0.2);
  BehaviorAutomaton automaton(model, elliptic_in(Polytope::regular_polygon(15, 0.3)), kDt);
  const Counted c = run_counted(model, automaton, pose(0.6, 0.4, 0.0), 4000);
  EXPECT_EQ(c.allocations, 0u) << c.bytes << " bytes";
  EXPECT_GT(c.not_viable, 0);
}

// The supervisor's side of a fleet step: update_sets() with hard sets
// whose row count changes at every instant, as robot avoidance's are in a
// crowd. Once the automaton's buffers have held the most rows, nothing is
// allocated; nor when the position, given as the witness, lies on a row's
// outer side by an ulp (a robot the z0 command holds on its row), which
// would otherwise be settled by the emptiness LP.
TEST_F(StepAllocations, SetUpdatesWithChangingRowCountsAllocateNothingOnceGrown) {
  const Unicycle model(2.0, 2.0);
  Behavior behavior{"go", Polytope(2), Polytope(2), VelocityProfile::forward(), {}};
  BehaviorAutomaton automaton(model, behavior, kDt);
  const Vector2 x(3.25, -1.5);
  automaton.reset(0.0, pose(x.x(), x.y(), 0.3));
  // k rows about x, the first through x itself and just past it (x outside
  // by rounding), the others 0.1 m away.
  auto rows_about = [&](int k) {
    std::vector<Eigen::Vector3d> rows;
    for (int j = 0; j < k; ++j) {
      const double a = 0.7 + 2.0 * std::numbers::pi * j / 6;
      const Vector2 n(std::cos(a), std::sin(a));
      const double through = n.dot(x);
      rows.emplace_back(n.x(), n.y(), j == 0 ? std::nextafter(through, -1e300) : through + 0.1);
    }
    return Polytope::from_halfplanes(rows);
  };
  const std::array counts{3, 0, 6, 1, 5, 2, 6, 0, 4};
  std::vector<Polytope> sets;
  for (int k : counts) sets.push_back(rows_about(k));
  ASSERT_GT(sets[0].max_violation(x), 0.0) << "the witness is outside the first row";
  const Polytope whole(2);
  auto cycle = [&] {
    AllocationCounter counter;
    for (std::size_t i = 0; i < sets.size(); ++i) {
      const std::uint32_t status = automaton.update_sets(whole, sets[i], 0.01 * static_cast<double>(i), Vector2::Zero(), &x);
      EXPECT_EQ(status, StepStatus::kNone) << i;
    }
    return counter.allocations();
  };
  cycle();  // grows the buffers
  EXPECT_EQ(cycle(), 0u);
  EXPECT_EQ(cycle(), 0u);
}

// A robot outside an unbounded set (a half-plane, a wedge) finds its z1
// target when it steps: C within a box about its projection, and that
// set's Chebyshev centre, in buffers kept per thread. Once they have grown,
// entering z1 again and again allocates nothing.
TEST_F(StepAllocations, UnboundedSetTargetsAllocateNothingOnceGrown) {
  const Unicycle model(2.0, 2.0);
  Behavior behavior{"go", Polytope(2), Polytope(2), VelocityProfile::forward(), {}};
  BehaviorAutomaton automaton(model, behavior, kDt);
  std::vector<Polytope> softs;
  for (int k = 0; k < 6; ++k) {
    std::vector<Eigen::Vector3d> rows;
    for (int j = 0; j <= k % 3; ++j) {
      const double a = 0.3 * k + 0.9 * j;
      rows.emplace_back(std::cos(a), std::sin(a), -2.0);  // the origin outside
    }
    softs.push_back(Polytope::from_halfplanes(rows));
  }
  const Eigen::Vector3d wall(0.0, 1.0, 40.0);
  const Polytope hard = Polytope::from_halfplanes(std::span<const Eigen::Vector3d>(&wall, 1));
  const Polytope whole(2);
  const StateVector q = pose(0.0, 0.0, 0.0);
  auto cycle = [&] {
    AllocationCounter counter;
    for (std::size_t i = 0; i < softs.size(); ++i) {
      const double t = 0.01 * static_cast<double>(i);
      automaton.update_sets(softs[i], i % 2 == 0 ? hard : whole, t);
      automaton.reset(t, q);
      EXPECT_EQ(automaton.step(t, q).mode, Mode::kNotViable) << i;
    }
    return counter.allocations();
  };
  cycle();  // grows the buffers
  EXPECT_EQ(cycle(), 0u);
  EXPECT_EQ(cycle(), 0u);
}

// A supervisor recomposes each robot's profile at every instant: the tasks'
// single-term profiles and their sum, written in place, allocate nothing
// once each has held that many terms.
TEST_F(StepAllocations, ProfileAssignmentsAllocateNothingOnceGrown) {
  const VelocityProfile base = VelocityProfile::sum({VelocityProfile::forward(), VelocityProfile::turn_left()});
  VelocityProfile slot, drift, composed;
  StateVector c(3);
  auto cycle = [&](int k) {
    AllocationCounter counter;
    for (int i = 0; i < 50; ++i) {
      const double s = 0.01 * (i + k);
      slot.assign_track(Vector2(s, -s), 0.1 * s, 1.0);
      c << s, 0.0, -s;
      drift.assign_constant(c);
      const std::array<const VelocityProfile*, 3> parts{&drift, &base, &slot};
      composed.assign_sum(i % 3 == 0 ? std::span<const VelocityProfile* const>(parts).first(2)
                                     : std::span<const VelocityProfile* const>(parts));
      slot.assign_go_to(Vector2(1.0, s), 0.5);
    }
    return counter.allocations();
  };
  EXPECT_GT(cycle(0), 0u);
  EXPECT_EQ(cycle(1), 0u);
  EXPECT_EQ(composed.terms().size(), 4u);
}

}  // namespace
}  // namespace viabot
