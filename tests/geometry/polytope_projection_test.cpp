// Polytope::project / project_2d / project_with_multipliers / distance:
// closed forms, seeded property tests against the KKT conditions and an
// independent brute-force active-set enumeration, and degenerate cases.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "random_sets.hpp"
#include "viabot/core/error.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot {
namespace {

using test::Rng;
using test::uniform;

// The documented feasibility of π(y): violation ≤ scaled_tolerance(max(scale, ‖π(y)‖∞)).
double tol_of(const Polytope& P, const Vector& x) {
  return scaled_tolerance(std::max(P.scale(), x.lpNorm<Eigen::Infinity>()));
}

// KKT conditions of min ½‖x − y‖² s.t. Ax ≤ b at the returned certificate,
// scaled by the size of the numbers involved.
void expect_kkt(const Polytope& P, const Vector& y, const Polytope::Projection& pr) {
  const double s = std::max({1.0, P.scale(), y.lpNorm<Eigen::Infinity>()});
  Vector station = pr.point - y;
  ASSERT_EQ(pr.active.size(), pr.multipliers.size());
  ASSERT_LE(static_cast<int>(pr.active.size()), P.dim());
  for (std::size_t k = 0; k < pr.active.size(); ++k) {
    const int i = pr.active[k];
    const double lambda = pr.multipliers[k];
    EXPECT_GE(lambda, 0.0);
    station += lambda * P.A().row(i).transpose();
    const double slack = P.b()[i] - P.A().row(i).dot(pr.point);
    EXPECT_LE(std::abs(lambda * slack), 1e-12 * s * std::max(1.0, lambda)) << "complementarity " << i;
  }
  // λ·a carries rounding ε·λ: between facets nearly parallel the
  // multipliers grow like 1/angle (the seed-offset soak met residuals of
  // 2e-12 to 7e-12 at λ of 10⁴ to 5·10⁴), so the bound scales as
  // complementarity's does.
  double largest = 1.0;
  for (const double lambda : pr.multipliers) largest = std::max(largest, lambda);
  EXPECT_LE(station.lpNorm<Eigen::Infinity>(), 1e-12 * s * largest) << "stationarity";
  EXPECT_LE(P.max_violation(pr.point), tol_of(P, pr.point)) << "primal feasibility";
}

// Every property of one projection; `ref` compares with the brute force.
void check_projection(const Polytope& P, const Vector& y, const Vector& y2, bool ref) {
  const Vector x = P.project(y);
  const double tol = tol_of(P, x);
  ASSERT_EQ(x.size(), P.dim());
  EXPECT_LE(P.max_violation(x), tol) << "in the set";
  const Vector xx = P.project(x);
  EXPECT_LE((xx - x).lpNorm<Eigen::Infinity>(), tol) << "idempotent";
  const Vector x2 = P.project(y2);
  EXPECT_LE((x - x2).norm(), (y - y2).norm() + tol) << "non-expansive";
  const Polytope::Projection pr = P.project_with_multipliers(y);
  expect_kkt(P, y, pr);
  EXPECT_LE((pr.point - x).lpNorm<Eigen::Infinity>(), 1e-12 * std::max(1.0, P.scale()));
  EXPECT_NEAR(P.distance(y), (x - y).norm(), 1e-12 * std::max(1.0, P.scale()));
  if (P.dim() == 2) {
    const Vector2 x2d = P.project_2d(Vector2(y[0], y[1]));
    EXPECT_EQ(x2d[0], x[0]);
    EXPECT_EQ(x2d[1], x[1]);
  }
  if (ref) {
    const double scale = std::max(1.0, P.scale());
    const auto bf = test::brute_force_projection(P, y, 1e-10 * scale);
    ASSERT_TRUE(bf.has_value());
    // The same point; or else the brute force's is no better: farther from
    // y, or outside P by more than the bound the answer is held to (4·tol,
    // its rounding included). Its candidates may lie 1e-10·scale outside,
    // and between facets a few degrees apart such a point can be 2e-8
    // closer to y than the projection: the seed-offset soak met 20 of those
    // in 200 draws of this test (each answer inside P and at KKT), and one
    // where the brute force, its own solve rounding outside, picked a
    // farther point.
    if ((*bf - x).norm() > 1e-9 * scale) {
      const bool bf_closer = (*bf - y).norm() < (x - y).norm();
      EXPECT_FALSE(bf_closer && P.max_violation(*bf) <= 4.0 * tol)
          << "brute force " << bf->transpose() << ", outside by " << P.max_violation(*bf);
    }
  }
}

struct Family {
  const char* name;
  std::function<Polytope(Rng&, const Vector2&)> make;
};

const std::vector<Family>& planar_families() {
  static const std::vector<Family> f = {
      {"hull", [](Rng& g, const Vector2& c) { return test::random_hull(g, c, 1.0); }},
      {"halfplanes",
       [](Rng& g, const Vector2& c) {
         return test::random_halfspaces(g, c, 1.0, test::uniform_int(g, 1, 12));
       }},
      {"regular", [](Rng& g, const Vector2& c) { return test::random_regular(g, c, 1.0); }},
  };
  return f;
}

TEST(Projection, BoxIsComponentwiseClamp) {
  Rng g(20240601);
  for (int n : {2, 3, 5}) {
    for (int c = 0; c < 4000; ++c) {
      SCOPED_TRACE("seed 20240601, dim " + std::to_string(n) + ", case " + std::to_string(c));
      Vector lo(n), hi(n), y(n);
      for (int k = 0; k < n; ++k) {
        lo[k] = uniform(g, -2, 2);
        hi[k] = (c % 7 == 0 && k == 0) ? lo[k] : lo[k] + uniform(g, 0, 3);  // some degenerate
        y[k] = uniform(g, -6, 6);
      }
      const Polytope B = Polytope::box(lo, hi);
      const Vector x = B.project(y);
      const Vector clamp = y.cwiseMax(lo).cwiseMin(hi);
      EXPECT_LE((x - clamp).lpNorm<Eigen::Infinity>(), 4 * kEps * 8) << y.transpose();
      expect_kkt(B, y, B.project_with_multipliers(y));
    }
  }
}

TEST(Projection, PlanarPropertiesAgainstBruteForce) {
  constexpr std::uint64_t kSeed = 7;
  Rng g(kSeed);
  int cases = 0;
  for (const Family& fam : planar_families()) {
    for (const Vector2& center : {Vector2(0, 0), Vector2(1e4, -1e4)}) {
      for (int c = 0; c < 4000; ++c, ++cases) {
        SCOPED_TRACE(std::string("seed 7, family ") + fam.name + ", center " +
                     std::to_string(center.x()) + ", case " + std::to_string(c));
        const Polytope P = fam.make(g, center);
        SCOPED_TRACE(test::exact_rows(P));
        const Vector y = test::random_point(g, Vector(center), 3.0);
        const Vector y2 = test::random_point(g, Vector(center), 3.0);
        check_projection(P, y, y2, true);
      }
    }
  }
  EXPECT_EQ(cases, 24000);
}

TEST(Projection, ThreeDimensionalPropertiesAgainstBruteForce) {
  Rng g(11);
  for (const Vector& center : {Vector(Vector::Zero(3)), Vector(Vector::Constant(3, 1e4))}) {
    for (int c = 0; c < 6000; ++c) {
      SCOPED_TRACE("seed 11, center " + std::to_string(center[0]) + ", case " + std::to_string(c));
      const Polytope P = test::random_halfspaces(g, center, 1.0, test::uniform_int(g, 1, 10));
      const Vector y = test::random_point(g, center, 3.0);
      const Vector y2 = test::random_point(g, center, 3.0);
      check_projection(P, y, y2, true);
    }
  }
}

TEST(Projection, FiveDimensionalProperties) {
  Rng g(13);
  for (int c = 0; c < 6000; ++c) {
    SCOPED_TRACE("seed 13, case " + std::to_string(c));
    const Vector center = test::random_point(g, Vector::Zero(5), 10.0);
    const Polytope P = test::random_halfspaces(g, center, 1.0, test::uniform_int(g, 1, 20));
    const Vector y = test::random_point(g, center, 3.0);
    const Vector y2 = test::random_point(g, center, 3.0);
    check_projection(P, y, y2, c % 10 == 0);  // brute force on every tenth (C(20, ≤5) subsets)
  }
}

TEST(Projection, LargePolygons) {
  Rng g(17);
  for (int c = 0; c < 200; ++c) {
    SCOPED_TRACE("seed 17, case " + std::to_string(c));
    const Vector2 center = c % 2 ? Vector2(1e4, 1e4) : Vector2(0, 0);
    const double radius = uniform(g, 0.5, 2.0);
    const Polytope P = Polytope::regular_polygon(256, radius, center, uniform(g, 0, 1));
    const Vector y = test::random_point(g, Vector(center), 4.0);
    check_projection(P, y, test::random_point(g, Vector(center), 4.0), c % 20 == 0);
  }
}

TEST(Projection, PointExactlyOnAVertexAndInside) {
  const Polytope P = Polytope::regular_polygon(6, 1.0);
  const Vector2 v(1.0, 0.0);  // vertex 0
  EXPECT_LE((P.project(v) - v).norm(), 1e-15);
  EXPECT_EQ(P.project_2d(Vector2(0.1, 0.2)), Vector2(0.1, 0.2));  // inside: y itself
  // Points in the normal cone of the vertex project onto it.
  for (double t : {0.01, 1.0, 100.0}) {
    const Vector2 y = v + t * Vector2(1.0, 0.1);
    EXPECT_LE((P.project_2d(y) - v).norm(), 1e-14 * (1 + t)) << t;
  }
}

TEST(Projection, ManyFacetsThroughOneVertex) {
  // The unit square's corner (1, 1) also lies on 6 more lines: a degenerate
  // vertex with 8 facets through it.
  std::vector<Eigen::Vector3d> r = {{1, 0, 1}, {-1, 0, 0}, {0, 1, 1}, {0, -1, 0}};
  for (double s : {0.2, 0.5, 1.0, 2.0, 5.0, 3.0}) r.push_back({1.0, s, 1.0 + s});
  const Polytope P = Polytope::from_halfplanes(r);
  for (const Vector2& y : {Vector2(2, 2), Vector2(1.5, 3), Vector2(3, 1.2), Vector2(1 + 1e-12, 1)}) {
    const Vector x = P.project(y);
    EXPECT_LE(P.max_violation(x), tol_of(P, x));
    expect_kkt(P, y, P.project_with_multipliers(y));
    const auto bf = test::brute_force_projection(P, y, 1e-14);
    ASSERT_TRUE(bf);
    EXPECT_LE((*bf - x).norm(), 1e-12) << y.transpose();
  }
}

TEST(Projection, ParallelFacetsStrip) {
  const Polytope S = Polytope::from_halfplanes(
      std::vector<Eigen::Vector3d>{{0, 1, 1}, {0, -1, 1}, {0, 2, 2}});  // duplicate facet too
  EXPECT_EQ(S.project(Vector2(5, 3)), Vector(Vector2(5, 1)));
  EXPECT_EQ(S.project(Vector2(-7, -3)), Vector(Vector2(-7, -1)));
  EXPECT_EQ(S.project(Vector2(-7, 0.5)), Vector(Vector2(-7, 0.5)));
  expect_kkt(S, Vector2(5, 3), S.project_with_multipliers(Vector2(5, 3)));
  EXPECT_DOUBLE_EQ(S.distance(Vector2(0, -4)), 3.0);
}

TEST(Projection, ZeroWidthSets) {
  // x <= 0 and -x <= 0: the y axis.
  const Polytope L = Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{{1, 0, 0}, {-1, 0, 0}});
  EXPECT_EQ(L.project(Vector2(3, 2)), Vector(Vector2(0, 2)));
  EXPECT_EQ(L.project(Vector2(-3, 2)), Vector(Vector2(0, 2)));
  // A rotated segment (both sides of one line, rotated by 0.3) closed by two caps.
  const double c = std::cos(0.3), s = std::sin(0.3);
  const Polytope Seg = Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{
      {c, s, 0.4}, {-c, -s, -0.4}, {-s, c, 1}, {s, -c, 1}});
  Rng g(23);
  for (int k = 0; k < 2000; ++k) {
    SCOPED_TRACE("seed 23, case " + std::to_string(k));
    const Vector y = test::random_point(g, Vector::Zero(2), 3.0);
    check_projection(Seg, y, test::random_point(g, Vector::Zero(2), 3.0), true);
  }
  // A single point in 3-D.
  const Polytope Pt = Polytope::box(Vector::Constant(3, 2.0), Vector::Constant(3, 2.0));
  EXPECT_EQ(Pt.project(Vector::Zero(3)), Vector::Constant(3, 2.0));
}

