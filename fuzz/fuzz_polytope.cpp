// Fuzz target: the polytope constructors fed raw numbers (issue 4 §3), then
// every query the rest of viabot relies on.
//
// Properties:
//  - from_halfspaces / from_halfplanes / regular_polygon / convex_hull / box
//    either build a set or throw GeometryError; nothing else escapes.
//  - On a built set, project / distance / contains / max_violation /
//    chebyshev_ball / is_empty / is_bounded / vertices_2d / intersect /
//    without_redundant either answer or throw GeometryError (an empty set's
//    projection, an unbounded set's vertices). A projection refuses only a
//    set that is_empty() calls empty too.
//  - A projection of a finite point is finite and lies in the set within the
//    documented tolerance, scaled_tolerance(max(scale(), ‖π(y)‖∞)), up to a
//    factor 16 of slack for points far beyond the set's own scale.
//  - vertices_2d() of a bounded set returns finite points that lie in it.
//  - The in-place forms give what the constructors give, bit for bit, into a
//    polytope kept from one input to the next (its buffer holds an earlier
//    input's rows): assign_regular_polygon, assign_convex_hull,
//    assign_intersection, and chebyshev_ball into a kept Ball.
// Any violation aborts (a finding).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "fuzz_raw.hpp"
#include "viabot/core/error.hpp"
#include "viabot/geometry/polytope.hpp"

namespace {

using viabot::Polytope;
using viabot::Vector;
using viabot::Vector2;

[[noreturn]] void finding(const char* what, double a = 0.0, double b = 0.0) {
  std::fprintf(stderr, "fuzz_polytope: %s (%.17g, %.17g)\n", what, a, b);
  std::abort();
}

// Kept across inputs, so that the in-place forms meet buffers of every size.
Polytope& kept() {
  static Polytope polytope(2);
  return polytope;
}

void check_same(const Polytope& built, const char* what) {
  const Polytope& in_place = kept();
  if (!(in_place == built) || in_place.scale() != built.scale()) finding(what, in_place.num_facets(), built.num_facets());
}

Polytope build(viabot::fuzz::RawInput& in) {
  switch (in.integer(0, 4)) {
    case 0: {
      const int dim = in.integer(1, 3);
      const int rows = in.integer(0, 12);
      Polytope::Matrix A(rows, dim);
      Vector b(rows);
      for (int i = 0; i < rows; ++i) {
        for (int j = 0; j < dim; ++j) A(i, j) = in.real();
        b[i] = in.real();
      }
      return Polytope::from_halfspaces(A, b);
    }
    case 1: {
      const int rows = in.integer(0, 12);
      std::vector<Eigen::Vector3d> r(rows);
      for (auto& row : r) row = {in.real(), in.real(), in.real()};
      return Polytope::from_halfplanes(r);
    }
    case 2: {
      // Up to 64 facets: enough for every code path (the refusals start at
      // 2), and it keeps the LP-based queries below (O(m) LPs each for
      // redundancy) fast enough for millions of executions.
      const int facets = in.integer(-4, 64);
      const double radius = in.real();
      const Vector2 center{in.real(), in.real()};
      const double rotation = in.real();
      Polytope P = Polytope::regular_polygon(facets, radius, center, rotation);
      kept().assign_regular_polygon(facets, radius, center, rotation);
      check_same(P, "assign_regular_polygon differs from regular_polygon");
      return P;
    }
    case 3: {
      const int n = in.integer(0, 24);
      std::vector<Vector2> points(n);
      for (auto& p : points) p = {in.real(), in.real()};
      Polytope P = Polytope::convex_hull(points);
      kept().assign_convex_hull(points);
      check_same(P, "assign_convex_hull differs from convex_hull");
      return P;
    }
    default: {
      const int dim = in.integer(1, 3);
      Vector lo(dim), hi(dim);
      for (int j = 0; j < dim; ++j) {
        lo[j] = in.real();
        hi[j] = in.real();
      }
      return Polytope::box(lo, hi);
    }
  }
}

void check_projection(const Polytope& P, const Vector& y) {
  Vector x;
  try {
    x = P.project(y);
  } catch (const viabot::GeometryError&) {
    // Only an empty set may refuse, and the emptiness LP must agree.
    if (!P.is_empty()) finding("projection refused a set that is_empty() calls non-empty", y[0], y[1]);
    return;
  }
  if (!x.allFinite()) finding("projection of a finite point is not finite", y[0], x[0]);
  const double scale = std::max(P.scale(), x.cwiseAbs().maxCoeff());
  const double v = P.max_violation(x);
  if (!(v <= 16.0 * viabot::scaled_tolerance(scale))) finding("projection outside the set", v, scale);
  (void)P.distance(y);
  (void)P.contains(y, viabot::scaled_tolerance(P.scale()));
  if (P.dim() == 2) {
    const Vector2 y2(y[0], y[1]);
    const Vector2 x2 = P.project_2d(y2);
    if (!x2.allFinite()) finding("project_2d is not finite", y2[0], x2[0]);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  viabot::fuzz::RawInput in(data, size);
  try {
    const Polytope P = build(in);
    const bool empty = P.is_empty();
    (void)P.is_bounded();
    const Polytope::Ball ball = P.chebyshev_ball();
    if (std::isnan(ball.radius)) finding("Chebyshev radius is NaN");
    static Polytope::Ball kept_ball;
    P.chebyshev_ball(kept_ball);
    if (kept_ball.center != ball.center || kept_ball.radius != ball.radius) finding("chebyshev_ball(Ball&) differs");
    for (int k = 0; k < 3; ++k) {
      Vector y(P.dim());
      for (int j = 0; j < P.dim(); ++j) y[j] = in.real();
      if (!y.allFinite() || y.cwiseAbs().maxCoeff() > 1e9) continue;
      (void)P.max_violation(y);
      if (!empty) check_projection(P, y);
    }
    if (P.dim() == 2) {
      try {
        const std::vector<Vector2> vs = P.vertices_2d();
        for (const Vector2& v : vs) {
          if (!v.allFinite()) finding("vertex is not finite", v[0], v[1]);
          const double tol = 1024.0 * viabot::scaled_tolerance(std::max(P.scale(), v.cwiseAbs().maxCoeff()));
          if (P.max_violation(v) > tol) finding("vertex outside the set", P.max_violation(v), tol);
        }
      } catch (const viabot::GeometryError&) {
        // unbounded
      }
      const Polytope clip = Polytope::box(Vector2(-10, -10), Vector2(10, 10));
      (void)P.vertices_2d(clip);
      const Polytope Q = P.intersect(clip);
      (void)Q.is_empty();
      kept().assign_intersection(clip, P);
      check_same(Q, "assign_intersection differs from intersect");
      (void)P.without_redundant();
    }
  } catch (const viabot::GeometryError&) {
    // a clean refusal
  }
  return 0;
}
