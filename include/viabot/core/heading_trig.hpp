#pragma once
// sin θ and cos θ of a robot's heading, computed once per control step.
//
// One step of an arc robot needs the sine and cosine of the same heading θ
// in places that share nothing else: the velocity profile (forward terms,
// Eq. (17)), the sampled-data command (v* = p·(cos θ, sin θ)), the at-rest
// check and the held-input motion (Eq. (11)). Each is a libm call of about
// 150 instructions, a third of an interior step. heading_sincos() keeps the
// last angle each thread asked for, with its results:
//   - the values are exactly std::sin(θ) and std::cos(θ) (they are stored,
//     not approximated), so every result is bit-identical with or without
//     the memo;
//   - the angle is compared bit for bit, so −0 and +0 (whose sines differ
//     in sign) and NaN are never confused;
//   - the memo is thread_local: threads stepping different robots never
//     share an entry, and the fleet's output stays independent of threads.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace viabot {

struct SinCos {
  double sin;
  double cos;
};

inline SinCos heading_sincos(double theta) {
  struct Memo {
    std::uint64_t bits;
    SinCos value;
  };
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  // Starts on a NaN, whose sine and cosine are NaN: a correct entry.
  constinit thread_local Memo memo{std::bit_cast<std::uint64_t>(kNaN), {kNaN, kNaN}};
  const auto bits = std::bit_cast<std::uint64_t>(theta);
  if (bits != memo.bits) {
    memo.bits = bits;
    memo.value = {std::sin(theta), std::cos(theta)};
  }
  return memo.value;
}

}  // namespace viabot
