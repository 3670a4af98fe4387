// Polytope: construction, validation, normalization, containment,
// intersection, tangent cone, printing and equality. LP-based queries live in
// polytope_queries.cpp, the projection in projection.cpp, planar
// constructors and vertices in polygon_2d.cpp.
#include "viabot/geometry/polytope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <numeric>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"

namespace viabot {
namespace {

template <class Row>
std::string row_text(const Eigen::MatrixBase<Row>& a, double b) {
  std::string s = "a = [";
  for (Eigen::Index k = 0; k < a.size(); ++k) s += (k ? ", " : "") + format_value(a(k));
  return s + "], b = " + format_value(b);
}

// Row i, a·x ≤ b, validated and normalized into out[0 … n) and out_b, as
// from_halfspaces() documents. One routine for every constructor, so that
// a row gives the same bits whichever way it came in.
template <class Row>
void normalize_row(const Eigen::MatrixBase<Row>& a, double b, int i, double* out, double& out_b) {
  if (!a.allFinite() || !std::isfinite(b))
    throw GeometryError("Polytope: row " + std::to_string(i) + " has a non-finite entry (" + row_text(a, b) +
                        "); every entry must be finite");
  double norm = a.norm();
  // The plain sum of squares overflows for entries near 1e154 and beyond
  // (norm = ∞ would turn the row into 0) and underflows below 1e-154;
  // there, the scaled norm.
  if (!std::isfinite(norm) || norm < 1e-150) norm = a.stableNorm();
  // Entries near the largest double can make the norm itself exceed it
  // (found by fuzz_automaton_step: (2.7e306, 1.8e308) became the row 0).
  // The row is then scaled by 2⁻⁸ first, which is exact at that magnitude.
  double row_scale = 1.0;
  if (!std::isfinite(norm)) {
    row_scale = 0x1p-8;
    norm = (a * row_scale).stableNorm();
  }
  if (norm == 0.0)
    throw GeometryError("Polytope: row " + std::to_string(i) + " has a zero normal (" + row_text(a, b) +
                        "); a half-space needs a nonzero normal a");
  // +0.0 turns -0.0 into +0.0, so equal rows are bit-identical.
  for (Eigen::Index k = 0; k < a.size(); ++k) out[k] = a(k) * row_scale / norm + 0.0;
  out_b = b * row_scale / norm + 0.0;
  // The offset is checked before anything is said of the normal: a row such
  // as ([1, 0], 1e17) is a half-space 1e17 m away, not a zero normal (which
  // is what a test of the normal against the row's largest entry, |b|
  // included, used to call it). A normal tiny beside its offset is the same
  // case: ([1e-13, 0], 1) lies at 1e13.
  if (!(std::abs(out_b) <= kMaxCoordinate)) {
    const std::string distance =
        std::isfinite(out_b) ? format_exact(std::abs(out_b)) : "beyond the largest double";
    throw GeometryError("Polytope: row " + std::to_string(i) + " (" + row_text(a, b) + ") lies at distance " +
                        distance + " from the origin, beyond kMaxCoordinate = " + format_value(kMaxCoordinate) +
                        "; a half-space must lie within that distance of the origin");
  }
}

// normalize_row() for a planar row, the per-step case (a supervisor
// rebuilds its sets' rows at every instant): the same arithmetic in scalars,
// so the same bits (for two entries the sum of squares has one addition,
// and max and the divisions are exact operations). Rows it does not take
// (non-finite, a norm out of the plain sum's range, a zero normal, an offset
// beyond the coordinate range) go to normalize_row(), which refuses them or
// scales them. Test: Polytope.AssignHalfplanesIsFromHalfplanesBitForBit.
void normalize_planar_row(const Eigen::Vector3d& row, int i, double* out, double& out_b) {
  const double a0 = row[0], a1 = row[1], b = row[2];
  const double norm = std::sqrt(a0 * a0 + a1 * a1);
  const bool plain =
      std::isfinite(a0) && std::isfinite(a1) && std::isfinite(b) && std::isfinite(norm) && norm >= 1e-150;
  if (plain) {
    out[0] = a0 / norm + 0.0;
    out[1] = a1 / norm + 0.0;
    out_b = b / norm + 0.0;
    if (std::abs(out_b) <= kMaxCoordinate) return;
  }
  // A dynamic-size row, as from_halfspaces() sees a row of its matrix.
  const Eigen::Map<const Eigen::Matrix<double, 1, Eigen::Dynamic>> a(row.data(), 2);
  normalize_row(a, b, i, out, out_b);
}

void check_dim(int dim, const char* who) {
  if (dim < 1)
    throw GeometryError(std::string(who) + ": dimension " + std::to_string(dim) +
                        " is not allowed (need dim >= 1)");
}

}  // namespace

Polytope::Polytope(int dim) : dim_(dim) { check_dim(dim, "Polytope"); }

Polytope::Polytope(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Vector>& b)
    : dim_(static_cast<int>(A.cols())) {
  resize_rows(static_cast<int>(A.rows()));
  Eigen::Map<Matrix>(a_data(), rows_, dim_) = A;
  Eigen::Map<Vector>(b_data(), rows_) = b;
  update_scale();
}

void Polytope::Coefficients::grow_discarding(std::size_t entries) {
  void* block = ::operator new(sizeof(Header) + entries * sizeof(double));
  auto* header = new (block) Header{entries, 1.0};
  release();
  data_ = reinterpret_cast<double*>(header + 1);
}

void Polytope::Coefficients::release() noexcept {
  if (data_ != nullptr) ::operator delete(header());
  data_ = nullptr;
}

Polytope::Polytope(const Polytope& other) : dim_(other.dim_), rows_(other.rows_) {
  const std::size_t n = other.entries();
  if (n == 0) return;  // as a vector's copy: a block of exactly the entries, none for none
  coefficients_.grow_discarding(n);
  std::copy_n(other.coefficients_.data(), n, coefficients_.data());
  if (rows_ > 0) coefficients_.set_scale(other.scale());
}

// The scale travels with the block; the source, left without rows, has the
// whole space's.
Polytope::Polytope(Polytope&& other) noexcept
    : coefficients_(std::move(other.coefficients_)), dim_(other.dim_), rows_(other.rows_) {
  other.rows_ = 0;
}

Polytope& Polytope::operator=(Polytope&& other) noexcept {
  if (this != &other) {
    coefficients_.swap(other.coefficients_);  // the source keeps this one's buffer for its next use
    dim_ = other.dim_;
    rows_ = other.rows_;
    other.rows_ = 0;
  }
  return *this;
}

Polytope& Polytope::operator=(const Polytope& other) {
  if (this != &other) {
    reserve_entries(other.entries());  // the only step that can throw: before any change
    std::copy_n(other.coefficients_.data(), other.entries(), coefficients_.data());
    dim_ = other.dim_;
    rows_ = other.rows_;
    if (rows_ > 0) coefficients_.set_scale(other.scale());
  }
  return *this;
}

void Polytope::reserve_entries(std::size_t size) {
  const std::size_t capacity = coefficients_.capacity();
  if (size > capacity) coefficients_.grow_discarding(std::max(size, 2 * capacity));
}

void Polytope::resize_rows(int m) {
  reserve_entries(static_cast<std::size_t>(m) * static_cast<std::size_t>(dim_ + 1));
  rows_ = m;
}

void Polytope::update_scale() {
  if (rows_ == 0) return;  // the whole space: scale() is 1
  double scale = 1.0;
  const double* b = b_data();
  for (int i = 0; i < rows_; ++i) scale = std::max(scale, std::abs(b[i]));
  coefficients_.set_scale(scale);
}

Polytope Polytope::from_halfspaces(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Vector>& b) {
  check_dim(static_cast<int>(A.cols()), "Polytope::from_halfspaces");
  if (A.rows() != b.size())
    throw GeometryError("Polytope::from_halfspaces: A has " + std::to_string(A.rows()) +
                        " rows but b has " + std::to_string(b.size()) + " entries; they must agree");
  const int m = static_cast<int>(A.rows());
  const int n = static_cast<int>(A.cols());
  Polytope P(n);
  P.resize_rows(m);
  for (int i = 0; i < m; ++i) normalize_row(A.row(i), b[i], i, P.a_data() + std::ptrdiff_t{i} * n, P.b_data()[i]);
  P.update_scale();
  return P;
}

Polytope Polytope::from_stored_rows(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Vector>& b) {
  check_dim(static_cast<int>(A.cols()), "Polytope::from_stored_rows");
  if (A.rows() != b.size())
    throw GeometryError("Polytope::from_stored_rows: A has " + std::to_string(A.rows()) +
                        " rows but b has " + std::to_string(b.size()) + " entries; they must agree");
  // A stored row is a/‖a‖ with each entry rounded once, so its squared norm
  // is 1 within a few ε; 64 ε says "normalized" without admitting a row that
  // from_halfspaces() would have changed by more than rounding.
  constexpr double kUnitNorm = 64.0 * kEps;
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    auto row = [&] {
      const Eigen::RowVectorXd a = A.row(i);  // exact: such rows differ from unit length in far digits
      return "Polytope::from_stored_rows: row " + std::to_string(i) + " (a = " + format_point(a.data(), a.size()) +
             ", b = " + format_exact(b[i]) + ")";
    };
    if (!A.row(i).allFinite() || !std::isfinite(b[i]))
      throw GeometryError(row() + " has a non-finite entry; every entry must be finite");
    if (!(std::abs(A.row(i).squaredNorm() - 1.0) <= kUnitNorm))
      throw GeometryError(row() + " has a normal of length " + format_exact(A.row(i).norm()) +
                          "; a stored row's normal has unit length (use from_halfspaces for any other)");
    if (!(std::abs(b[i]) <= kMaxCoordinate))
      throw GeometryError(row() + " lies at distance " + format_exact(std::abs(b[i])) +
                          " from the origin, beyond kMaxCoordinate = " + format_value(kMaxCoordinate));
  }
  Polytope P(A, b);
  const Eigen::Index entries = (A.cols() + 1) * A.rows();
  for (Eigen::Index k = 0; k < entries; ++k) P.coefficients_.data()[k] += 0.0;
  return P;
}

