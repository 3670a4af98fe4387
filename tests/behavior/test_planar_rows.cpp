#include "viabot/behavior/planar_rows.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "support/random.hpp"

namespace viabot {
namespace {

using testing::Random;

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

struct Visited {
  int row;
  double slack;
};

// The scalar definitions the vectorized passes must reproduce to the bit.
double scalar_least(const PlanarRows& rows, const Vector2& x) {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < rows.size(); ++i) m = std::min(m, rows.slack(i, x));
  return m;
}

std::vector<Visited> scalar_within(const PlanarRows& rows, const Vector2& x, double reach) {
  std::vector<Visited> out;
  for (int i = 0; i < rows.size(); ++i) {
    const double s = rows.slack(i, x);
    if (!(s > reach)) out.push_back({i, s});
  }
  return out;
}

std::vector<Visited> vector_within(const PlanarRows& rows, const Vector2& x, double reach) {
  std::vector<Visited> out;
  rows.for_each_within(x, reach, [&](int i, double s) { out.push_back({i, s}); });
  return out;
}

TEST(PlanarRows, WholePlaneHasNoRows) {
  const PlanarRows rows(Polytope::whole_space(2));
  EXPECT_EQ(rows.size(), 0);
  EXPECT_EQ(rows.least_slack(Vector2(1, 2)), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(vector_within(rows, Vector2(1, 2), 1e300).empty());
}

// Property: over random polygons of 1 to 40 facets (every remainder of the
// padding to four rows), random points and reaches, least_slack() is the
// scalar minimum and for_each_within() visits exactly the scalar filter's
// rows, in order, with bit-identical slacks; the padding rows are never
// visited.
TEST(PlanarRows, VectorizedPassesEqualTheScalarDefinitions) {
  Random rng(11);
  int visited = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    SCOPED_TRACE("seed 11 trial " + std::to_string(trial));
    const int facets = rng.integer(3, 40);
    const double radius = rng.log_uniform(1e-3, 1e4);
    const Vector2 center = rng.point(radius);
    Polytope p = Polytope::regular_polygon(facets, radius, center, rng.uniform(0, 6.3));
    if (rng.coin(0.15)) {  // one or two half-planes: fewer rows than one register round
      std::vector<Eigen::Vector3d> half;
      const int count = rng.integer(1, 2);
      for (int k = 0; k < count; ++k) {
        const double a = rng.uniform(0, 6.3);
        half.emplace_back(std::cos(a), std::sin(a), rng.uniform(-radius, radius));
      }
      p = Polytope::from_halfplanes(half);
    }
    const PlanarRows rows(p);
    ASSERT_EQ(rows.size(), p.num_facets());
    const Vector2 x = rng.point(2 * radius);
    const double reach = rng.coin(0.05) ? std::numeric_limits<double>::quiet_NaN() : rng.uniform(-0.5, 1.5) * radius;
    EXPECT_EQ(bits(rows.least_slack(x)), bits(scalar_least(rows, x)));
    const auto expected = scalar_within(rows, x, reach);
    const auto got = vector_within(rows, x, reach);
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_EQ(got[k].row, expected[k].row);
      EXPECT_EQ(bits(got[k].slack), bits(expected[k].slack));
    }
    visited += static_cast<int>(got.size());
  }
  EXPECT_GT(visited, 20000);  // the filter is exercised, not only empty
}

TEST(PlanarRows, NaNSlackIsVisitedAsInTheScalarTest) {
  const PlanarRows rows(Polytope::regular_polygon(5, 1.0));
  const Vector2 x(std::numeric_limits<double>::quiet_NaN(), 0.0);
  const auto got = vector_within(rows, x, 1.0);
  ASSERT_EQ(got.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(got[static_cast<std::size_t>(i)].row, i);
}

// The rows live in one heap block behind one pointer: a copy has its own
// (changing the original leaves it), a move takes it, and rows that shrink
// to the whole plane and grow again read only their new rows.
TEST(PlanarRows, CopiesOwnTheirRowsAndAssignmentsReplaceThem) {
  const Polytope pentagon = Polytope::regular_polygon(5, 1.0);
  const Polytope square = Polytope::box(Vector2(-2, -2), Vector2(2, 2));
  const Vector2 x(0.25, -0.5);
  PlanarRows rows(pentagon);
  const PlanarRows copy(rows);
  rows.assign(square);
  EXPECT_EQ(copy.size(), 5);
  EXPECT_EQ(bits(copy.least_slack(x)), bits(PlanarRows(pentagon).least_slack(x)));
  EXPECT_EQ(rows.size(), 4);
  EXPECT_EQ(bits(rows.least_slack(x)), bits(scalar_least(rows, x)));

  PlanarRows assigned;
  assigned = copy;
  EXPECT_EQ(assigned.size(), 5);
  assigned = PlanarRows();  // the whole plane
  EXPECT_EQ(assigned.size(), 0);
  EXPECT_EQ(assigned.least_slack(x), std::numeric_limits<double>::infinity());

  PlanarRows moved(std::move(rows));
  EXPECT_EQ(moved.size(), 4);
  moved.assign(Polytope::whole_space(2));
  EXPECT_EQ(moved.size(), 0);
  EXPECT_EQ(moved.least_slack(x), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(vector_within(moved, x, 1e300).empty());
  moved.assign(pentagon);
  EXPECT_EQ(moved.size(), 5);
  EXPECT_EQ(bits(moved.least_slack(x)), bits(scalar_least(copy, x)));
}

}  // namespace
}  // namespace viabot
