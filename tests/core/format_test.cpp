// format_value() is printf's "%.6g" without the locale; format_exact() reads
// back as the value it was given, and is format_value() whenever that does.
// Both are checked against the C library on random doubles of every
// exponent, and on the values a limit check refuses next to its limit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

#include "support/test_seed.hpp"
#include "viabot/core/format.hpp"

namespace viabot {
namespace {

std::string printf_6g(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

void expect_formats(double v) {
  const std::string shown = format_value(v), exact = format_exact(v);
  ASSERT_EQ(shown, printf_6g(v)) << std::hexfloat << v;
  if (std::isnan(v)) {
    ASSERT_EQ(exact, shown);
    return;
  }
  const double back = std::strtod(exact.c_str(), nullptr);
  ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(v))
      << std::hexfloat << v << " was written " << exact;
  if (std::strtod(shown.c_str(), nullptr) == v) {
    ASSERT_EQ(exact, shown) << std::hexfloat << v;
  }
}

TEST(Format, ValuesNextToALimitAreNotWrittenAsTheLimit) {
  constexpr double kLimit = 1e6;
  const double above = std::nextafter(kLimit, 2 * kLimit);
  EXPECT_EQ(format_value(above), "1e+06");  // short: it reads as the limit
  EXPECT_EQ(format_exact(above), "1000000.0000000001");
  EXPECT_EQ(format_exact(1000000.5), "1000000.5");
  EXPECT_EQ(format_exact(-1000002.0), "-1000002");
  EXPECT_EQ(format_exact(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_exact(kLimit), "1e+06");
  EXPECT_EQ(format_exact(0.01), "0.01");
  EXPECT_EQ(format_exact(-0.0), "-0");
  EXPECT_EQ(format_exact(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_exact(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(format_exact(std::numeric_limits<double>::quiet_NaN()), "nan");
  for (double v : {kLimit, above, 1000000.5, 0.1 + 0.2, 5e-324, std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::min(), -0.0, 0.0}) {
    expect_formats(v);
  }
}

TEST(Format, AgreesWithTheCLibraryOnRandomDoubles) {
  std::mt19937_64 rng(test_support::test_seed(20261222));
  for (int i = 0; i < 200000; ++i) {
    // Every bit pattern but NaNs' payloads: all exponents, subnormals too.
    double v = std::bit_cast<double>(rng());
    if (std::isnan(v)) v = std::numeric_limits<double>::quiet_NaN();
    expect_formats(v);
    // Short decimals, as users write them, and their neighbours.
    const double decimal = static_cast<double>(static_cast<std::int64_t>(rng() % 2000001) - 1000000) / 1000.0;
    expect_formats(decimal);
    expect_formats(std::nextafter(decimal, 1e9));
  }
}

}  // namespace
}  // namespace viabot