TEST(Projection, UnboundedSets) {
  // Half-plane, wedge (cone with apex (1, 0)), and a 3-D cone.
  const Polytope H = Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{{1, 1, 1}});
  EXPECT_LE((H.project(Vector2(2, 2)) - Vector2(0.5, 0.5)).norm(), 1e-15);
  const Polytope W =
      Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{{1, 2, 1}, {1, -2, 1}});
  EXPECT_LE((W.project(Vector2(5, 0)) - Vector2(1, 0)).norm(), 1e-15);
  Rng g(29);
  for (int k = 0; k < 2000; ++k) {
    SCOPED_TRACE("seed 29, case " + std::to_string(k));
    const Vector y = test::random_point(g, Vector::Zero(2), 5.0);
    check_projection(W, y, test::random_point(g, Vector::Zero(2), 5.0), true);
    check_projection(H, y, test::random_point(g, Vector::Zero(2), 5.0), true);
  }
  Polytope::Matrix A(3, 3);
  A << 1, 1, -1, -1, 1, -1, 0, -1, -1;
  const Polytope C = Polytope::from_halfspaces(A, Vector::Zero(3));
  for (int k = 0; k < 2000; ++k) {
    SCOPED_TRACE("seed 29, cone case " + std::to_string(k));
    const Vector y = test::random_point(g, Vector::Zero(3), 5.0);
    check_projection(C, y, test::random_point(g, Vector::Zero(3), 5.0), true);
  }
}

