#pragma once
// A double as printf's "%.17g" prints it in the "C" locale (private to the
// io layer): the value's 17 significant digits, correctly rounded (ties to
// even, on the exact binary value), in fixed form when the decimal exponent
// X of the rounded value has −4 ≤ X < 17 and in exponent form (d.ddde±XX)
// otherwise, trailing zeros of the fraction removed, and with them the
// point. trajectory.csv writes every number so (DESIGN.md: 17 significant
// digits), which makes it read back bit for bit.
//
// Why not std::to_chars(…, chars_format::general, 17) alone: it took 770
// instructions a number, most of a trajectory row. Here, for the values a
// run writes, 1e-39 ≤ |x| < 1e17, the digits come from one exact integer
// product: |x| = m·2^e, so |x|·10^k = m·5^k·2^(e+k), k = 16 − X ∈ [0, 55],
// with m < 2^53 and 5^k < 2^128, a product of at most 181 bits in three
// words, shifted right with the rounding decided on the bits shifted out;
// nothing is approximated. Other values (0 aside) are left to std::to_chars,
// which the tests take as the reference for every path.
#include <cstddef>

namespace viabot::output_format {

/// Room enough for any result: sign, 17 digits, point, "e-308", and more.
inline constexpr std::size_t kSeventeenDigitsBuffer = 32;

/// Writes `value` at `out` (at least kSeventeenDigitsBuffer bytes), returns
/// the end. Precondition: finite.
char* write_seventeen_digits(char* out, double value);

}  // namespace viabot::output_format
