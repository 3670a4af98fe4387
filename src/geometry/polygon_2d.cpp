// Planar constructors (half-planes, regular polygons, convex hulls) and the
// vertices of a planar polytope.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <vector>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot {
namespace {

std::string point_text(const Vector2& p) { return format_point(p.data(), 2); }

void check_coordinate(const char* who, const std::string& what, double v) {
  if (!std::isfinite(v) || std::abs(v) > kMaxCoordinate)
    throw GeometryError(std::string(who) + ": " + what + " = " + format_exact(v) +
                        " must be finite with |value| <= kMaxCoordinate = " +
                        format_value(kMaxCoordinate));
}

// rotation − n·2π for some whole n, to within 2.5ε rad of the exact value,
// for 2π < |rotation| ≤ kMaxPolygonRotation (Cody–Waite with 2π in two
// parts). 2π = kTwoPiHi + kTwoPiLo + O(2.5e-32), kTwoPiHi the double
// nearest 2π (in [4, 8), so a multiple of 2⁻⁵⁰).
//  - The first fma is exact: rotation (|rotation| ≥ 4) and n·kTwoPiHi are
//    multiples of 2⁻⁵⁰, and their difference is below 8 in magnitude (n is
//    the rounded quotient, off by at most ½ + |q|ε/2 ≤ 0.68 turns for
//    |q| ≤ 1e16/2π), so it has at most 53 significant bits.
//  - The second adds one rounding (≤ 2ε at a result below 4.3) and n times
//    kTwoPiLo's own error (≤ 1.6e15 · 2.5e-32 ≈ 0.2ε).
// Without it, rotation + 2πk/facets rounded at the rotation's magnitude:
// at 1e15 (one ulp is 0.125 rad) the rows were off by 0.07, at 1e17 every
// angle was the same.
double reduce_rotation(double rotation) {
  constexpr double kTwoPiHi = 2.0 * std::numbers::pi;
  constexpr double kTwoPiLo = 2.4492935982947064e-16;  // 2π − kTwoPiHi
  const double n = std::round(rotation / kTwoPiHi);
  const double hi = std::fma(-n, kTwoPiHi, rotation);
  return std::fma(-n, kTwoPiLo, hi);
}

// a + b = s + e exactly (Knuth's two-sum).
void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double b_part = s - a;
  e = (a - (s - b_part)) + (b - b_part);
}