// A sliver: two almost opposite facets (δy ≤ x ≤ 0, a wedge of angle δ
// opening downwards from the origin) capped by a third row at 45°. Found by
// fuzz_automaton_step: at the vertex of the cap and one side, the other
// side's rate on the cap's multiplier is ~δ, below the ordinary noise
// threshold, and the set was reported empty.
TEST(Projection, SliverWedgeIsNotEmpty) {
  const Polytope S = Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{
      {-1, 5.5334083076983351e-14, 0},
      {0.70712293483169142, 0.70709062717237003, 0.70709060977774751},
      {1, 0, 0},
      {1.0000000000000002, -1.0538178931821565e-162, -1.0537670858347874e-162}});
  ASSERT_FALSE(S.is_empty());
  const Vector x = S.project(Vector2(-15.22979736328125, 43.999997363370994));
  EXPECT_LE(S.max_violation(x), tol_of(S, x));
  EXPECT_LE(x.norm(), 1e-12) << x.transpose();  // the wedge's apex
  Rng g(31);
  for (int k = 0; k < 2000; ++k) {
    SCOPED_TRACE("seed 31, case " + std::to_string(k));
    // A random wedge of angle δ ∈ [1e-16, 1e-8] with apex a, rotated by φ,
    // capped by a row through a random point that leaves the apex inside.
    const double delta = std::pow(10.0, uniform(g, -16, -8));
    const double phi = uniform(g, -3.14, 3.14);
    const Vector2 apex = test::random_point(g, Vector::Zero(2), 10.0);
    const auto R = [&](const Vector2& v) {
      return Vector2(std::cos(phi) * v[0] - std::sin(phi) * v[1], std::sin(phi) * v[0] + std::cos(phi) * v[1]);
    };
    const Vector2 n1 = R(Vector2(-1, delta).normalized()), n2 = R(Vector2(1, 0));
    const double cap_angle = uniform(g, 0.2, 1.4);
    const Vector2 n3 = R(Vector2(std::cos(cap_angle), std::sin(cap_angle)));
    const Polytope W = Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{
        {n1[0], n1[1], n1.dot(apex)}, {n2[0], n2[1], n2.dot(apex)},
        {n3[0], n3[1], n3.dot(apex) + uniform(g, 0, 2)}});
    const Vector2 y = test::random_point(g, Vector(apex), 50.0);
    Vector2 p;
    SCOPED_TRACE(test::exact_rows(W));
    ASSERT_NO_THROW(p = W.project_2d(y)) << W.to_string();
    // The bound polytope.hpp gives for every answer, the fallback's
    // included: a wedge this thin often sends the method there (the
    // relaxed rows), and over the seed offsets 1 … 60 (scripts/soak.sh)
    // answers lay up to 3.9·tol_of outside; seed 31's own 2000 never
    // passed 1·tol_of.
    EXPECT_LE(W.max_violation(p), 5.0 * tol_of(W, p));
    // Optimality (the variational inequality (y − p)·(z − p) ≤ 0) against
    // points z known to be in W: the apex and points down the wedge's axis.
    // The rows fix the apex only to within ~ε·|apex|/δ along the axis (two
    // lines at angle δ), so that is the slack allowed.
    const Vector2 axis = R(Vector2(-0.5 * delta, -1).normalized());
    const double along = scaled_tolerance(std::max(apex.cwiseAbs().maxCoeff(), y.cwiseAbs().maxCoeff())) / delta;
    for (double t : {0.0, 1.0, 10.0, 100.0}) {
      const Vector2 z = apex + t * axis;
      EXPECT_LE((y - p).dot(z - p), (y - p).norm() * (1e-9 + along))
          << "t = " << t << ", δ = " << delta << ", p − apex = " << (p - apex).transpose();
    }
  }
}

