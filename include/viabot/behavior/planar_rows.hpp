#pragma once
// The facets aᵢ·x ≤ bᵢ of a planar polytope, stored by column (a₀, a₁, b)
// for the automaton's per-step scans. The slack of every facet,
//     sᵢ(x) = bᵢ − (aᵢ₀·x₀ + aᵢ₁·x₁),
// is then one vectorized pass, and the largest violation is −min sᵢ exactly
// (IEEE subtraction is sign-symmetric: fl(c − b) = −fl(b − c)), so the
// guards and the facet gathering read the same numbers.
//
// The columns are padded to a multiple of kLanes with copies of the last
// row, so that least_slack() runs kLanes independent minima without a
// remainder loop; a copy changes no minimum. For finite x the result is
// the minimum of the real rows' slacks, bit for bit, whatever the order.
//
// The object is one pointer (8 bytes; an automaton keeps three sets of
// rows, a fleet one automaton per robot): to a heap block that holds the
// counts and the columns, or, while no rows have been held, to a shared
// block of none, so that no reader tests for a null pointer. A copy owns a
// block of its own.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "viabot/core/numeric.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot {

class PlanarRows {
 public:
  PlanarRows() = default;
  /// The rows of a planar polytope (dim() == 2), in its own order.
  explicit PlanarRows(const Polytope& p) { assign(p); }
  PlanarRows(const PlanarRows& other);
  PlanarRows(PlanarRows&& other) noexcept : block_(std::exchange(other.block_, no_rows())) {}
  PlanarRows& operator=(const PlanarRows& other);
  PlanarRows& operator=(PlanarRows&& other) noexcept {
    PlanarRows(std::move(other)).swap(*this);
    return *this;
  }
  ~PlanarRows() { release(); }
  /// *this = PlanarRows(p), in this object's own buffer: no allocation once
  /// it has held that many rows.
  void assign(const Polytope& p);

  int size() const { return block_->size; }
  double a0(int i) const { return columns()[static_cast<std::size_t>(i)]; }
  double a1(int i) const { return columns()[block_->padded + static_cast<std::size_t>(i)]; }
  double b(int i) const { return columns()[2 * std::size_t{block_->padded} + static_cast<std::size_t>(i)]; }
  /// sᵢ(x), with the same expression as least_slack().
  double slack(int i, const Vector2& x) const { return b(i) - (a0(i) * x.x() + a1(i) * x.y()); }

  /// minᵢ sᵢ(x): the slack of the nearest facet; +∞ without rows.
  double least_slack(const Vector2& x) const {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const std::size_t n = block_->padded;  // a multiple of kLanes
    const double* a0 = columns();
    const double* a1 = a0 + n;
    const double* b = a1 + n;
#if defined(__SSE2__)
    // Two rows per register, two registers per round: the compiler does not
    // vectorize the minimum by itself (measured: four rows cost 38
    // instructions as scalar code, about 20 here with the loop).
    const __m128d x0 = _mm_set1_pd(x.x()), x1 = _mm_set1_pd(x.y());
    __m128d lo = _mm_set1_pd(kInf), hi = lo;
    for (std::size_t i = 0; i < n; i += kLanes) {
      const __m128d s_lo = _mm_sub_pd(_mm_loadu_pd(b + i), _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(a0 + i), x0),
                                                                      _mm_mul_pd(_mm_loadu_pd(a1 + i), x1)));
      const __m128d s_hi = _mm_sub_pd(_mm_loadu_pd(b + i + 2), _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(a0 + i + 2), x0),
                                                                          _mm_mul_pd(_mm_loadu_pd(a1 + i + 2), x1)));
      lo = _mm_min_pd(s_lo, lo);
      hi = _mm_min_pd(s_hi, hi);
    }
    const __m128d m = _mm_min_pd(lo, hi);
    return std::min(_mm_cvtsd_f64(m), _mm_cvtsd_f64(_mm_unpackhi_pd(m, m)));