// The sign of (a − o) × (b − o): +1 when o, a, b turn counter-clockwise, −1
// clockwise, 0 on one line; exactly, not as rounding has it. The hull's
// chain used to take the sign of the rounded product, and kept as a vertex
// a point C just inside the line through its neighbours B and D (by
// ~ε·|BD|); when C was close to D, the row of the short edge C → D, a
// direction fixed only to ~ε|BD|/|CD|, cut the far vertex B off by |BC|
// times that (found by Polytope.ConvexHullOfAnyCloudIsBoundedAndTight: a
// corner 3e-9 m outside, 4.4 times the tolerance; kept as
// Polytope.ConvexHullDecidesTurnsExactly). Shewchuk's orient2d filter
// decides almost every case from the rounded value; the rest (points on
// one line to rounding) are summed exactly: each difference as two doubles
// (two-sum), each product of those as two (fma), the sixteen parts as a
// nonoverlapping expansion, whose largest part has the sign of the sum.
// Each difference vector is first scaled by a power of two (which keeps the
// sign) when it is short, so that the products do not underflow; parts
// below 2⁻¹⁰²² of |a − o|·|b − o| can still be lost, which moves a point's
// side by less than 1e-300 of the hull's extent.
int orientation(const Vector2& o, const Vector2& a, const Vector2& b) {
  const double left = (a.x() - o.x()) * (b.y() - o.y());
  const double right = (a.y() - o.y()) * (b.x() - o.x());
  const double det = left - right;
  const double magnitude = std::abs(left) + std::abs(right);
  constexpr double kUnit = 0.5 * kEps;                     // 2⁻⁵³
  constexpr double kBound = (3.0 + 16.0 * kUnit) * kUnit;  // Shewchuk's ccwerrboundA
  if (magnitude > 0x1p-900) {  // no product near the subnormal range: the bound holds
    if (det > kBound * magnitude) return 1;
    if (-det > kBound * magnitude) return -1;
  }
  // The differences exactly, u = a − o and w = b − o, each as hi + lo.
  double u[4], w[4];  // x hi, x lo, y hi, y lo
  two_sum(a.x(), -o.x(), u[0], u[1]);
  two_sum(a.y(), -o.y(), u[2], u[3]);
  two_sum(b.x(), -o.x(), w[0], w[1]);
  two_sum(b.y(), -o.y(), w[2], w[3]);
  for (double* v : {u, w}) {
    const double longest = std::max(std::abs(v[0]), std::abs(v[2]));
    if (longest == 0.0) return 0;  // a or b is o
    if (longest < 1.0) {
      const int up = -std::ilogb(longest);
      for (int k = 0; k < 4; ++k) v[k] = std::ldexp(v[k], up);
    }
  }
  // u.x·w.y − u.y·w.x as sixteen parts: (hi + lo)(hi + lo), each product
  // as p + e.
  double expansion[17];
  int size = 0;
  auto add = [&](double x) {  // Shewchuk's grow-expansion
    for (int k = 0; k < size; ++k) {
      double sum, error;
      two_sum(x, expansion[k], sum, error);
      expansion[k] = error;
      x = sum;
    }
    expansion[size++] = x;
  };
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      const double p = u[i] * w[2 + j], q = -(u[2 + i] * w[j]);
      add(p);
      add(std::fma(u[i], w[2 + j], -p));
      add(q);
      add(std::fma(-u[2 + i], w[j], -q));
    }
  }
  for (int k = size - 1; k >= 0; --k) {
    if (expansion[k] != 0.0) return expansion[k] > 0.0 ? 1 : -1;
  }
  return 0;
}

// u's direction as a unit vector, u ≠ 0: scaled by its largest entry first,
// so that the squares neither underflow (an edge of 1e-170 m) nor overflow.
Vector2 unit_direction(const Vector2& u) {
  const Vector2 w = u / std::max(std::abs(u.x()), std::abs(u.y()));
  return w / w.norm();
}

// Whether a convex polygon (its vertices counter-clockwise, at least three,
// consecutive ones distinct) is at most `limit` wide, i.e. lies in a strip of
// that width, and its width if so (infinity otherwise). The narrowest strip
// has one side along an edge, and the farthest vertex from an edge's line
// moves forward with the edge (rotating calipers), so the height of the
// vertex so found, for every edge, is O(m) in all. That height is a lower
// bound (the vertex is a vertex); where rounding stalls the search (heights
// at rounding level just after the edge, nearly collinear vertices), it may
// be too low, so an edge whose height is within the limit is measured again
// over every vertex before the polygon is called that thin. Heights carry
// an error of about ε times the polygon's extent.
double width_within(std::span<const Vector2> h, double limit) {
  const std::size_t m = h.size();
  std::size_t j = 1;
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t i1 = i + 1 == m ? 0 : i + 1;
    const Vector2 t = unit_direction(h[i1] - h[i]);
    auto height = [&](std::size_t k) { return t.x() * (h[k].y() - h[i].y()) - t.y() * (h[k].x() - h[i].x()); };
    if (j == i) j = i1;
    for (;;) {
      const std::size_t next = j + 1 == m ? 0 : j + 1;
      if (next == i || !(height(next) > height(j))) break;
      j = next;
    }
    if (height(j) > limit) continue;
    double lo = 0.0, hi = 0.0;
    for (std::size_t k = 0; k < m; ++k) {
      lo = std::min(lo, height(k));
      hi = std::max(hi, height(k));
    }
    if (hi - lo <= limit) return hi - lo;
  }
  return std::numeric_limits<double>::infinity();
}

