// The LP-based Polytope queries (Chebyshev ball, emptiness, redundancy,
// containment of polytopes, boundedness), checked against independent
// brute-force vertex enumeration in the plane and closed forms elsewhere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "random_sets.hpp"
#include "viabot/core/error.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot {
namespace {

using test::Rng;
using test::uniform;

constexpr double kBruteTol = 1e-9;
// A vertex to rounding: the 2×2 solve of two facet lines at coordinates up
// to 1e4 leaves about 1e-16 of the scale; a line crossing up to kBruteTol
// outside a third facet near a thin corner is not a vertex, though
// kBruteTol accepts it (a corner 6·10⁻⁶ rad wide at 10⁴ m made one 1.3·10⁻⁵
// m outside, 1.4·10⁻⁵ m from the true vertex: the test's seed offset 1).
constexpr double kStrictTol = 1e-12;

// All pairwise intersections of the facet lines within `tol`·scale of P.
std::vector<Vector2> brute_vertices(const Polytope& P, double tol = kBruteTol) {
  std::vector<Vector2> out;
  for (int i = 0; i < P.num_facets(); ++i) {
    for (int j = i + 1; j < P.num_facets(); ++j) {
      Eigen::Matrix2d M;
      M << P.A()(i, 0), P.A()(i, 1), P.A()(j, 0), P.A()(j, 1);
      if (std::abs(M.determinant()) < 1e-12) continue;
      const Vector2 v = M.partialPivLu().solve(Vector2(P.b()[i], P.b()[j]));
      if (P.max_violation(v) <= tol * std::max(1.0, P.scale())) out.push_back(v);
    }
  }
  return out;
}

// max r over vertices of {(x, r) : aᵢ·x + r ≤ bᵢ} from all triples of rows.
double brute_chebyshev_radius(const Polytope& P) {
  double best = -std::numeric_limits<double>::infinity();
  const int m = P.num_facets();
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j)
      for (int k = j + 1; k < m; ++k) {
        Eigen::Matrix3d M;
        Eigen::Vector3d rhs;
        int r = 0;
        for (int t : {i, j, k}) {
          M.row(r) << P.A()(t, 0), P.A()(t, 1), 1.0;
          rhs[r++] = P.b()[t];
        }
        Eigen::FullPivLU<Eigen::Matrix3d> lu(M);
        if (lu.rank() < 3) continue;
        const Eigen::Vector3d s = lu.solve(rhs);
        bool ok = true;
        for (int t = 0; t < m && ok; ++t)
          ok = P.A().row(t).dot(s.head<2>()) + s[2] <= P.b()[t] + kBruteTol * std::max(1.0, P.scale());
        if (ok) best = std::max(best, s[2]);
      }
  return best;
}

// Two random bounded polygons, the second shifted: the intersection is empty
// in about a third of the cases.
Polytope random_pair_intersection(Rng& g, const Vector2& c) {
  auto one = [&](const Vector2& at) {
    return test::uniform_int(g, 0, 1) ? test::random_hull(g, at, 1.0) : test::random_regular(g, at, 1.0);
  };
  const Vector2 shift{uniform(g, -2.5, 2.5), uniform(g, -2.5, 2.5)};
  return one(c).intersect(one(c + shift));
}

bool same_vertex_sets(const std::vector<Vector2>& a, const std::vector<Vector2>& b, double tol) {
  if (a.size() != b.size()) return false;
  for (const Vector2& p : a) {
    bool found = false;
    for (const Vector2& q : b) found = found || (p - q).norm() <= tol;
    if (!found) return false;
  }
  return true;
}

// Whether every point of `a` lies within `tol` of a point of `b`.
bool covered_by(const std::vector<Vector2>& a, const std::vector<Vector2>& b, double tol) {
  return std::all_of(a.begin(), a.end(), [&](const Vector2& p) {
    return std::any_of(b.begin(), b.end(), [&](const Vector2& q) { return (p - q).norm() <= tol; });
  });
}

