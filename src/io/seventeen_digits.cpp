#include "seventeen_digits.hpp"

#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>

namespace viabot::output_format {
namespace {

__extension__ typedef unsigned __int128 Wide;  // GCC and Clang; -Wpedantic knows no 128-bit type

constexpr std::uint64_t kTen16 = 10'000'000'000'000'000ull;
constexpr std::uint64_t kTen17 = 100'000'000'000'000'000ull;
// The decimal exponents X the exact product covers: k = 16 − X ∈ [0, 55],
// the largest power of 5 below 2^128 being 5^55.
constexpr int kLowestExponent = 16 - 55;
constexpr int kHighestExponent = 16;

constexpr std::array<Wide, 56> kPowersOfFive = [] {
  std::array<Wide, 56> p{};
  p[0] = 1;
  for (std::size_t k = 1; k < p.size(); ++k) p[k] = p[k - 1] * 5;
  return p;
}();

// A 192-bit unsigned integer, least significant word first: m·5^k < 2^181.
struct Wide3 {
  std::uint64_t word[3];
  // The 64 bits from bit `from` on (bits past the top read as 0).
  std::uint64_t bits_from(int from) const {
    const auto limb = static_cast<std::size_t>(from / 64);
    const int offset = from % 64;
    const std::uint64_t low = limb < 3 ? word[limb] : 0;
    const std::uint64_t high = limb + 1 < 3 ? word[limb + 1] : 0;
    return offset == 0 ? low : (low >> offset) | (high << (64 - offset));
  }
  bool bit(int i) const { return ((word[i / 64] >> (i % 64)) & 1) != 0; }
  // Whether any of the bits below bit n is set.
  bool any_below(int n) const {
    for (int limb = 0; limb < 3 && n > 0; ++limb, n -= 64) {
      const std::uint64_t mask = n >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
      if ((word[limb] & mask) != 0) return true;
    }
    return false;
  }
};

Wide3 multiply(std::uint64_t m, Wide five_k) {
  const Wide low = static_cast<Wide>(m) * static_cast<std::uint64_t>(five_k);
  const Wide high = static_cast<Wide>(m) * static_cast<std::uint64_t>(five_k >> 64);
  const Wide middle = (low >> 64) + static_cast<std::uint64_t>(high);
  return {{static_cast<std::uint64_t>(low), static_cast<std::uint64_t>(middle),
           static_cast<std::uint64_t>(middle >> 64) + static_cast<std::uint64_t>(high >> 64)}};
}

// m·2^e·10^(16−X) = m·5^k·2^(e+k), k = 16 − X: its integer part, and where
// the bits below it lie against one half (−1 below, 0 exactly, +1 above).
// False when the integer part would not fit in 64 bits (X too low).
bool scale(std::uint64_t m, int e, int x, std::uint64_t& whole, int& against_half) {
  const int k = 16 - x;
  const Wide3 product = multiply(m, kPowersOfFive[static_cast<std::size_t>(k)]);
  const int shift = e + k;
  if (shift >= 0) {  // an integer (|value| ≥ 2^53, so k ≤ 1 and the product < 2^56)
    if (product.word[1] != 0 || product.word[2] != 0 || shift >= 8) return false;
    whole = product.word[0] << shift;
    against_half = -1;
    return true;
  }
  const int down = -shift;
  if (down >= 192) {
    whole = 0;
    against_half = -1;
    return true;
  }
  // Any bit from down + 64 on: the integer part has more than 64 bits.
  const bool too_wide = (down + 64 < 192 && product.bits_from(down + 64) != 0) ||
                        (down + 128 < 192 && product.bits_from(down + 128) != 0);
  if (too_wide) return false;
  whole = product.bits_from(down);
  against_half = !product.bit(down - 1) ? -1 : (product.any_below(down - 1) ? 1 : 0);
  return true;
}

constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// The 8 digits of v < 10^8, two at a time, in straight-line 32-bit code.
void write_eight(char* d, std::uint32_t v) {
  const std::uint32_t high = v / 10000, low = v % 10000;
  std::memcpy(d, kPairs + 2 * (high / 100), 2);
  std::memcpy(d + 2, kPairs + 2 * (high % 100), 2);
  std::memcpy(d + 4, kPairs + 2 * (low / 100), 2);
  std::memcpy(d + 6, kPairs + 2 * (low % 100), 2);
}

// The 17 digits of v, 10^16 ≤ v < 10^17: one, then two times eight.
void write_digits(char* d, std::uint64_t v) {
  const std::uint64_t head = v / 10'000'000'000'000'000ull;  // 1
  const std::uint64_t tail = v % 10'000'000'000'000'000ull;  // 16 digits
  d[0] = static_cast<char>('0' + head);
  write_eight(d + 1, static_cast<std::uint32_t>(tail / 100'000'000));
  write_eight(d + 9, static_cast<std::uint32_t>(tail % 100'000'000));
}

// The 17 digits of |value| = m·2^e, correctly rounded, and their decimal
// exponent X (value ≈ 0.d₁…d₁₇ · 10^(X+1)). False outside the covered
// exponents, which std::to_chars then handles.
bool seventeen_digits(std::uint64_t m, int e, std::uint64_t& digits, int& x) {
  // 2^b ≤ |value| < 2^(b+1); floor(b·log10 2) is X or X − 1, and the loop
  // below settles it exactly by where the scaled value falls.
  const int b = 63 - std::countl_zero(m) + e;
  x = (b * 78913) >> 18;  // floor(b·log10 2) for |b| < 2^11 (b·78913 keeps its sign under >>)
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (x < kLowestExponent || x > kHighestExponent) return false;
    std::uint64_t whole = 0;
    int against_half = 0;
    if (!scale(m, e, x, whole, against_half)) return false;
    if (whole < kTen16) {
      --x;
      continue;
    }
    if (whole >= kTen17) {
      ++x;
      continue;
    }
    digits = whole + (against_half > 0 || (against_half == 0 && (whole & 1) != 0) ? 1 : 0);
    if (digits == kTen17) {  // rounded up to the next power of ten
      digits = kTen16;
      ++x;
    }
    return true;
  }
  return false;
}

char* write_exponent(char* out, int x) {
  *out++ = 'e';
  *out++ = x < 0 ? '-' : '+';
  const int a = x < 0 ? -x : x;
  if (a >= 100) *out++ = static_cast<char>('0' + a / 100);
  *out++ = static_cast<char>('0' + a / 10 % 10);
  *out++ = static_cast<char>('0' + a % 10);
  return out;
}

}  // namespace