// A zero-width strip along x + y = 1 (y ≥ 0) bounded by two pairs of almost
// opposite facets, one of them 1.4e-14 rad off: found by
// fuzz_automaton_step. The active-set method met a "contradiction" the LP
// does not see; the relaxed rerun answers.
TEST(Projection, AlmostOppositeFacetsStripIsNotEmpty) {
  const Polytope S = Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{
      {-0.70710678118654757, -0.70710678118654757, -0.70710678118654757},
      {-0.7071067811865378, -0.70710678118655723, -0.70710678118655723},
      {0, -1, 2.3402958260486569e-232},
      {0.70710678118654746, 0.70710678118654746, 0.70710678118654746},
      {0.70710678120888626, 0.70710678116420866, 0.70710678120906145}});
  ASSERT_FALSE(S.is_empty());
  const Vector2 y(-57.176470588235304, -59.538574218530471);
  const Vector x = S.project(y);
  EXPECT_LE(S.max_violation(x), 4.0 * scaled_tolerance(S.scale()) + tol_of(S, x));
  // Within rounding the set is the ray {(1 − t, t) : t ≥ 0} (where it starts
  // along the line is ill-determined by the rows), and y projects near
  // (1.68, −0.68), outside it: the answer lies on the line, past t = 0.
  EXPECT_NEAR(x[0] + x[1], 1.0, 1e-12);
  EXPECT_GE(x[1], -1e-12);
  EXPECT_EQ(Vector(S.project_2d(y)), x);
  EXPECT_LE(S.max_violation(S.project_with_multipliers(y).point), 4.0 * scaled_tolerance(S.scale()) + tol_of(S, x));
}