TEST(Queries, EmptinessAndChebyshevAgainstVertexEnumeration) {
  Rng g(101);
  int empty = 0, nonempty = 0;
  for (const Vector2& c : {Vector2(0, 0), Vector2(-1e4, 1e4)}) {
    for (int k = 0; k < 2500; ++k) {
      SCOPED_TRACE("seed 101, center " + std::to_string(c.x()) + ", case " + std::to_string(k));
      const Polytope P = random_pair_intersection(g, c);
      SCOPED_TRACE(test::exact_rows(P));
      const std::vector<Vector2> v = brute_vertices(P);
      // A vertex to rounding proves P non-empty; no crossing within
      // kBruteTol proves it empty. Between the two, a set empty by less
      // than kBruteTol·scale (7.6e-7 m at 10⁴ m, the soak's seed offset
      // 20, where the exact Chebyshev radius is −7.6e-7) is empty to
      // is_empty() and has crossings to the loose enumeration: the
      // Chebyshev radius below decides those.
      const std::vector<Vector2> strict = brute_vertices(P, kStrictTol);
      if (!strict.empty()) {
        EXPECT_FALSE(P.is_empty());
      }
      if (v.empty()) {
        EXPECT_TRUE(P.is_empty());
      }
      (v.empty() ? empty : nonempty)++;
      const Polytope::Ball ball = P.chebyshev_ball();
      const double s = std::max(1.0, P.scale());
      EXPECT_NEAR(ball.radius, brute_chebyshev_radius(P), 1e-9 * s);
      // The ball is inside: aᵢ·c + r ≤ bᵢ.
      for (int i = 0; i < P.num_facets(); ++i)
        EXPECT_LE(P.A().row(i).dot(ball.center) + ball.radius, P.b()[i] + 1e-12 * s);
      // Vertices agree with vertices_2d: each of its points is a line
      // crossing within kBruteTol of P, and each crossing that is a vertex
      // to rounding is one of its points.
      if (!v.empty()) {
        const std::vector<Vector2> found = P.vertices_2d();
        EXPECT_TRUE(covered_by(found, v, 1e-9 * s));
        EXPECT_TRUE(covered_by(strict, found, 1e-9 * s));
      } else {
        EXPECT_TRUE(P.vertices_2d().empty());
      }
    }
  }
  EXPECT_GT(empty, 500);
  EXPECT_GT(nonempty, 500);
}