// A hull vertex whose interior angle is below 0.5 rad gets a cap (see
// assign_convex_hull()): cos 0.5.
constexpr double kCapCosine = 0.87758256189037276;

}  // namespace

Polytope Polytope::from_halfplanes(std::span<const Eigen::Vector3d> rows) {
  Matrix A(static_cast<int>(rows.size()), 2);
  Vector b(static_cast<int>(rows.size()));
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    A(i, 0) = rows[i][0];
    A(i, 1) = rows[i][1];
    b[i] = rows[i][2];
  }
  return from_halfspaces(A, b);
}

Polytope Polytope::regular_polygon(int facets, double radius, const Vector2& center,
                                   double rotation) {
  Polytope P(2);
  P.assign_regular_polygon(facets, radius, center, rotation);
  return P;
}

void Polytope::assign_regular_polygon(int facets, double radius, const Vector2& center, double rotation) {
  constexpr const char* kWho = "Polytope::regular_polygon";
  if (facets < 3)
    throw GeometryError(std::string(kWho) + ": facets = " + std::to_string(facets) +
                        "; a polygon needs at least 3 facets");
  if (!std::isfinite(radius) || radius <= 0.0)
    throw GeometryError(std::string(kWho) + ": radius = " + format_value(radius) +
                        " must be finite and > 0");
  check_coordinate(kWho, "radius", radius);
  check_coordinate(kWho, "center.x", center.x());
  check_coordinate(kWho, "center.y", center.y());
  if (!(std::abs(rotation) <= kMaxPolygonRotation))  // NaN fails too
    throw GeometryError(std::string(kWho) + ": rotation = " + format_exact(rotation) +
                        " rad must be finite with |rotation| <= " + format_value(kMaxPolygonRotation) +
                        " rad (reduce it modulo 2*pi first)");
  // Within one turn either way the angles below are as they always were, bit
  // for bit; beyond, the rotation is reduced first (reduce_rotation()).
  const double turned = std::abs(rotation) <= 2.0 * std::numbers::pi ? rotation : reduce_rotation(rotation);
  // Facet k joins vertex k (angle a_k) and vertex k+1: its outward normal
  // points at the mid angle a_k + π/facets, at distance r·cos(π/facets).
  // The rows are gathered in a buffer kept per thread (a moving intercept
  // set is rebuilt at every supervisor instant).
  const double half = std::numbers::pi / facets;
  const double apothem = radius * std::cos(half);
  thread_local std::vector<Eigen::Vector3d> rows;
  rows.resize(static_cast<std::size_t>(facets));
  for (int k = 0; k < facets; ++k) {
    const double mid = 2.0 * std::numbers::pi * k / facets + turned + half;
    const double a0 = std::cos(mid), a1 = std::sin(mid);
    rows[static_cast<std::size_t>(k)] = Eigen::Vector3d(a0, a1, a0 * center.x() + a1 * center.y() + apothem);
  }
  assign_halfplanes(rows);
}

Polytope Polytope::convex_hull(std::span<const Vector2> points) {
  Polytope P(2);
  P.assign_convex_hull(points);
  return P;
}