#else
    double m[kLanes] = {kInf, kInf, kInf, kInf};
    for (std::size_t i = 0; i < n; i += kLanes)
      for (std::size_t k = 0; k < kLanes; ++k) m[k] = std::min(m[k], b[i + k] - (a0[i + k] * x.x() + a1[i + k] * x.y()));
    return std::min(std::min(m[0], m[1]), std::min(m[2], m[3]));
#endif
  }
  /// Calls visit(i, sᵢ(x)) for each row i, in order, whose slack is not
  /// greater than `reach` (a NaN slack is visited, as in the scalar test
  /// !(s > reach)). The slacks are the same expression as slack(i, x), four
  /// rows at a time: a robot near the border has one or two such rows among
  /// many, and a scalar pass costs about ten instructions per row.
  template <class Visit>
  void for_each_within(const Vector2& x, double reach, Visit&& visit) const {
    const std::size_t n = block_->padded;
    const double* a0 = columns();
    const double* a1 = a0 + n;
    const double* b = a1 + n;
    const std::size_t real = static_cast<std::size_t>(block_->size);
#if defined(__SSE2__)
    const __m128d x0 = _mm_set1_pd(x.x()), x1 = _mm_set1_pd(x.y()), r = _mm_set1_pd(reach);
    alignas(16) double s[kLanes];
    for (std::size_t i = 0; i < n; i += kLanes) {
      const __m128d s_lo = _mm_sub_pd(_mm_loadu_pd(b + i), _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(a0 + i), x0),
                                                                      _mm_mul_pd(_mm_loadu_pd(a1 + i), x1)));
      const __m128d s_hi = _mm_sub_pd(_mm_loadu_pd(b + i + 2), _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(a0 + i + 2), x0),
                                                                          _mm_mul_pd(_mm_loadu_pd(a1 + i + 2), x1)));
      int mask = _mm_movemask_pd(_mm_cmpngt_pd(s_lo, r)) | (_mm_movemask_pd(_mm_cmpngt_pd(s_hi, r)) << 2);
      if (mask == 0) continue;
      _mm_store_pd(s, s_lo);
      _mm_store_pd(s + 2, s_hi);
      for (std::size_t k = 0; mask != 0; ++k, mask >>= 1)
        if ((mask & 1) != 0 && i + k < real) visit(static_cast<int>(i + k), s[k]);
    }
#else
    for (std::size_t i = 0; i < real; ++i) {
      const double s = b[i] - (a0[i] * x.x() + a1[i] * x.y());
      if (!(s > reach)) visit(static_cast<int>(i), s);
    }
    (void)n;
#endif
  }
  /// maxᵢ aᵢ·x − bᵢ, the largest violation; −∞ without rows.
  double violation(const Vector2& x) const { return -least_slack(x); }

  void swap(PlanarRows& other) noexcept { std::swap(block_, other.block_); }

 private:
  static constexpr std::size_t kLanes = 4;  // least_slack() keeps four minima
  // The start of a block; a₀, then a₁, then b follow it, each `padded`
  // long (a multiple of kLanes), in room for 3·capacity doubles. 16 bytes,
  // so that the columns after it are as aligned as the block.
  struct Header {
    std::uint32_t padded = 0;
    std::int32_t size = 0;  // the real rows
    std::uint32_t capacity = 0;
    std::uint32_t unused = 0;
  };
  static_assert(sizeof(Header) == 16);
  // The block of every PlanarRows that has never held a row. Never written:
  // assign() and a copy move to a block of their own before writing any
  // count, and write none while they have no rows to hold.
  static Header* no_rows() {
    static constinit Header none{};
    return &none;
  }
  const double* columns() const { return reinterpret_cast<const double*>(block_ + 1); }
  double* columns() { return reinterpret_cast<double*>(block_ + 1); }
  // A block with room for `capacity` padded rows, its counts zero.
  static Header* allocate(std::uint32_t capacity);
  void release() noexcept;

  Header* block_ = no_rows();
};

}  // namespace viabot