TEST(Queries, RedundancyRemovalKeepsTheVertexSet) {
  Rng g(103);
  for (int k = 0; k < 2000; ++k) {
    SCOPED_TRACE("seed 103, case " + std::to_string(k));
    const Vector2 c = k % 2 ? Vector2(1e4, 1e4) : Vector2(0, 0);
    const Polytope base = k % 3 ? test::random_hull(g, c, 1.0) : test::random_regular(g, c, 1.0);
    // Add redundant rows: shifted-out copies, exact duplicates, rows through a vertex.
    std::vector<Eigen::Vector3d> rows;
    for (int i = 0; i < base.num_facets(); ++i)
      rows.push_back({base.A()(i, 0), base.A()(i, 1), base.b()[i]});
    const int extra = test::uniform_int(g, 1, 6);
    const std::vector<Vector2> verts = base.vertices_2d();
    // Rows through a vertex computed in floating point: in exact arithmetic
    // of the stored rows each may cut a corner 1e-12 m deep, or leave a base
    // row redundant by as little (the seed-offset soak, offset 19: a
    // triangle came back as a quadrilateral with a 2e-12 m edge, which is
    // the exact answer). With such rows the count and the edges are only
    // bounded.
    int touching = 0;
    for (int e = 0; e < extra; ++e) {
      const int i = test::uniform_int(g, 0, base.num_facets() - 1);
      switch (test::uniform_int(g, 0, 2)) {
        case 0: rows.push_back({base.A()(i, 0), base.A()(i, 1), base.b()[i] + uniform(g, 0.01, 1)}); break;
        case 1: rows.push_back(rows[i]); break;
        default: {  // a line through the vertex of facets i, i+1, its normal between theirs
          const int j = (i + 1) % base.num_facets();
          Eigen::Matrix2d M;
          M << base.A()(i, 0), base.A()(i, 1), base.A()(j, 0), base.A()(j, 1);
          const Vector2 v = M.partialPivLu().solve(Vector2(base.b()[i], base.b()[j]));
          const Vector2 a = (M.row(0) + M.row(1)).transpose().normalized();
          const bool through = test::uniform_int(g, 0, 1) == 0;
          touching += through ? 1 : 0;
          rows.push_back({a.x(), a.y(), a.dot(v) + (through ? 0.0 : 1e-3)});
        }
      }
    }
    // Shuffle deterministically.
    for (std::size_t i = rows.size(); i > 1; --i) std::swap(rows[i - 1], rows[g() % i]);
    const Polytope P = Polytope::from_halfplanes(rows);
    const Polytope R = P.without_redundant();
    SCOPED_TRACE(test::exact_rows(P) + " -> " + test::exact_rows(R));
    const double near = 1e-9 * P.scale();  // how close two points count as the same vertex
    const std::vector<Vector2> kept = R.vertices_2d(), all = P.vertices_2d();
    EXPECT_TRUE(covered_by(kept, all, near) && covered_by(all, kept, near));
    EXPECT_EQ(R.without_redundant().num_facets(), R.num_facets()) << "a kept row is redundant";
    if (touching > 0) {
      EXPECT_GE(R.num_facets(), static_cast<int>(verts.size()) - touching);
      EXPECT_LE(R.num_facets(), static_cast<int>(verts.size()) + touching);
      continue;
    }
    EXPECT_EQ(R.num_facets(), static_cast<int>(verts.size()));
    EXPECT_TRUE(same_vertex_sets(kept, all, near));
    // Every kept row carries an edge of positive length.
    const std::vector<Vector2> bv = brute_vertices(R);
    for (int i = 0; i < R.num_facets(); ++i) {
      double lo = INFINITY, hi = -INFINITY;
      for (const Vector2& v : bv) {
        if (std::abs(R.A().row(i).dot(v) - R.b()[i]) > 1e-9 * R.scale()) continue;
        const double t = R.A()(i, 1) * v.x() - R.A()(i, 0) * v.y();
        lo = std::min(lo, t);
        hi = std::max(hi, t);
      }
      EXPECT_GT(hi - lo, 1e-6) << "row " << i;
    }
  }
}

TEST(Queries, RedundancyKeepsOriginalOrderAndHandlesDegenerateSets) {
  // Square with a duplicate and an outer row: rows 0, 2, 3, 4 stay in order.
  const Polytope P = Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{
      {1, 0, 1}, {1, 0, 5}, {-1, 0, 0}, {0, 1, 1}, {0, -1, 0}, {2, 0, 2}});
  const Polytope R = P.without_redundant();
  ASSERT_EQ(R.num_facets(), 4);
  EXPECT_EQ(R.to_string(), "{-x + 0 y <= 0, 0 x + y <= 1, 0 x - y <= 0, x + 0 y <= 1}");
  // Zero width: both sides of the segment are kept.
  const Polytope S = Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{
      {1, 0, 0}, {-1, 0, 0}, {0, 1, 1}, {0, -1, 1}, {0, 1, 3}});
  EXPECT_EQ(S.without_redundant().num_facets(), 4);
  // Unbounded: a half-plane with a parallel outer copy.
  const Polytope H =
      Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{{0, 1, 0}, {0, 1, 1}});
  EXPECT_EQ(H.without_redundant().num_facets(), 1);
  // Empty sets are returned unchanged; the whole space too.
  const Polytope E = Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{{1, 0, 0}, {-1, 0, -1}, {0, 1, 9}});
  EXPECT_EQ(E.without_redundant(), E);
  EXPECT_TRUE(Polytope(3).without_redundant().is_whole_space());
  // 256-gon: nothing is redundant; with its copy intersected, still 256.
  const Polytope G = Polytope::regular_polygon(256, 1.0, Vector2(3, 4), 0.2);
  EXPECT_EQ(G.without_redundant().num_facets(), 256);
  EXPECT_EQ(G.intersect(Polytope::regular_polygon(256, 2.0, Vector2(3, 4), 0.2)).without_redundant().num_facets(), 256);
}