char* write_seventeen_digits(char* out, double value) {
  const auto bits = std::bit_cast<std::uint64_t>(value);
  const bool negative = (bits >> 63) != 0;
  const auto biased = static_cast<int>((bits >> 52) & 0x7ff);
  const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
  if (biased == 0 && fraction == 0) {  // ±0
    if (negative) *out++ = '-';
    *out++ = '0';
    return out;
  }
  const std::uint64_t m = biased == 0 ? fraction : fraction | (std::uint64_t{1} << 52);
  const int e = biased == 0 ? -1074 : biased - 1075;
  std::uint64_t digits = 0;
  int x = 0;
  if (!seventeen_digits(m, e, digits, x)) {
    return std::to_chars(out, out + kSeventeenDigitsBuffer, value, std::chars_format::general, 17).ptr;
  }
  char d[17];
  write_digits(d, digits);
  int last = 16;  // the last digit kept: trailing zeros go
  while (last > 0 && d[last] == '0') --last;
  if (negative) *out++ = '-';
  if (x < -4) {  // exponent form (x ≥ 17 is not covered here)
    *out++ = d[0];
    if (last > 0) {
      *out++ = '.';
      std::memcpy(out, d + 1, static_cast<std::size_t>(last));
      out += last;
    }
    return write_exponent(out, x);
  }
  if (x < 0) {  // 0.000ddd
    *out++ = '0';
    *out++ = '.';
    for (int i = 0; i < -x - 1; ++i) *out++ = '0';
    std::memcpy(out, d, static_cast<std::size_t>(last + 1));
    return out + last + 1;
  }
  std::memcpy(out, d, static_cast<std::size_t>(x + 1));  // the integer part
  out += x + 1;
  if (last > x) {
    *out++ = '.';
    std::memcpy(out, d + x + 1, static_cast<std::size_t>(last - x));
    out += last - x;
  }
  return out;
}

}  // namespace viabot::output_format
