// write_seventeen_digits() against std::to_chars(general, 17), the
// independent reference: the same text for every kind of double, on its own
// path (the exact product) and on the fallback.
#include "seventeen_digits.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "support/test_seed.hpp"
#include "support/uniform_draws.hpp"

namespace viabot {
namespace {

std::string reference(double x) {
  char buf[64];
  return {buf, std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17).ptr};
}

std::string ours(double x) {
  char buf[output_format::kSeventeenDigitsBuffer];
  return {buf, output_format::write_seventeen_digits(buf, x)};
}

void expect_same(double x) {
  ASSERT_EQ(ours(x), reference(x)) << std::hexfloat << x;
  ASSERT_EQ(ours(-x), reference(-x)) << std::hexfloat << -x;
}

TEST(SeventeenDigits, AnyFiniteBitPattern) {
  std::mt19937_64 rng(viabot::test_support::test_seed(17));
  for (int i = 0; i < 1'000'000; ++i) {
    const double x = std::bit_cast<double>(rng());
    if (std::isfinite(x)) expect_same(x);
  }
}

// What a run writes: times, coordinates, headings and inputs (a resting
// robot's v and w are often 1e-16 or less), over the whole range the exact
// product covers (1e-39 … 1e17) and beyond both ends.
TEST(SeventeenDigits, EveryScaleOfTheCoveredRange) {
  std::mt19937_64 rng(viabot::test_support::test_seed(18));
  for (int i = 0; i < 1'000'000; ++i) {
    const int exponent = static_cast<int>(rng() % 64) - 45;  // 1e-45 … 1e18
    expect_same(test_support::uniform_from(rng, 1.0, 10.0) * std::pow(10.0, exponent));
  }
  for (int i = 0; i < 200'000; ++i) expect_same(test_support::uniform_from(rng, -1000.0, 1000.0));
}

// m·2^−j with m odd has an exact decimal expansion ending in 5; with j = 2 and
// m ≥ 2^52 it is 18 digits long, so the 17th is a tie, broken to even.
TEST(SeventeenDigits, TiesRoundToEven) {
  std::mt19937_64 rng(viabot::test_support::test_seed(19));
  for (int j = 1; j <= 8; ++j) {
    for (int i = 0; i < 20'000; ++i) {
      const std::uint64_t m = (std::uint64_t{1} << 52) | (rng() & ((std::uint64_t{1} << 52) - 1)) | 1;
      expect_same(std::ldexp(static_cast<double>(m), -j));
    }
  }
  expect_same(1000000000000000.25);  // …0.2 (the even neighbour)
  expect_same(1000000000000000.75);  // …0.8
}

// The switches of form and of exponent: around every power of ten, the
// neighbouring doubles, and values whose rounding carries into the next
// power (…99999|5).
TEST(SeventeenDigits, AroundPowersOfTen) {
  for (int k = -330; k <= 310; ++k) {
    double x = std::pow(10.0, k);
    if (!std::isfinite(x) || x == 0) continue;
    for (int step = 0; step < 40; ++step) x = std::nextafter(x, 0.0);
    for (int step = 0; step < 80; ++step) {
      expect_same(x);
      x = std::nextafter(x, std::numeric_limits<double>::infinity());
    }
  }
}

TEST(SeventeenDigits, IntegersZerosAndExtremes) {
  for (double x : {0.0, 1.0, 2.0, 10.0, 0.5, 0.25, 0.1, 1e-4, 1e-5, 123456789.0, 9007199254740992.0,
                   9007199254740993.0, 1e16, 1e17, 99999999999999999.0, 12345678901234567890.0,
                   std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::epsilon()}) {
    expect_same(x);
  }
  EXPECT_EQ(ours(0.0), "0");
  EXPECT_EQ(ours(-0.0), "-0");
  EXPECT_EQ(ours(0.1), "0.10000000000000001");
  EXPECT_EQ(ours(1e-5), "1.0000000000000001e-05");
  std::mt19937_64 rng(viabot::test_support::test_seed(20));
  for (int i = 0; i < 200'000; ++i) expect_same(static_cast<double>(static_cast<std::int64_t>(rng() >> (rng() % 64))));
}

}  // namespace
}  // namespace viabot