TEST(Queries, PolytopeContainmentAgainstVertices) {
  Rng g(107);
  int inside = 0, outside = 0;
  for (int k = 0; k < 3000; ++k) {
    SCOPED_TRACE("seed 107, case " + std::to_string(k));
    const Vector2 c = k % 2 ? Vector2(0, 0) : Vector2(1e4, -1e4);
    const Polytope P = test::random_hull(g, c, 1.0);
    const Vector2 shift{uniform(g, -0.5, 0.5), uniform(g, -0.5, 0.5)};
    const Polytope Q = test::random_hull(g, c + shift, uniform(g, 0.05, 0.8));
    const double tol = scaled_tolerance(P.scale());
    double worst = -INFINITY;
    for (const Vector2& v : Q.vertices_2d()) worst = std::max(worst, P.max_violation(v));
    if (std::abs(worst) < 1e-9) continue;  // ambiguous at the tolerance
    const bool expected = worst <= 0.0;
    EXPECT_EQ(P.contains(Q, tol), expected) << worst;
    (expected ? inside : outside)++;
  }
  EXPECT_GT(inside, 300);
  EXPECT_GT(outside, 300);
}

TEST(Queries, PolytopeContainmentSpecialCases) {
  const Polytope B = Polytope::box(Vector::Zero(3), Vector::Ones(3));
  const Polytope small = Polytope::box(Vector::Constant(3, 0.25), Vector::Constant(3, 0.5));
  EXPECT_TRUE(B.contains(small, 0.0));
  EXPECT_FALSE(small.contains(B, 0.0));
  EXPECT_TRUE(B.contains(B, 0.0));
  EXPECT_TRUE(Polytope(3).contains(B, 0.0));
  EXPECT_FALSE(B.contains(Polytope(3), 0.0));
  // Unbounded `other`: a half-space is not in a box, but is in a bigger half-space.
  Polytope::Matrix A(1, 3);
  A << 0, 0, 1;
  const Polytope H = Polytope::from_halfspaces(A, Vector::Constant(1, 0.0));
  const Polytope H2 = Polytope::from_halfspaces(A, Vector::Constant(1, 1.0));
  EXPECT_FALSE(B.contains(H, 0.0));
  EXPECT_TRUE(H2.contains(H, 0.0));
  EXPECT_FALSE(H.contains(H2, 0.0));
  // Empty `other` is contained in everything.
  const Polytope E = B.intersect(Polytope::box(Vector::Constant(3, 2), Vector::Constant(3, 3)));
  EXPECT_TRUE(small.contains(E, 0.0));
  // The tolerance matters.
  const Polytope Bp = Polytope::box(Vector::Zero(3), Vector::Constant(3, 1.0 + 1e-10));
  EXPECT_FALSE(B.contains(Bp, 1e-12));
  EXPECT_TRUE(B.contains(Bp, 1e-9));
  try {
    B.contains(Polytope(2), 0.0);
    ADD_FAILURE();
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("dimensions differ (3 and 2)"), std::string::npos);
  }
}

// Normals positively span the plane iff no angular gap between consecutive
// normal directions reaches π.
double max_normal_gap(const Polytope& P) {
  std::vector<double> ang;
  for (int i = 0; i < P.num_facets(); ++i) ang.push_back(std::atan2(P.A()(i, 1), P.A()(i, 0)));
  std::sort(ang.begin(), ang.end());
  double gap = ang.front() + 2 * std::numbers::pi - ang.back();
  for (std::size_t i = 1; i < ang.size(); ++i) gap = std::max(gap, ang[i] - ang[i - 1]);
  return gap;
}