void Polytope::assign_halfplanes(std::span<const Eigen::Vector3d> rows) {
  dim_ = 2;
  resize_rows(static_cast<int>(rows.size()));
  try {
    for (int i = 0; i < rows_; ++i) {
      normalize_planar_row(rows[static_cast<std::size_t>(i)], i, a_data() + 2 * std::ptrdiff_t{i}, b_data()[i]);
    }
  } catch (...) {
    resize_rows(0);
    throw;
  }
  update_scale();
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
                            "] = " + format_exact(v) + " must be finite with |value| <= " +
                            format_value(kMaxCoordinate));
    }
    if (lo[k] > hi[k])
      throw GeometryError("Polytope::box: lo[" + std::to_string(k) + "] = " + format_exact(lo[k]) +
                          " > hi[" + std::to_string(k) + "] = " + format_exact(hi[k]) +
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
  VIABOT_ASSERT(x.size() == dim(), "max_violation: point of the wrong dimension");
  // A point with a NaN or an infinity is in no set, the whole space
  // included: NaN, which every comparison (contains(), ≤ 0) answers no. The
  // maximum below would drop a NaN row (std::max keeps its first argument)
  // and could call such a point deep inside. (x − x is 0 exactly when x is
  // finite: the planar test is two subtractions on the per-step path.)
  if (dim() == 2) return max_violation_2d(x[0], x[1]);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const int m = static_cast<int>(num_facets());
  const double* a = coefficients_.data();
  const double* offsets = a + std::ptrdiff_t{m} * dim_;
  double worst = -std::numeric_limits<double>::infinity();
  if (!x.allFinite()) return kNaN;
  const int n = dim();
  for (int i = 0; i < m; ++i) {
    double s = 0.0;
    for (int k = 0; k < n; ++k) s += a[i * n + k] * x[k];
    worst = std::max(worst, s - offsets[i]);
  }
  return worst;
}