// A 3-D set from raw rows (a, b) as a fuzz input gave them.
Polytope from_raw_rows(const std::vector<std::array<double, 4>>& rows) {
  Polytope::Matrix A(static_cast<Eigen::Index>(rows.size()), 3);
  Vector b(A.rows());
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    const auto& r = rows[static_cast<std::size_t>(i)];
    A.row(i) << r[0], r[1], r[2];
    b[i] = r[3];
  }
  return Polytope::from_halfspaces(A, b);
}

// A 3-D set inconsistent by ~2e-12 at 4.6 m from the origin: the plane
// x + y + z = 1, bounded from both sides, cut by rows 4e-13 rad apart (found
// by fuzz_polytope, with these raw rows, subnormals and all). The Chebyshev
// LP claimed a radius of −1e-14 at a center 2e-12 outside two rows, so the
// set looked non-empty and its projection fell back to that center, 30× the
// tolerance outside. The radius is the center's least slack at most.
TEST(Projection, LpRadiusIsCheckedAgainstTheCenter) {
  const Polytope S = from_raw_rows({
      {5.7082516048366007e-312, 5.4109224957350947e-312, 1.3567714576727055e-312, 3.9525251667299724e-323},
      {-2.6403823994768443e-40, -2.7226523566839745e-40, -2.7226523566839745e-40, -2.7226523566839745e-40},
      {-2.7226523566839745e-40, -2.7226523566839745e-40, 2.9043552100789517e-144, 2.9043552100789517e-144},
      {2.9043552100789517e-144, 2.9043552100789517e-144, 2.9043552100789517e-144, 2.9043552100789517e-144},
      {2.9043552100789517e-144, 2.9043552100789517e-144, 2.9043552100789517e-144, 2.9043552100812824e-144},
      {2.9043552100789517e-144, -2.7226523566839137e-40, -2.7226523566839745e-40, -2.7226523566839745e-40},
      {-2.7226523566839745e-40, -2.7226523566839745e-40, -2.7226523579401739e-40, -2.7226523566839745e-40},
      {-2.7226523566839745e-40, -2.722652356682304e-40, 1.4016007661378414e-309, 1.7765824089049297e-307},
      {1.7731060596586025e-307, 0, 2.0722615146145237e-317, 8.1046528543798083e-320},
      {-2.7226523566848395e-40, -2.7226523566839745e-40, -2.7226523566839745e-40, -2.7226523566839745e-40},
      {-2.7226523566839745e-40, -2.7226523566839745e-40, -2.7226523566839745e-40, -2.7226523566839745e-40}});
  const Polytope::Ball ball = S.chebyshev_ball();
  EXPECT_LE(ball.radius, (S.b() - S.A() * ball.center).minCoeff());
  EXPECT_LT(ball.radius, -1e-13);
  EXPECT_TRUE(S.is_empty());
  EXPECT_THROW((void)S.project(Vector(Eigen::Vector3d(0.0, 3.0522925012251905e-05, 0.0))), GeometryError);
  // The radius of an ordinary set is the LP's, to rounding.
  const Polytope box = Polytope::box(Vector(Eigen::Vector3d(-1, -2, -3)), Vector(Eigen::Vector3d(1, 2, 3)));
  EXPECT_NEAR(box.chebyshev_ball().radius, 1.0, 1e-15);
  EXPECT_FALSE(box.is_empty());
}