TEST(Queries, BoundednessAgainstNormalGaps) {
  Rng g(109);
  int bounded = 0, unbounded = 0;
  for (int k = 0; k < 4000; ++k) {
    SCOPED_TRACE("seed 109, case " + std::to_string(k));
    const Vector c = k % 2 ? Vector(Vector2(0, 0)) : Vector(Vector2(1e4, 3e3));
    const Polytope P = test::random_halfspaces(g, c, 1.0, test::uniform_int(g, 1, 7));
    const double gap = max_normal_gap(P);
    if (std::abs(gap - std::numbers::pi) < 1e-9) continue;
    const bool expected = gap < std::numbers::pi;
    EXPECT_EQ(P.is_bounded(), expected) << P.to_string();
    (expected ? bounded : unbounded)++;
    // Unbounded sets have an infinite Chebyshev radius only if they contain
    // arbitrarily large balls; bounded ones never do.
    if (expected) {
      EXPECT_TRUE(std::isfinite(P.chebyshev_ball().radius));
      EXPECT_NO_THROW(P.vertices_2d());
    } else {
      EXPECT_THROW(P.vertices_2d(), GeometryError);
    }
  }
  EXPECT_GT(bounded, 800);
  EXPECT_GT(unbounded, 800);
}

// The same rows in 3-D with |z| ≤ 1 added: bounded iff the planar set is,
// and in 3-D is_bounded() is decided by its linear programs alone.
Polytope lifted_to_3d(const Polytope& P) {
  const int m = P.num_facets();
  Polytope::Matrix A = Polytope::Matrix::Zero(m + 2, 3);
  Vector b(m + 2);
  A.topLeftCorner(m, 2) = P.A();
  b.head(m) = P.b();
  A(m, 2) = 1.0;
  A(m + 1, 2) = -1.0;
  b[m] = b[m + 1] = 1.0;
  return Polytope::from_halfspaces(A, b);
}

TEST(Queries, PlanarBoundednessFromNormalsAgreesWithTheLinearPrograms) {
  // In the plane is_bounded() reads the normals' angular gaps and leaves
  // gaps within 1e-6 rad of π to the LPs: random sets, and sets built with a
  // widest gap of π ± δ for δ on both sides of that margin, against the LPs.
  Rng g(20261218);
  int bounded = 0, unbounded = 0;
  for (int k = 0; k < 6000; ++k) {
    SCOPED_TRACE("seed 20261218, case " + std::to_string(k));
    const int m = test::uniform_int(g, 1, 12);
    Polytope::Matrix A(m, 2);
    Vector b(m);
    const int family = k % 3;
    // The widest gap for the built families: π ± δ, δ from 1e-1 down to 1e-9.
    const double magnitude = std::pow(10.0, -test::uniform(g, 1.0, 9.0));
    const double delta = magnitude * (test::uniform01(g) < 0.5 ? -1.0 : 1.0);
    const double start = test::uniform(g, -std::numbers::pi, std::numbers::pi);
    for (int i = 0; i < m; ++i) {
      double angle = test::uniform(g, -std::numbers::pi, std::numbers::pi);  // family 0: anywhere
      if (family == 1) {
        // Normals spread over an arc of 2π − (π + delta), its two ends
        // included: the gap left is π + delta.
        const double arc = std::numbers::pi - delta;
        angle = start + (m == 1 ? 0.0 : (i == 0 ? 0.0 : i == 1 ? arc : test::uniform(g, 0.0, arc)));
      } else if (family == 2) {
        angle = start + 2.0 * std::numbers::pi * i / m;  // a regular polygon's normals, turned
      }
      A(i, 0) = std::cos(angle);
      A(i, 1) = std::sin(angle);
      b[i] = test::uniform(g, 0.5, 20.0);
    }
    const Polytope P = Polytope::from_halfspaces(A, b);
    const bool expected = lifted_to_3d(P).is_bounded();
    EXPECT_EQ(P.is_bounded(), expected) << P.to_string();
    (expected ? bounded : unbounded)++;
  }
  EXPECT_GT(bounded, 1500);
  EXPECT_GT(unbounded, 1500);
}