void Polytope::assign_convex_hull(std::span<const Vector2> points) {
  constexpr const char* kWho = "Polytope::convex_hull";
  auto valid = [](double v) { return std::isfinite(v) && std::abs(v) <= kMaxCoordinate; };
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (valid(points[i].x()) && valid(points[i].y())) continue;
    const std::string what = "point " + std::to_string(i) + " " + point_text(points[i]) + " coordinate";
    check_coordinate(kWho, what, points[i].x());
    check_coordinate(kWho, what, points[i].y());
  }
  if (points.size() < 3)
    throw GeometryError(std::string(kWho) + ": got " + std::to_string(points.size()) +
                        " points; needs at least 3 points that are not collinear");
  // The sorted points, the chain, its edges' directions and the rows, kept
  // per thread: the simulator asks for the interceptors' hull at every
  // sample.
  struct Scratch {
    std::vector<Vector2> sorted, chain, directions;
    std::vector<Eigen::Vector3d> rows;
  };
  thread_local Scratch scratch;
  // Andrew's monotone chain; points on an edge are dropped (a turn that is
  // not counter-clockwise, exactly, pops).
  std::vector<Vector2>& p = scratch.sorted;
  p.assign(points.begin(), points.end());
  std::sort(p.begin(), p.end(), [](const Vector2& a, const Vector2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  std::vector<Vector2>& hull = scratch.chain;
  hull.resize(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // lower chain
    while (k >= 2 && orientation(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && orientation(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k > 0 ? k - 1 : 0);  // the last point repeats the first
  if (hull.size() < 3)
    throw GeometryError(std::string(kWho) + ": the " + std::to_string(points.size()) +
                        " points are collinear (or coincide); a hull needs 3 points not on one line");
  // Collinear within the tolerance: every point within tol of one line (the
  // hull at most 2·tol wide). Such points are refused as exactly collinear
  // ones are: their hull is thinner than the rounding its rows carry, and
  // with three rows two almost opposite sides could make the stored set a
  // strip, unbounded (found by testers: [[0, 0], [1, 1], [2, 2.000000000000001]]
  // held a robot at (100, 100)).
  double extent = 1.0;
  for (const Vector2& v : hull) extent = std::max({extent, std::abs(v.x()), std::abs(v.y())});
  const double tol = scaled_tolerance(extent);
  const double width = width_within(hull, 2.0 * tol);
  if (width <= 2.0 * tol)
    throw GeometryError(std::string(kWho) + ": the " + std::to_string(points.size()) +
                        " points are collinear within the tolerance " + format_value(tol) + " (all lie within " +
                        format_value(0.5 * width) + " of one line); a hull needs 3 points not on one line");
  const std::size_t m = hull.size();
  std::vector<Vector2>& direction = scratch.directions;  // of edge e, from vertex e to e+1
  direction.resize(m);
  for (std::size_t e = 0; e < m; ++e) direction[e] = unit_direction(hull[e + 1 == m ? 0 : e + 1] - hull[e]);
  // Facet e joins vertex e to vertex e+1, its outward normal to the right
  // of that edge (the vertices run counter-clockwise). Before it, at vertex e
  // (for vertex 0: after the last facet), a cap if the vertex is sharp.
  std::vector<Eigen::Vector3d>& rows = scratch.rows;
  rows.clear();
  auto add_cap = [&](std::size_t e) {
    const Vector2& in = direction[e == 0 ? m - 1 : e - 1];
    const Vector2& out = direction[e];
    // cos of the interior angle: the directions from the vertex to its two
    // neighbours are −in and out.
    if (!(-in.dot(out) > kCapCosine)) return;
    const Vector2 outward = in - out;  // along the vertex's outward bisector
    const Vector2& v = hull[e];
    if (std::abs(outward.x()) >= std::abs(outward.y())) {
      const double s = outward.x() > 0.0 ? 1.0 : -1.0;
      rows.emplace_back(s, 0.0, s * v.x());
    } else {
      const double s = outward.y() > 0.0 ? 1.0 : -1.0;
      rows.emplace_back(0.0, s, s * v.y());
    }
  };
  for (std::size_t e = 0; e < m; ++e) {
    if (e > 0) add_cap(e);
    const Vector2& a = hull[e];
    const Vector2& b = hull[e + 1 == m ? 0 : e + 1];
    const Vector2 normal(b.y() - a.y(), a.x() - b.x());
    // The midpoint makes the offset symmetric in the two vertices.
    rows.emplace_back(normal.x(), normal.y(), normal.dot(0.5 * (a + b)));
  }
  add_cap(0);
  assign_halfplanes(rows);
}

std::vector<Vector2> Polytope::vertices_2d() const {
  if (dim() != 2)
    throw GeometryError("Polytope::vertices_2d: the set has dimension " + std::to_string(dim()) +
                        "; vertices are only computed for planar sets");
  if (is_whole_space())
    throw GeometryError("Polytope::vertices_2d: the set " + to_string() +
                        " is unbounded; use vertices_2d(clip)");
  const int m = num_facets();
  const double tol = scaled_tolerance(scale());
  // Facets in counter-clockwise order of their normals' angles; the piece of
  // each facet's line inside P starts at a vertex, so the start points in
  // this order are the vertices in counter-clockwise order.
  std::vector<double> angle(m);
  for (int i = 0; i < m; ++i) angle[i] = std::atan2(A()(i, 1), A()(i, 0));
  std::vector<int> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return angle[i] < angle[j]; });

  std::vector<Vector2> out;
  for (int i : order) {
    const Vector2 a(A()(i, 0), A()(i, 1));
    const Vector2 d(-a.y(), a.x());  // along the line, P on the left
    const Vector2 p0 = b()[i] * a;
    double t_lo = -std::numeric_limits<double>::infinity();
    double t_hi = std::numeric_limits<double>::infinity();
    int j_lo = -1;
    bool feasible = true;
    for (int j = 0; j < m && feasible; ++j) {
      if (j == i) continue;
      const Vector2 aj(A()(j, 0), A()(j, 1));
      const double ad = aj.dot(d);
      const double room = b()[j] - aj.dot(p0);
      if (std::abs(ad) <= kEps) {
        feasible = room >= -tol;  // parallel: the whole line is in or out
      } else if (ad > 0.0) {
        t_hi = std::min(t_hi, room / ad);
      } else if (room / ad > t_lo) {
        t_lo = room / ad;
        j_lo = j;
      }
    }
    if (!feasible || t_lo > t_hi + tol) continue;
    if (!std::isfinite(t_lo) || !std::isfinite(t_hi))
      throw GeometryError("Polytope::vertices_2d: the set " + to_string() +
                          " is unbounded; use vertices_2d(clip)");
    // The vertex as the exact intersection of lines i and j_lo (Cramer):
    // p0 + t·d loses digits when p0 is far from the vertex. But where the
    // two lines are nearly parallel, Cramer's point is ill-determined along
    // them (an error of ε/det) and may leave a third facet by far more than
    // tol; p0 + t_lo·d satisfies every facet to rounding by construction
    // (t_lo ≤ t_hi). Keep whichever violates the set less (found by
    // fuzz_polytope: a needle between facets 6e-10 rad apart).
    const Vector2 aj(A()(j_lo, 0), A()(j_lo, 1));
    const double det = a.x() * aj.y() - a.y() * aj.x();
    Vector2 v((b()[i] * aj.y() - a.y() * b()[j_lo]) / det, (a.x() * b()[j_lo] - b()[i] * aj.x()) / det);
    const Vector2 along = p0 + t_lo * d;
    if (max_violation(along) < max_violation(v)) v = along;
    // Both can still be outside where three facets almost meet and two of
    // them are almost parallel: t_lo itself is then ill-determined (found by
    // fuzz_polytope: facets 4.6e-8 rad apart, the vertex 1.5e-8 outside a
    // third facet). The exact projection puts such a point into P, within
    // its bound (project()), at the nearest point, which is the vertex as
    // well as the rows determine it.
    if (max_violation(v) > tol) v = project_2d(v);
    const double dedupe = 16.0 * tol;
    if (out.empty() || (v - out.back()).lpNorm<Eigen::Infinity>() > dedupe) out.push_back(v);
  }
  while (out.size() > 1 && (out.back() - out.front()).lpNorm<Eigen::Infinity>() <= 16.0 * tol)
    out.pop_back();
  return out;
}

std::vector<Vector2> Polytope::vertices_2d(const Polytope& clip) const {
  return intersect(clip).vertices_2d();
}

}  // namespace viabot