// The same family, non-empty: a zero-width slab x + y + z = 1 whose two
// almost opposite rows (2e-13 apart) end up active together (found by
// fuzz_polytope). The method moved x 1.5e12 m out and back, and the snap
// could not make both rows hold: 4e-12 outside an active row. Its final
// point is now checked against every row.
TEST(Projection, SlabOfAlmostOppositeActiveRowsIsChecked) {
  const Polytope S = from_raw_rows({
      {5.7082516048366007e-312, 2.1386730479860966e-314, 1.3567714576727055e-312, 3.9525251667299724e-323},
      {-2.6403823994768443e-40, -2.7226523566839745e-40, -2.7226523566839745e-40, -2.7226523566839745e-40},
      {-2.7226523566839745e-40, -2.7226523566839745e-40, 2.9043552100789517e-144, 2.9043552100789517e-144},
      {2.9043552100789517e-144, 2.9043552100789517e-144, 2.9043552100789517e-144, 2.9043552100789517e-144},
      {2.9043552100789517e-144, 2.9043552100789517e-144, 2.9043552100789517e-144, 2.9043552100789517e-144},
      {2.9043552100789517e-144, -2.7226523566839137e-40, -2.7226523566839745e-40, -2.7226523566839745e-40},
      {-2.7226523566839745e-40, -2.7226523566839745e-40, -2.7226523579401739e-40, -2.7226523566839745e-40},
      {-2.7226523566839745e-40, -2.7226523566839745e-40, 1.4016007661378414e-309, 1.7765824089049297e-307},
      {1.7731060596586023e-307, 3.9826275983997878e-317, 2.0722615146145237e-317, 8.1046528543798083e-320},
      {-2.7226523566848395e-40, -2.7226523566839745e-40, -2.7226523566839745e-40, -2.7226523566839745e-40},
      {-2.7226523566839745e-40, -2.7226523566839745e-40, 1.9449733215842213e-141, 2.9043552100789517e-144}});
  ASSERT_FALSE(S.is_empty());
  for (const Vector& y : {Vector(Eigen::Vector3d(-2.7225963047454015e-40, 9.980110688892559e-310, 1.5987225213641839e-14)),
                          Vector(Eigen::Vector3d(0.0, 0.0, 0.0)), Vector(Eigen::Vector3d(3.0, -2.0, 1.0))}) {
    const Vector x = S.project(y);
    EXPECT_LE(S.max_violation(x), 4.0 * scaled_tolerance(S.scale()) + tol_of(S, x)) << x.transpose();
    EXPECT_NEAR(x.sum(), 1.0, 1e-12) << x.transpose();  // on the slab
  }
}