// A regular polygon's rows in counter-clockwise order are bounded without
// any angle (bounded_by_ordered_normals); in other orders, or with rows
// missing, the gaps decide. Against the LPs of the lifted set: 3 to 64
// facets, turned at random, in order, reversed, in a star order (every
// k-th row, wound k times) and with one or two rows left out.
TEST(Queries, RegularPolygonsInEveryRowOrderAgreeWithTheLinearPrograms) {
  Rng g(20261224);
  int bounded = 0, unbounded = 0;
  for (int facets = 3; facets <= 64; ++facets) {
    for (int variant = 0; variant < 5; ++variant) {
      SCOPED_TRACE("facets " + std::to_string(facets) + ", variant " + std::to_string(variant));
      const double radius = test::uniform(g, 0.1, 9.0);
      const Vector2 center{test::uniform(g, -50, 50), test::uniform(g, -50, 50)};
      const Polytope P = Polytope::regular_polygon(facets, radius, center, test::uniform(g, -4.0, 4.0));
      std::vector<int> order;
      for (int i = 0; i < facets; ++i) order.push_back(i);
      if (variant == 1) std::reverse(order.begin(), order.end());
      if (variant == 2) {
        int step = 2;
        while (std::gcd(step, facets) != 1) ++step;
        for (int i = 0; i < facets; ++i) order[static_cast<std::size_t>(i)] = (i * step) % facets;
      }
      if (variant >= 3) order.erase(order.begin() + test::uniform_int(g, 0, facets - 1));
      if (variant == 4 && order.size() > 1) order.erase(order.begin() + test::uniform_int(g, 0, static_cast<int>(order.size()) - 1));
      Polytope::Matrix A(static_cast<Eigen::Index>(order.size()), 2);
      Vector b(static_cast<Eigen::Index>(order.size()));
      for (std::size_t k = 0; k < order.size(); ++k) {
        A.row(static_cast<Eigen::Index>(k)) = P.A().row(order[k]);
        b[static_cast<Eigen::Index>(k)] = P.b()[order[k]];
      }
      const Polytope Q = Polytope::from_halfspaces(A, b);
      const bool expected = lifted_to_3d(Q).is_bounded();
      EXPECT_EQ(Q.is_bounded(), expected) << Q.to_string();
      (expected ? bounded : unbounded)++;
    }
  }
  EXPECT_GT(bounded, 200);
  // The triangles and squares that lose one or two rows are unbounded
  // whatever the draw; pentagons and hexagons that lose two neighbouring
  // rows add more.
  EXPECT_GE(unbounded, 4);
}