bool Polytope::contains(const Eigen::Ref<const Vector>& x, double tol) const {
  return max_violation(x) <= tol;
}

std::vector<int> Polytope::active_facets(const Eigen::Ref<const Vector>& x, double tol) const {
  if (x.size() != dim())
    throw GeometryError("Polytope::active_facets: point has dimension " + std::to_string(x.size()) +
                        ", the set " + std::to_string(dim()));
  // Every comparison with a NaN is false: such a point would have no active
  // facet, and its tangent cone would be the whole space.
  if (!x.allFinite()) {
    throw GeometryError("Polytope::active_facets: the point " + format_point(x.data(), x.size()) +
                        " must be finite (no NaN or infinity)");
  }
  std::vector<int> active;
  for (int i = 0; i < num_facets(); ++i) {
    if (b()[i] - A().row(i).dot(x) <= tol) active.push_back(i);
  }
  return active;
}

Polytope Polytope::tangent_cone(const Eigen::Ref<const Vector>& x, double tol) const {
  const std::vector<int> active = active_facets(x, tol);
  Matrix cone(static_cast<int>(active.size()), dim());
  for (int k = 0; k < static_cast<int>(active.size()); ++k) cone.row(k) = A().row(active[k]);
  return Polytope(cone, Vector::Zero(static_cast<int>(active.size())));
}

