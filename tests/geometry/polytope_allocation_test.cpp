// The per-step members of Polytope allocate nothing (polytope.hpp): facet
// access, max_violation, contains(point), the planar projection, and, once
// their buffers have grown, the Chebyshev ball and the in-place intersection.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/counting_allocator.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot {
namespace {

TEST(PolytopeAllocation, PerStepMembersAllocateNothing) {
  ASSERT_TRUE(testing::counting_allocator_linked());
  const Polytope P = Polytope::regular_polygon(15, 0.3, Vector2(1, 2), 0.1);
  const Polytope S = Polytope::box(Vector2(0, 0), Vector2(1, 0));  // zero width
  const Polytope B3 = Polytope::box(Vector::Zero(3), Vector::Ones(3));
  const Eigen::Vector3d y3(2, -1, 0.5);
  double sink = 0.0;
  testing::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    const Vector2 y(1 + 0.01 * k, 2 - 0.02 * k);
    sink += P.max_violation(y);
    sink += P.contains(y, 1e-12) ? 1.0 : 0.0;
    sink += P.project_2d(y).sum();
    sink += P.project_2d(Vector2(5, 5 + k)).sum();  // far outside, at a vertex
    sink += S.project_2d(y).sum();
    sink += P.A()(k % 15, 0) + P.b()[k % 15];
    sink += B3.max_violation(y3);
    sink += B3.contains(y3, 0.0) ? 1.0 : 0.0;
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

// A supervisor rebuilds a robot's set at every instant with a row count
// that changes: assign_halfplanes() into a polytope, copying it into
// another (the automaton's), and loading its planar rows, allocate nothing
// once each has held the most rows.
TEST(PolytopeAllocation, ReassignedPolytopesKeepTheirBuffers) {
  ASSERT_TRUE(testing::counting_allocator_linked());
  std::vector<std::vector<Eigen::Vector3d>> sizes;
  for (int k : {3, 0, 7, 1, 7, 5, 2}) {
    std::vector<Eigen::Vector3d> rows;
    for (int j = 0; j < k; ++j) rows.emplace_back(std::cos(j + 0.5), std::sin(j + 0.5), 1.0 + j);
    sizes.push_back(rows);
  }
  Polytope built(2), copy(2);
  auto cycle = [&] {
    testing::AllocationCounter counter;
    for (const auto& rows : sizes) {
      built.assign_halfplanes(rows);
      copy = built;
      EXPECT_EQ(copy.num_facets(), static_cast<int>(rows.size()));
    }
    return counter.allocations();
  };
  EXPECT_GT(cycle(), 0u);  // the first cycle grows the buffers (the count sees them)
  EXPECT_EQ(cycle(), 0u);
  EXPECT_EQ(cycle(), 0u);
}

// What a moving bounded set costs the automaton at every supervisor
// instant: C = C_s ∩ C_h built in place, its Chebyshev ball into a kept
// Ball, and an emptiness question. Row counts change from one set to the
// next; once the buffers (the polytope's, the ball's, and this thread's LP
// and sorting buffers) have held the most, nothing is allocated.
TEST(PolytopeAllocation, ChebyshevBallsAndIntersectionsKeepTheirBuffers) {
  ASSERT_TRUE(testing::counting_allocator_linked());
  std::vector<Polytope> slots, rows;
  for (int k : {8, 3, 12, 5}) slots.push_back(Polytope::regular_polygon(k, 0.6, Vector2(0.1 * k, -0.2 * k), 0.3 * k));
  for (int k : {0, 2, 6, 1}) {
    std::vector<Eigen::Vector3d> halfplanes;
    for (int j = 0; j < k; ++j) halfplanes.emplace_back(std::cos(j + 0.5), std::sin(j + 0.5), 0.2 + 0.1 * j);
    rows.push_back(Polytope::from_halfplanes(halfplanes));
  }
  Polytope both(2);
  Polytope::Ball ball;
  double sink = 0.0;
  auto cycle = [&] {
    testing::AllocationCounter counter;
    for (const Polytope& slot : slots) {
      for (const Polytope& hard : rows) {
        both.assign_intersection(slot, hard);
        both.chebyshev_ball(ball);
        sink += ball.center.sum() + ball.radius;
        sink += both.is_empty() ? 1.0 : 0.0;
        sink += both.is_empty(ball) ? 1.0 : 0.0;  // from its own ball, as is_empty(Ball) asks
      }
    }
    return counter.allocations();
  };
  EXPECT_GT(cycle(), 0u);  // the first cycle grows the buffers
  EXPECT_EQ(cycle(), 0u);
  EXPECT_EQ(cycle(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace viabot