TEST(Queries, ClosedFormsInHigherDimensions) {
  Vector lo(5), hi(5);
  lo << 0, 1, 2, 3, 4;
  hi << 2, 2, 5, 9, 4.5;
  const Polytope B = Polytope::box(lo, hi);
  const Polytope::Ball ball = B.chebyshev_ball();
  EXPECT_NEAR(ball.radius, 0.25, 1e-14);  // half the narrowest side
  EXPECT_NEAR(ball.center[4], 4.25, 1e-14);
  EXPECT_TRUE(B.is_bounded());
  EXPECT_FALSE(B.is_empty());
  // A degenerate box: radius 0, not empty.
  lo[2] = hi[2] = 3;
  const Polytope D = Polytope::box(lo, hi);
  EXPECT_NEAR(D.chebyshev_ball().radius, 0.0, 1e-14);
  EXPECT_FALSE(D.is_empty());
  // The standard simplex in 3-D: inradius 1/(3 + √3).
  Polytope::Matrix A(4, 3);
  A << -1, 0, 0, 0, -1, 0, 0, 0, -1, 1, 1, 1;
  Vector sb(4);
  sb << 0, 0, 0, 1;
  const Polytope S = Polytope::from_halfspaces(A, sb);
  EXPECT_NEAR(S.chebyshev_ball().radius, 1.0 / (3.0 + std::sqrt(3.0)), 1e-14);
  EXPECT_TRUE(S.is_bounded());
  // Unbounded: a 3-D cone, a slab, the whole space.
  Polytope::Matrix C(3, 3);
  C << 1, 1, -1, -1, 1, -1, 0, -1, -1;
  const Polytope cone = Polytope::from_halfspaces(C, Vector::Zero(3));
  EXPECT_FALSE(cone.is_bounded());
  EXPECT_EQ(cone.chebyshev_ball().radius, INFINITY);
  EXPECT_TRUE(cone.contains(cone.chebyshev_ball().center, 0.0));
  EXPECT_GE(-cone.max_violation(cone.chebyshev_ball().center), 1.0 - 1e-12);  // 1 m clearance
  Polytope::Matrix Sl(2, 3);
  Sl << 0, 0, 1, 0, 0, -1;
  const Polytope slab = Polytope::from_halfspaces(Sl, Vector::Constant(2, 0.5));
  EXPECT_NEAR(slab.chebyshev_ball().radius, 0.5, 1e-15);
  EXPECT_FALSE(slab.is_bounded());
  EXPECT_EQ(Polytope(4).chebyshev_ball().radius, INFINITY);
  EXPECT_FALSE(Polytope(4).is_bounded());
  EXPECT_FALSE(Polytope(4).is_empty());
}

// A needle: two sides 7.2e-15 rad from opposite, capped by a third row. In
// exact arithmetic of these rows its apex, where the two long sides cross,
// is inside every row (the cap by 1.0), so the set is not empty; the
// Chebyshev LP ended on the capped end with a radius of −1.5e-14, below
// −tol, and is_empty() said empty, so project() threw (the seed-offset
// soak of Projection.SliverWedgeIsNotEmpty, offset 4). The planar witness
// search finds the apex.
TEST(Queries, ANeedleThinnerThanTheToleranceIsNotEmpty) {
  const Polytope needle = Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{
      {0.06234463253474587, -0.99805468126456254, -0.88918956965385698},
      {-0.062344632534753031, 0.99805468126456209, 0.88918956965381835},
      {-0.2954160274132368, 0.95536870931980067, 0.60140062877017231}});
  EXPECT_FALSE(needle.is_empty());
  const Polytope::Ball ball = needle.chebyshev_ball();
  const double tol = scaled_tolerance(std::max(needle.scale(), ball.center.cwiseAbs().maxCoeff()));
  EXPECT_GE(ball.radius, -tol);
  EXPECT_LE(needle.max_violation(ball.center), tol);  // the radius is the center's own
  Vector2 p;
  ASSERT_NO_THROW(p = needle.project_2d(Vector2(-10.955530600151519, -20.08888325740503)));
  EXPECT_LE(needle.max_violation(p), 5.0 * scaled_tolerance(std::max(needle.scale(), p.cwiseAbs().maxCoeff())));
}

