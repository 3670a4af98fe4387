#pragma once
// sin θ and cos θ of a robot's heading, computed once per control step.
//
// One step of an arc robot needs the sine and cosine of the same heading θ
// in places that share nothing else: the velocity profile (forward terms,
// Eq. (17)), the sampled-data command (v* = p·(cos θ, sin θ)) and the
// held-input motion (Eq. (11)).
//
// heading_sincos(θ) = reduced_sincos(θ), remembered per thread:
//   - reduced_sincos is a pure function of θ's bits. For |θ| ≤ kReducedRange
//     (every wrapped heading, (−π, π], lies inside) it reduces θ by the
//     nearest multiple k·π/2, with π/2 in three parts (Cody and Waite; the
//     first two have 33 bits, so k·part is exact and the first subtraction
//     is too), keeps the rounding error of the reduced angle r as a second
//     word r_lo, and sums the Taylor series of sin and cos on |r| ≤ π/4 to
//     r¹⁷ and r¹⁶ (the first term left out is below 0.02 ulp), r_lo entering
//     as its first-order term. Within 0.8 ulp of the exact values (the tests
//     measure it against long double over 10⁶ angles); odd and even to the
//     bit; sin 0 = 0 and cos 0 = 1 exactly. Beyond the range (and for NaN),
//     std::sin and std::cos. About 70 instructions against libm's 125, a
//     tenth of an interior step.
//   - the memo keeps the last angle each thread asked for, compared bit for
//     bit (so −0 and +0, whose sines differ in sign, and NaN are never
//     confused), with its results. Since the values depend on θ alone, every
//     result is bit-identical with or without the memo;
//   - the memo is thread_local: threads stepping different robots never
//     share an entry, and the fleet's output stays independent of threads;
//   - an object that asks for one robot's heading at every step, between
//     which the thread serves every other robot, keeps a SinCosMemo of its
//     own: a robot driving straight keeps its heading's bits.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace viabot {

struct SinCos {
  double sin;
  double cos;
};

/// |θ| up to which reduced_sincos() uses its own reduction (k ≤ 3).
inline constexpr double kReducedRange = 4.0;

inline SinCos reduced_sincos(double theta) {
  if (!(std::abs(theta) <= kReducedRange)) return {std::sin(theta), std::cos(theta)};
  if (theta == 0.0) return {theta, 1.0};  // keeps the sign of −0, which r2 + tail would lose
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  // π/2 = kHalfPi1 + kHalfPi2 + kHalfPi3 + O(2⁻¹²⁰).
  constexpr double kHalfPi1 = 0x1.921fb54400000p+0;
  constexpr double kHalfPi2 = 0x1.0b4611a600000p-34;
  constexpr double kHalfPi3 = 0x1.3198a2e037073p-69;
  // k = round-to-nearest(θ·2/π), by the 1.5·2⁵² shift (|θ·2/π| < 2⁵¹).
  constexpr double kShift = 0x1.8p52;
  const double k = (theta * kTwoOverPi + kShift) - kShift;
  const double r1 = theta - k * kHalfPi1;  // exact (|k| ≤ 3, 33-bit part)
  const double w = k * kHalfPi2;           // exact
  const double r2 = r1 - w;
  const double tail = ((r1 - r2) - w) - k * kHalfPi3;  // r2's rounding error, then the third part
  const double r = r2 + tail;
  const double r_lo = (r2 - r) + tail;  // r + r_lo = θ − k·π/2 to ~2⁻¹⁰⁵·|r|
  // Taylor coefficients (−1)ʲ/(2j+1)! and (−1)ʲ/(2j)!, j ≥ 2, in z = r², by
  // Estrin's scheme: pairs of terms side by side, joined by z² and z⁴, so the
  // chain of dependent operations is three levels deep instead of Horner's
  // six (the step waits on this value). The tails are multiplied by z²·r
  // below, so their rounding reaches the result at far under an ulp.
  const double z = r * r;
  const double z2 = z * z;
  const double z4 = z2 * z2;
  constexpr double kS2 = 1.0 / 120.0, kS3 = -1.0 / 5040.0, kS4 = 1.0 / 362880.0, kS5 = -1.0 / 39916800.0,
                   kS6 = 1.0 / 6227020800.0, kS7 = -1.0 / 1307674368000.0, kS8 = 1.0 / 355687428096000.0;
  constexpr double kC2 = 1.0 / 24.0, kC3 = -1.0 / 720.0, kC4 = 1.0 / 40320.0, kC5 = -1.0 / 3628800.0,
                   kC6 = 1.0 / 479001600.0, kC7 = -1.0 / 87178291200.0, kC8 = 1.0 / 20922789888000.0;
  const double sine_tail = ((kS2 + z * kS3) + z2 * (kS4 + z * kS5)) + z4 * ((kS6 + z * kS7) + z2 * kS8);
  const double cosine_tail = ((kC2 + z * kC3) + z2 * (kC4 + z * kC5)) + z4 * ((kC6 + z * kC7) + z2 * kC8);
  // sin(r + r_lo) ≈ r + (r³(−1/6 + z·…) + r_lo·(1 − z/2)); the small part is
  // summed before it meets r, so only the last addition rounds at r's size.
  const double s = r + (r * z * (-1.0 / 6.0 + z * sine_tail) + r_lo * (1.0 - 0.5 * z));
  // cos(r + r_lo) ≈ 1 − z/2 + z²·(…) − r·r_lo, with 1 − z/2 split into
  // hi = fl(1 − z/2) and its exact remainder, so that the tail is not lost.
  const double half_z = 0.5 * z;
  const double hi = 1.0 - half_z;
  const double c = hi + (((1.0 - hi) - half_z) + (z2 * cosine_tail - r * r_lo));
  switch (static_cast<int>(k) & 3) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

/// reduced_sincos() of the last angle asked for, compared bit for bit (so
/// that −0 and +0, whose sines differ in sign, and NaN are never confused).
/// Results are reduced_sincos()'s bits whether the memo hits or not.
class SinCosMemo {
 public:
  SinCos operator()(double theta) {
    const auto bits = std::bit_cast<std::uint64_t>(theta);
    if (bits != bits_) {
      bits_ = bits;
      value_ = reduced_sincos(theta);
    }
    return value_;
  }
  /// Takes `other`'s entry (always a correct one).
  void adopt(const SinCosMemo& other) {
    bits_ = other.bits_;
    value_ = other.value_;
  }

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  // Starts on a NaN, whose sine and cosine are NaN: a correct entry.
  std::uint64_t bits_ = std::bit_cast<std::uint64_t>(kNaN);
  SinCos value_{kNaN, kNaN};
};

namespace detail {
inline SinCosMemo& thread_heading_memo() {
  constinit thread_local SinCosMemo memo;
  return memo;
}
}  // namespace detail

inline SinCos heading_sincos(double theta) { return detail::thread_heading_memo()(theta); }

/// heading_sincos(θ) looked up in `own` (one robot's memo), whose entry is
/// then left in the thread's memo too: the heading_sincos(θ) calls that
/// follow, in code that has no memo of its own (a model's motion), find it.
inline SinCos heading_sincos_through(SinCosMemo& own, double theta) {
  const SinCos value = own(theta);
  detail::thread_heading_memo().adopt(own);
  return value;
}

}  // namespace viabot