Polytope Polytope::intersect(const Polytope& other) const {
  if (dim() != other.dim())
    throw GeometryError("Polytope::intersect: dimensions differ (" + std::to_string(dim()) +
                        " and " + std::to_string(other.dim()) + "); both sets must have the same");
  Polytope out(dim());
  out.assign_intersection(*this, other);
  return out;
}

void Polytope::assign_intersection(const Polytope& p, const Polytope& q) {
  VIABOT_ASSERT(this != &p && this != &q, "assign_intersection into one of its operands");
  if (p.dim() != q.dim())
    throw GeometryError("Polytope::assign_intersection: dimensions differ (" + std::to_string(p.dim()) + " and " +
                        std::to_string(q.dim()) + "); both sets must have the same");
  const int n = p.dim();
  const int mp = p.num_facets();
  const int m = mp + q.num_facets();
  // Row k of p's rows followed by q's: its normal and its offset.
  auto normal = [&](int k) { return k < mp ? p.coefficients_.data() + std::ptrdiff_t{k} * n
                                           : q.coefficients_.data() + std::ptrdiff_t{k - mp} * n; };
  auto offset = [&](int k) { return k < mp ? p.b()[k] : q.b()[k - mp]; };
  // The canonical order: lexicographic in (a₁, …, aₙ, b). No −0.0 is
  // stored (rows are normalized with +0.0 added), so rows that compare
  // equal are bit-identical, and any sort gives the same result.
  auto less = [&](int i, int j) {
    const double* a = normal(i);
    const double* c = normal(j);
    for (int k = 0; k < n; ++k) {
      if (a[k] != c[k]) return a[k] < c[k];
    }
    return offset(i) < offset(j);
  };
  auto equal = [&](int i, int j) {
    const double* a = normal(i);
    const double* c = normal(j);
    for (int k = 0; k < n; ++k) {
      if (a[k] != c[k]) return false;
    }
    return offset(i) == offset(j);
  };
  thread_local std::vector<int> order;  // the per-step path's intersections allocate nothing once grown
  order.resize(static_cast<std::size_t>(m));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), less);
  int kept = 0;
  for (int t = 0; t < m; ++t) {
    if (t > 0 && equal(order[t], order[t - 1])) continue;
    order[kept++] = order[t];
  }
  reserve_entries(static_cast<std::size_t>(kept) * static_cast<std::size_t>(n + 1));  // may throw: before any change
  dim_ = n;
  resize_rows(kept);
  for (int t = 0; t < kept; ++t) {
    std::copy_n(normal(order[t]), n, a_data() + std::ptrdiff_t{t} * n);
    b_data()[t] = offset(order[t]);
  }
  update_scale();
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
      const double v = A()(i, k);
      const double mag = std::abs(v);
      if (k == 0) {
        s += v < 0 ? "-" : "";
      } else {
        s += v < 0 ? " - " : " + ";
      }
      s += (mag == 1.0 ? "" : format_value(mag) + " ") + name(k);
    }
    s += " <= " + format_value(b()[i]);
  }
  return s + "}";
}

bool Polytope::operator==(const Polytope& other) const {
  // The buffers hold exactly A and b, in the same layout for the same sizes.
  return dim() == other.dim() && num_facets() == other.num_facets() &&
         std::equal(coefficients_.data(), coefficients_.data() + entries(), other.coefficients_.data());
}

}  // namespace viabot