TEST(Queries, EmptySetsHaveNegativeRadius) {
  // x ≤ 0 and x ≥ 1: the b's must grow by 0.5 each.
  const Polytope E = Polytope::from_halfplanes(
      std::vector<Eigen::Vector3d>{{1, 0, 0}, {-1, 0, -1}, {0, 1, 1}, {0, -1, 1}});
  EXPECT_TRUE(E.is_empty());
  EXPECT_NEAR(E.chebyshev_ball().radius, -0.5, 1e-15);
  // A gap at rounding level is not empty; a real one is.
  const Polytope Z = Polytope::from_halfplanes(
      std::vector<Eigen::Vector3d>{{1, 0, 0}, {-1, 0, 1e-16}, {0, 1, 1}, {0, -1, 1}});
  EXPECT_FALSE(Z.is_empty());
  const Polytope G = Polytope::from_halfplanes(
      std::vector<Eigen::Vector3d>{{1, 0, 0}, {-1, 0, -1e-9}, {0, 1, 1}, {0, -1, 1}});
  EXPECT_TRUE(G.is_empty());
  // Empty intersection of two disjoint squares far from the origin.
  const Polytope A = Polytope::box(Vector2(1e4, 1e4), Vector2(1e4 + 1, 1e4 + 1));
  const Polytope B = Polytope::box(Vector2(1e4 + 1.5, 1e4), Vector2(1e4 + 2, 1e4 + 1));
  EXPECT_TRUE(A.intersect(B).is_empty());
  EXPECT_NEAR(A.intersect(B).chebyshev_ball().radius, -0.25, 1e-10);
  // Touching squares share an edge: zero width, not empty.
  const Polytope C = Polytope::box(Vector2(1e4 + 1, 1e4), Vector2(1e4 + 2, 1e4 + 1));
  EXPECT_FALSE(A.intersect(C).is_empty());
  EXPECT_EQ(A.intersect(C).vertices_2d().size(), 2u);
}

// The Chebyshev LP keeps its buffers per thread (polytope_queries.cpp).
// Nothing a call leaves in them may reach the next call's result: 600
// random sets in the plane and in 3-D (whole, empty, bounded or not, 1 to
// 24 rows), their balls found on this thread in an order where sizes and
// dimensions alternate (after a 200-row set has grown the buffers), and
// into one reused Ball, are bit for bit the balls a fresh thread finds, its
// buffers new, and the same as is_empty()'s answer.
TEST(PolytopeQueries, ChebyshevBallIsTheSameOnAFreshThread) {
  test::Rng rng(20261220);
  std::vector<Polytope> sets;
  for (int c = 0; c < 600; ++c) sets.push_back(test::random_mixed_set(rng, c % 4 == 3 ? 3 : 2));
  struct Found {
    std::vector<double> center;
    double radius;
    bool empty;
  };
  auto find = [&](std::vector<Found>& out) {
    Polytope::Ball ball;
    for (const Polytope& P : sets) {
      P.chebyshev_ball(ball);
      out.push_back({std::vector<double>(ball.center.data(), ball.center.data() + ball.center.size()), ball.radius,
                     P.is_empty()});
      const Polytope::Ball fresh = P.chebyshev_ball();
      EXPECT_EQ(std::vector<double>(fresh.center.data(), fresh.center.data() + fresh.center.size()),
                out.back().center);
      EXPECT_EQ(fresh.radius, out.back().radius);
    }
  };
  (void)test::random_halfspaces(rng, Vector::Zero(2), 1.0, 200).chebyshev_ball();  // grows this thread's buffers
  std::vector<Found> here, there;
  find(here);
  std::thread([&] { find(there); }).join();
  ASSERT_EQ(here.size(), there.size());
  int empty = 0, unbounded = 0;
  for (std::size_t k = 0; k < here.size(); ++k) {
    ASSERT_EQ(here[k].center.size(), there[k].center.size()) << k;
    EXPECT_EQ(std::memcmp(here[k].center.data(), there[k].center.data(), here[k].center.size() * sizeof(double)), 0)
        << k;
    EXPECT_EQ(std::memcmp(&here[k].radius, &there[k].radius, sizeof(double)), 0) << k;
    EXPECT_EQ(here[k].empty, there[k].empty) << k;
    empty += here[k].empty ? 1 : 0;
    unbounded += std::isinf(here[k].radius) ? 1 : 0;
  }
  EXPECT_GT(empty, 30);
  EXPECT_GT(unbounded, 30);
}

}  // namespace
}  // namespace viabot
