#pragma once
// An orthonormal basis of the span of a few linearly independent unit
// normals (the working/active set of the LP and projection solvers):
//
//     N = [a_{k_0} … a_{k_{q−1}}] = Q R,   Q ∈ R^{n×q} orthonormal, R upper triangular,
//
// by modified Gram–Schmidt with one re-orthogonalization pass ("twice is
// enough"), which keeps Q orthonormal to rounding for the well-separated
// normals the solvers admit. q ≤ n; n is small, so the basis is rebuilt from
// scratch whenever the set changes rather than updated.
//
// N = Eigen::Dynamic stores n×n matrices on the heap (general dimension);
// a fixed N keeps everything inline, so the 2-D projection allocates nothing.
#include <Eigen/Core>
#include <cmath>

#include "viabot/core/error.hpp"

namespace viabot::detail {

template <int N>
class ActiveBasis {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;

  explicit ActiveBasis(int n) : n_(N == Eigen::Dynamic ? n : N) {
    VIABOT_ASSERT(N == Eigen::Dynamic || n == N, "fixed-size basis of the wrong dimension");
    if constexpr (N == Eigen::Dynamic) {
      Q_.resize(n, n);
      R_.resize(n, n);
    }
  }

  /// The dimension; a compile-time constant for fixed N, so loops unroll.
  int dim() const {
    if constexpr (N != Eigen::Dynamic) {
      return N;
    } else {
      return n_;
    }
  }
  int size() const { return q_; }

  /// Rebuilds Q, R from `q` normals; normal(c) returns a pointer to the n
  /// coefficients of the c-th one.
  template <class NormalFn>
  void factorize(int q, NormalFn normal) {
    VIABOT_ASSERT(q <= dim(), "more active normals than dimensions");
    q_ = q;
    for (int c = 0; c < q; ++c) {
      const double* a = normal(c);
      for (int k = 0; k < dim(); ++k) Q_(k, c) = a[k];
      for (int j = 0; j < c; ++j) R_(j, c) = 0.0;
      for (int pass = 0; pass < 2; ++pass) {
        for (int j = 0; j < c; ++j) {
          double h = 0.0;
          for (int k = 0; k < dim(); ++k) h += Q_(k, j) * Q_(k, c);
          for (int k = 0; k < dim(); ++k) Q_(k, c) -= h * Q_(k, j);
          R_(j, c) += h;
        }
      }
      double norm = 0.0;
      for (int k = 0; k < dim(); ++k) norm += Q_(k, c) * Q_(k, c);
      norm = std::sqrt(norm);
      VIABOT_ASSERT(norm > 0.0, "dependent normal admitted to an active set");
      R_(c, c) = norm;
      for (int k = 0; k < dim(); ++k) Q_(k, c) /= norm;
    }
  }

  /// Splits v = Q w + z with Qᵀz = 0 (w has q meaningful entries).
  void decompose(const double* v, Vec& w, Vec& z) const {
    for (int k = 0; k < dim(); ++k) z[k] = v[k];
    for (int j = 0; j < dim(); ++j) w[j] = 0.0;
    for (int pass = 0; pass < 2; ++pass) {
      for (int j = 0; j < q_; ++j) {
        double h = 0.0;
        for (int k = 0; k < dim(); ++k) h += Q_(k, j) * z[k];
        for (int k = 0; k < dim(); ++k) z[k] -= h * Q_(k, j);
        w[j] += h;
      }
    }
  }

  /// w ← R⁻¹ w (the coefficients of Q w in the basis N).
  void solve_r(Vec& w) const {
    for (int j = q_ - 1; j >= 0; --j) {
      double s = w[j];
      for (int k = j + 1; k < q_; ++k) s -= R_(j, k) * w[k];
      w[j] = s / R_(j, j);
    }
  }

  /// w ← R⁻ᵀ w (so that Nᵀ(Q w) equals the old w).
  void solve_rt(Vec& w) const {
    for (int j = 0; j < q_; ++j) {
      double s = w[j];
      for (int k = 0; k < j; ++k) s -= R_(k, j) * w[k];
      w[j] = s / R_(j, j);
    }
  }

  /// out ← Q w.
  void apply_q(const Vec& w, Vec& out) const {
    for (int k = 0; k < dim(); ++k) {
      double s = 0.0;
      for (int j = 0; j < q_; ++j) s += Q_(k, j) * w[j];
      out[k] = s;
    }
  }

 private:
  const int n_;
  int q_ = 0;
  Mat Q_;
  Mat R_;
};

}  // namespace viabot::detail
