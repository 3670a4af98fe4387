// Polytope: construction, validation, normalization, containment,
// intersection, tangent cone, printing and equality. LP-based queries live in
// polytope_queries.cpp, the projection in projection.cpp, planar
// constructors and vertices in polygon_2d.cpp.
#include "viabot/geometry/polytope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "format.hpp"
#include "viabot/core/error.hpp"

namespace viabot {
namespace {

// A normal shorter than this fraction of the row's largest entry is zero.
constexpr double kZeroNormalRatio = 1e-12;

std::string row_text(const Polytope::Matrix& A, const Vector& b, int i) {
  std::string s = "a = [";
  for (int k = 0; k < A.cols(); ++k) s += (k ? ", " : "") + detail::fmt(A(i, k));
  return s + "], b = " + detail::fmt(b[i]);
}

void check_dim(int dim, const char* who) {
  if (dim < 1)
    throw GeometryError(std::string(who) + ": dimension " + std::to_string(dim) +
                        " is not allowed (need dim >= 1)");
}

// Lexicographic order of rows (a₁, …, aₙ, b); -0.0 never occurs (rows are
// normalized with +0.0 added), so this is a strict weak order on bit patterns.
bool row_less(const Polytope::Matrix& A, const Vector& b, int i, int j) {
  for (int k = 0; k < A.cols(); ++k) {
    if (A(i, k) != A(j, k)) return A(i, k) < A(j, k);
  }
  return b[i] < b[j];
}

bool row_equal(const Polytope::Matrix& A, const Vector& b, int i, const Polytope::Matrix& B,
               const Vector& c, int j) {
  return A.row(i) == B.row(j) && b[i] == c[j];
}

}  // namespace

Polytope::Polytope(int dim) {
  check_dim(dim, "Polytope");
  A_.resize(0, dim);
  b_.resize(0);
}

Polytope::Polytope(Matrix A, Vector b) : A_(std::move(A)), b_(std::move(b)) {
  scale_ = 1.0;
  for (int i = 0; i < b_.size(); ++i) scale_ = std::max(scale_, std::abs(b_[i]));
}

Polytope Polytope::from_halfspaces(const Matrix& A, const Vector& b) {
  check_dim(static_cast<int>(A.cols()), "Polytope::from_halfspaces");
  if (A.rows() != b.size())
    throw GeometryError("Polytope::from_halfspaces: A has " + std::to_string(A.rows()) +
                        " rows but b has " + std::to_string(b.size()) + " entries; they must agree");
  const int m = static_cast<int>(A.rows());
  Matrix An(m, A.cols());
  Vector bn(m);
  for (int i = 0; i < m; ++i) {
    if (!A.row(i).allFinite() || !std::isfinite(b[i]))
      throw GeometryError("Polytope: row " + std::to_string(i) + " has a non-finite entry (" +
                          row_text(A, b, i) + "); every entry must be finite");
    double norm = A.row(i).norm();
    // The plain sum of squares overflows for entries near 1e154 and beyond
    // (norm = ∞ would turn the row into 0) and underflows below 1e-154;
    // there, the scaled norm.
    if (!std::isfinite(norm) || norm < 1e-150) norm = A.row(i).stableNorm();
    // Entries near the largest double can make the norm itself exceed it
    // (found by fuzz_automaton_step: (2.7e306, 1.8e308) became the row 0).
    // The row is then scaled by 2⁻⁸ first, which is exact at that magnitude.
    double row_scale = 1.0;
    if (!std::isfinite(norm)) {
      row_scale = 0x1p-8;
      norm = (A.row(i) * row_scale).stableNorm();
    }
    const double biggest = std::max(A.row(i).cwiseAbs().maxCoeff(), std::abs(b[i])) * row_scale;
    if (norm == 0.0 || norm < kZeroNormalRatio * biggest)
      throw GeometryError("Polytope: row " + std::to_string(i) + " has a zero normal (" +
                          row_text(A, b, i) + "); a half-space needs a nonzero normal a");
    // +0.0 turns -0.0 into +0.0, so equal rows are bit-identical.
    for (int k = 0; k < A.cols(); ++k) An(i, k) = A(i, k) * row_scale / norm + 0.0;
    bn[i] = b[i] * row_scale / norm + 0.0;
    if (std::abs(bn[i]) > kMaxCoordinate)
      throw GeometryError("Polytope: row " + std::to_string(i) + " (" + row_text(A, b, i) +
                          ") lies at distance " + detail::fmt(std::abs(bn[i])) +
                          " from the origin, beyond kMaxCoordinate = " +
                          detail::fmt(kMaxCoordinate));
  }
  return Polytope(std::move(An), std::move(bn));
}

Polytope Polytope::whole_space(int dim) { return Polytope(dim); }

Polytope Polytope::box(const Vector& lo, const Vector& hi) {
  if (lo.size() != hi.size())
    throw GeometryError("Polytope::box: lo has " + std::to_string(lo.size()) +
                        " entries but hi has " + std::to_string(hi.size()) + "; they must agree");
  const int n = static_cast<int>(lo.size());
  check_dim(n, "Polytope::box");
  for (int k = 0; k < n; ++k) {
    for (const auto& [name, v] : {std::pair{"lo", lo[k]}, std::pair{"hi", hi[k]}}) {
      if (!std::isfinite(v) || std::abs(v) > kMaxCoordinate)
        throw GeometryError(std::string("Polytope::box: ") + name + "[" + std::to_string(k) +
                            "] = " + detail::fmt(v) + " must be finite with |value| <= " +
                            detail::fmt(kMaxCoordinate));
    }
    if (lo[k] > hi[k])
      throw GeometryError("Polytope::box: lo[" + std::to_string(k) + "] = " + detail::fmt(lo[k]) +
                          " > hi[" + std::to_string(k) + "] = " + detail::fmt(hi[k]) +
                          "; need lo <= hi componentwise");
  }
  // Rows (e_k, hi_k), (−e_k, −lo_k) for k = 0, 1, …
  Matrix A = Matrix::Zero(2 * n, n);
  Vector b(2 * n);
  for (int k = 0; k < n; ++k) {
    A(2 * k, k) = 1.0;
    A(2 * k + 1, k) = -1.0;
    b[2 * k] = hi[k] + 0.0;
    b[2 * k + 1] = -lo[k] + 0.0;
  }
  return Polytope(std::move(A), std::move(b));
}

double Polytope::max_violation(const Eigen::Ref<const Vector>& x) const {
  VIABOT_ASSERT(x.size() == A_.cols(), "max_violation: point of the wrong dimension");
  const int m = static_cast<int>(A_.rows());
  const double* a = A_.data();
  const double* b = b_.data();
  double worst = -std::numeric_limits<double>::infinity();
  if (A_.cols() == 2) {
    const double x0 = x[0], x1 = x[1];
    for (int i = 0; i < m; ++i) worst = std::max(worst, a[2 * i] * x0 + a[2 * i + 1] * x1 - b[i]);
    return worst;
  }
  const int n = static_cast<int>(A_.cols());
  for (int i = 0; i < m; ++i) {
    double s = 0.0;
    for (int k = 0; k < n; ++k) s += a[i * n + k] * x[k];
    worst = std::max(worst, s - b[i]);
  }
  return worst;
}

bool Polytope::contains(const Eigen::Ref<const Vector>& x, double tol) const {
  return max_violation(x) <= tol;
}

std::vector<int> Polytope::active_facets(const Eigen::Ref<const Vector>& x, double tol) const {
  if (x.size() != A_.cols())
    throw GeometryError("Polytope::active_facets: point has dimension " + std::to_string(x.size()) +
                        ", the set " + std::to_string(dim()));
  std::vector<int> active;
  for (int i = 0; i < num_facets(); ++i) {
    if (b_[i] - A_.row(i).dot(x) <= tol) active.push_back(i);
  }
  return active;
}

Polytope Polytope::tangent_cone(const Eigen::Ref<const Vector>& x, double tol) const {
  const std::vector<int> active = active_facets(x, tol);
  Matrix A(static_cast<int>(active.size()), A_.cols());
  for (int k = 0; k < static_cast<int>(active.size()); ++k) A.row(k) = A_.row(active[k]);
  return Polytope(std::move(A), Vector::Zero(static_cast<int>(active.size())));
}

Polytope Polytope::intersect(const Polytope& other) const {
  if (dim() != other.dim())
    throw GeometryError("Polytope::intersect: dimensions differ (" + std::to_string(dim()) +
                        " and " + std::to_string(other.dim()) + "); both sets must have the same");
  const int m = num_facets() + other.num_facets();
  Matrix A(m, A_.cols());
  Vector b(m);
  A.topRows(num_facets()) = A_;
  A.bottomRows(other.num_facets()) = other.A_;
  b.head(num_facets()) = b_;
  b.tail(other.num_facets()) = other.b_;
  std::vector<int> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) { return row_less(A, b, i, j); });
  Matrix As(m, A_.cols());
  Vector bs(m);
  int kept = 0;
  for (int i : order) {
    if (kept > 0 && row_equal(A, b, i, As, bs, kept - 1)) continue;
    As.row(kept) = A.row(i);
    bs[kept] = b[i];
    ++kept;
  }
  return Polytope(As.topRows(kept), bs.head(kept));
}

std::string Polytope::to_string() const {
  const int n = dim();
  auto name = [n](int k) -> std::string {
    if (n <= 3) return std::string(1, "xyz"[k]);
    std::string s = "x";
    s += std::to_string(k + 1);
    return s;
  };
  if (is_whole_space()) return "{whole R^" + std::to_string(n) + "}";
  std::string s = "{";
  for (int i = 0; i < num_facets(); ++i) {
    if (i) s += ", ";
    for (int k = 0; k < n; ++k) {
      const double v = A_(i, k);
      const double mag = std::abs(v);
      if (k == 0) {
        s += v < 0 ? "-" : "";
      } else {
        s += v < 0 ? " - " : " + ";
      }
      s += (mag == 1.0 ? "" : detail::fmt(mag) + " ") + name(k);
    }
    s += " <= " + detail::fmt(b_[i]);
  }
  return s + "}";
}

bool Polytope::operator==(const Polytope& other) const {
  return dim() == other.dim() && num_facets() == other.num_facets() && A_ == other.A_ &&
         b_ == other.b_;
}

}  // namespace viabot
