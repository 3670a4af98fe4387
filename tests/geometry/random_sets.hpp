#pragma once
// Seeded random inputs and an independent brute-force projection for the
// geometry property tests. Random doubles come from the engine's raw output
// (support/uniform_draws.hpp), never from std::*_distribution, so cases are the
// same on every standard library.
#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "support/test_seed.hpp"
#include "support/uniform_draws.hpp"
#include "viabot/core/error.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot::test {

/// The geometry tests' engine, seeded through test_seed()
/// (support/test_seed.hpp).
class Rng : public std::mt19937_64 {
 public:
  explicit Rng(std::uint64_t seed) : std::mt19937_64(test_support::test_seed(seed)) {}
};

/// Uniform in [0, 1).
inline double uniform01(Rng& g) { return test_support::unit_from(g); }
inline double uniform(Rng& g, double lo, double hi) { return lo + (hi - lo) * uniform01(g); }
inline int uniform_int(Rng& g, int lo, int hi) {  // [lo, hi]
  return lo + static_cast<int>(g() % static_cast<std::uint64_t>(hi - lo + 1));
}
/// A uniformly distributed unit vector in Rⁿ (normalized Gaussian by Box–Muller).
inline Vector unit_vector(Rng& g, int n) {
  Vector v(n);
  do {
    for (int k = 0; k < n; ++k) {
      const double u1 = 1.0 - uniform01(g), u2 = uniform01(g);
      v[k] = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }
  } while (v.norm() < 1e-3);
  return v / v.norm();
}
inline Vector random_point(Rng& g, const Vector& center, double radius) {
  Vector p = center;
  for (int k = 0; k < center.size(); ++k) p[k] += uniform(g, -radius, radius);
  return p;
}

/// Convex hull of 3..12 random points in a square of half-width r about c.
inline Polytope random_hull(Rng& g, const Vector2& c, double r) {
  for (;;) {
    std::vector<Vector2> pts(uniform_int(g, 3, 12));
    for (auto& p : pts) p = c + Vector2{uniform(g, -r, r), uniform(g, -r, r)};
    try {
      return Polytope::convex_hull(pts);
    } catch (const GeometryError&) {
      // collinear draw (practically never): draw again
    }
  }
}

/// m random half-spaces aᵢ·(x − c) ≤ sᵢ with sᵢ ∈ [0.1 r, r]: non-empty
/// (contains c), bounded when the normals surround c (not always).
inline Polytope random_halfspaces(Rng& g, const Vector& c, double r, int m) {
  const int n = static_cast<int>(c.size());
  Polytope::Matrix A(m, n);
  Vector b(m);
  for (int i = 0; i < m; ++i) {
    const Vector a = unit_vector(g, n);
    A.row(i) = a.transpose();
    b[i] = a.dot(c) + uniform(g, 0.1 * r, r);
  }
  return Polytope::from_halfspaces(A, b);
}

inline Polytope random_regular(Rng& g, const Vector2& c, double r) {
  const int facets = uniform_int(g, 3, 16);
  const double radius = uniform(g, 0.2 * r, r);
  return Polytope::regular_polygon(facets, radius, c, uniform(g, -4.0, 4.0));
}

/// A set of any of the kinds the LPs meet, in Rⁿ: the whole space (1 in
/// 10), an empty set (two opposite rows 2 m apart beside random ones, 1 in
/// 10), a planar hull (1 in 5, n = 2), or 1 … 24 random half-spaces about a
/// random centre up to 50 m out (bounded or not).
inline Polytope random_mixed_set(Rng& g, int n) {
  const int kind = uniform_int(g, 0, 9);
  const Vector c = random_point(g, Vector::Zero(n), 50.0);
  if (kind == 0) return Polytope::whole_space(n);
  if (kind == 1) {
    const Polytope others = random_halfspaces(g, c, 3.0, uniform_int(g, 0, 6));
    const Vector a = unit_vector(g, n);
    Polytope::Matrix A(others.num_facets() + 2, n);
    Vector b(others.num_facets() + 2);
    A.topRows(others.num_facets()) = others.A();
    b.head(others.num_facets()) = others.b();
    A.row(others.num_facets()) = a.transpose();
    b[others.num_facets()] = a.dot(c) - 1.0;
    A.row(others.num_facets() + 1) = -a.transpose();
    b[others.num_facets() + 1] = -a.dot(c) - 1.0;
    return Polytope::from_halfspaces(A, b);
  }
  if (n == 2 && kind <= 3) return random_hull(g, Vector2(c[0], c[1]), uniform(g, 0.1, 5.0));
  const double radius = uniform(g, 0.1, 5.0);
  return random_halfspaces(g, c, radius, uniform_int(g, 1, 24));
}

/// Independent reference projection: every subset S of at most n rows, the
/// equality-constrained projection x = y − N_S λ with N_Sᵀx = b_S solved by
/// a dense LDLᵀ of N_SᵀN_S; keep x feasible within `tol` with λ ≥ −tol, return
/// the nearest. Exponential, for small m only.
inline std::optional<Vector> brute_force_projection(const Polytope& P, const Vector& y, double tol) {
  const int n = P.dim(), m = P.num_facets();
  std::optional<Vector> best;
  double best_d = std::numeric_limits<double>::infinity();
  auto consider = [&](const Vector& x) {
    if (P.max_violation(x) > tol) return;
    const double d = (x - y).norm();
    if (d < best_d) {
      best_d = d;
      best = x;
    }
  };
  consider(y);
  std::vector<int> subset;
  auto recurse = [&](auto&& self, int start) -> void {
    if (!subset.empty()) {
      const int q = static_cast<int>(subset.size());
      Eigen::MatrixXd N(n, q);
      Eigen::VectorXd bs(q);
      for (int k = 0; k < q; ++k) {
        N.col(k) = P.A().row(subset[k]).transpose();
        bs[k] = P.b()[subset[k]];
      }
      const Eigen::MatrixXd G = N.transpose() * N;
      Eigen::FullPivLU<Eigen::MatrixXd> lu(G);
      if (lu.rank() == q) {
        const Eigen::VectorXd lambda = lu.solve(N.transpose() * y - bs);
        if (lambda.minCoeff() >= -tol) consider(y - N * lambda);
      }
    }
    if (static_cast<int>(subset.size()) == n) return;
    for (int i = start; i < m; ++i) {
      subset.push_back(i);
      self(self, i + 1);
      subset.pop_back();
    }
  };
  recurse(recurse, 0);
  return best;
}

/// A planar set's rows to the last bit, "{a0, a1, b}, …", for failure
/// messages: pasted into std::vector<Eigen::Vector3d>{…} and
/// Polytope::from_halfplanes, they give the same set back (to_string()
/// rounds to six digits).
inline std::string exact_rows(const Polytope& P) {
  std::string out;
  char buf[96];
  for (int i = 0; i < P.num_facets(); ++i) {
    std::snprintf(buf, sizeof buf, "%s{%.17g, %.17g, %.17g}", i ? ", " : "", P.A()(i, 0), P.A()(i, 1), P.b()[i]);
    out += buf;
  }
  return out;
}

}  // namespace viabot::test