// A 3-D sliver (two facets 1e-11 rad apart among eight) projected from
// 2.3e6 m away: found by fuzz_polytope. The active rows must hold at the
// rounding of the final point, not of the far start.
TEST(Projection, FarPointOntoThreeDimensionalSliver) {
  Polytope::Matrix A(8, 3);
  Vector b(8);
  A << -1, -3.0706791491381824e-238, 0, -0.57735026918280719, -0.577350269193035, -0.577350269193035,
      -1.1531921312172998e-05, 0, 0.9999999999335073, 0, -0.99999999979050458, -2.0469265546524534e-05,
      -0.57735026918961774, -0.57735026918962129, -0.57735026918963817, 2.7385842678284511e-121,
      0.70710678118654746, 0.70710678118654746, 0, -1, 0, 0.79533865250596869, 0.42862362734104492,
      0.42862362734104492;
  b << 2.9895600326690945e-106, -0.577350269193035, 0, 0, -0.57735026918963817, 0.70710678118654746, 0,
      0.42862362734104492;
  const Polytope S = Polytope::from_halfspaces(A, b);
  ASSERT_FALSE(S.is_empty());
  for (const Vector& y : {Vector(Eigen::Vector3d(2261634.5108337402, 2261634.5098039214, 0)),
                          Vector(Eigen::Vector3d(2261634.5098649566, 2261634.5098039214, 0)),
                          Vector(Eigen::Vector3d(-3e6, 1e6, 2e6))}) {
    const Vector x = S.project(y);
    EXPECT_LE(S.max_violation(x), 4.0 * scaled_tolerance(S.scale()) + tol_of(S, x)) << x.transpose();
  }
}

// Two almost opposite facets (1.2e-6 rad) active together, with multipliers
// ~1e6, and two more rows the method traded in and out without end: found
// by fuzz_polytope (it aborted on its step limit). The relaxed rerun answers.
TEST(Projection, CyclingOnAlmostOppositeFacetsEnds) {
  Polytope::Matrix A(8, 3);
  Vector b(8);
  A << -1, -3.0706791491381824e-238, 6.6017478996615771e-15, -0.57723585441741421, -0.57740746807388899,
      -0.57740746807388899, -1, 0, 0, 0, -0.70710637071329063, -0.70710719165956626, -0.99999999989237554,
      -1.4671380967482367e-05, 0, 4.2386775956838542e-157, 0.70710678112184588, 0.70710678125124915,
      -0.70710668101417651, -0.70710688135890443, 3.3640378754667297e-169, 1, 0, 0;
  b << 0, -0.57740746807388899, 0, -0.70710719165956626, 0, 0.70710678125124915, 3.1085977940278667e-153, 0;
  const Polytope S = Polytope::from_halfspaces(A, b);
  ASSERT_FALSE(S.is_empty());
  const Vector x = S.project(Vector::Zero(3));
  EXPECT_LE(S.max_violation(x), 4.0 * scaled_tolerance(S.scale()) + tol_of(S, x)) << x.transpose();
}

// Two rows 4e-12 rad from opposite, active together with multipliers 6e22,
// and a third in their span at a rate of 5e-287: found by fuzz_polytope.
// The dual step u / r overflowed to ∞, equal to the full step's ∞, and the
// method admitted the dependent row: three active rows in the plane (an
// internal error). An infinite step now fails the solve, and the fallback
// answers, within the tolerance.
TEST(Projection, AnInfiniteStepIsNotTaken) {
  Polytope::Matrix A(6, 2);
  Vector b(6);
  A << 4.0258900909694935e-12, 1, 1, 5.2293069236493506e-108, 0.29189538906282586, 0.95645025058487054,
      1.8970030045224985e-298, 1, 4.5848278676227938e-47, -1, 0, -1;
  b << 0, 1.4601663910068328e-98, 5.7994403238106049e-09, 1.889578014199949e-298, -1.0000004617730587,
      -1.015224238445686;
  const Polytope S = Polytope::from_halfspaces(A, b);
  ASSERT_FALSE(S.is_empty());
  for (const Vector2& y : {Vector2(8.0947715414629834e-320, 0), Vector2(0, 0)}) {
    const Vector x = S.project(Vector(y));
    EXPECT_LE(S.max_violation(x), 16.0 * tol_of(S, x)) << x.transpose();
    const Vector2 x2 = S.project_2d(y);
    EXPECT_EQ(Vector(x2), x);
  }
}

TEST(Projection, EmptySetThrows) {
  const Polytope E = Polytope::from_halfplanes(
      std::vector<Eigen::Vector3d>{{1, 0, 0}, {-1, 0, -1}, {0, 1, 1}});
  try {
    E.project(Vector2(0, 0));
    ADD_FAILURE() << "no throw";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("is empty"), std::string::npos) << e.what();
  }
  EXPECT_THROW(E.project_2d(Vector2(5, 5)), GeometryError);
  EXPECT_THROW(E.distance(Vector2(5, 5)), GeometryError);
  EXPECT_THROW(E.project_with_multipliers(Vector2(5, 5)), GeometryError);
  const Polytope E3 = Polytope::box(Vector::Zero(3), Vector::Ones(3))
                          .intersect(Polytope::box(Vector::Constant(3, 2), Vector::Constant(3, 3)));
  EXPECT_THROW(E3.project(Vector::Zero(3)), GeometryError);
}

TEST(Projection, DimensionMismatchThrows) {
  const Polytope P = Polytope::box(Vector::Zero(3), Vector::Ones(3));
  try {
    P.project(Vector::Zero(2));
    ADD_FAILURE() << "no throw";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("point has dimension 2, the set has dimension 3"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(P.distance(Vector::Zero(4)), GeometryError);
}

TEST(Projection, WholeSpaceIsIdentity) {
  const Polytope W(2);
  EXPECT_EQ(W.project_2d(Vector2(3, -4)), Vector2(3, -4));
  EXPECT_EQ(W.distance(Vector2(3, -4)), 0.0);
  EXPECT_TRUE(W.project_with_multipliers(Vector2(1, 1)).active.empty());
}

}  // namespace
}  // namespace viabot
