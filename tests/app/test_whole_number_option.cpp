// What a whole-number command-line option takes (apps/whole_number_option):
// the notations a user writes, each case's answer, and random whole numbers
// written every way the parser accepts, against the value they were made
// from.
#include "whole_number_option.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "support/test_seed.hpp"

namespace viabot::cli {
namespace {

using P = WholeNumberParse;

struct Case {
  const char* text;
  P expected;
  std::int64_t value = 0;
};

TEST(WholeNumberOption, ReadsEveryNotationOfAWholeNumberAndNothingElse) {
  const std::vector<Case> cases = {
      {"0", P::kWhole, 0},
      {"-0", P::kWhole, 0},
      {"+7", P::kWhole, 7},
      {"50000000", P::kWhole, 50000000},
      {"5e7", P::kWhole, 50000000},  // the help texts' notation
      {"5E7", P::kWhole, 50000000},
      {"2.5e8", P::kWhole, 250000000},
      {"1.e3", P::kWhole, 1000},
      {".5e1", P::kWhole, 5},
      {"100e-2", P::kWhole, 1},
      {"1.000", P::kWhole, 1},
      {"000123", P::kWhole, 123},
      {"0e999999999", P::kWhole, 0},
      {"0.0e-5", P::kWhole, 0},
      {"-2.5e1", P::kWhole, -25},
      {"9223372036854775807", P::kWhole, std::numeric_limits<std::int64_t>::max()},
      {"-9223372036854775808", P::kWhole, std::numeric_limits<std::int64_t>::min()},
      {"9.223372036854775807e18", P::kWhole, std::numeric_limits<std::int64_t>::max()},
      {"1.5", P::kNotWhole},
      {"1e-3", P::kNotWhole},
      {"15e-1", P::kNotWhole},
      // A double would round this to 1000; its decimal value is not whole.
      {"1.0000000000000000000001e3", P::kNotWhole},
      {"1e-999999999", P::kNotWhole},
      {"9223372036854775808", P::kBeyondInt64},
      {"-9223372036854775809", P::kBeyondInt64},
      {"1e19", P::kBeyondInt64},
      {"1e999999999", P::kBeyondInt64},
      {"", P::kNotANumber},
      {"lots", P::kNotANumber},
      {"e5", P::kNotANumber},
      {"1e", P::kNotANumber},
      {"1e+", P::kNotANumber},
      {".", P::kNotANumber},
      {"-", P::kNotANumber},
      {"1 ", P::kNotANumber},
      {" 1", P::kNotANumber},
      {"0x10", P::kNotANumber},
      {"1,000", P::kNotANumber},
      {"inf", P::kNotANumber},
      {"nan", P::kNotANumber},
      {"1e5.0", P::kNotANumber},
      {"--1", P::kNotANumber},
  };
  for (const Case& c : cases) {
    std::int64_t value = -12345;
    EXPECT_EQ(parse_whole_number(c.text, value), c.expected) << "'" << c.text << "'";
    if (c.expected == P::kWhole) {
      EXPECT_EQ(value, c.value) << "'" << c.text << "'";
    }
  }
}

// A whole number v written as its digits with the decimal point moved k
// places left and an exponent of k (and leading zeros, a sign, trailing
// fraction zeros) must read back as v; with a nonzero digit appended to the
// fraction it is not whole.
TEST(WholeNumberOption, RandomWholeNumbersInEveryNotationReadBack) {
  std::mt19937_64 rng(test_support::test_seed(20261221));
  for (int c = 0; c < 20000; ++c) {
    const auto v = static_cast<std::int64_t>(rng() >> (rng() % 64));
    const std::int64_t signed_v = rng() % 2 == 0 || v == 0 ? v : -v;
    const std::string digits = std::to_string(signed_v < 0 ? -signed_v : signed_v);
    const auto shift = static_cast<std::size_t>(rng() % (digits.size() + 3));
    std::string text = signed_v < 0 ? "-" : (rng() % 3 == 0 ? "+" : "");
    text += std::string(rng() % 3, '0');
    if (shift <= digits.size()) {
      text += digits.substr(0, digits.size() - shift) + "." + digits.substr(digits.size() - shift);
    } else {
      text += "0." + std::string(shift - digits.size(), '0') + digits;
    }
    text += std::string(rng() % 3, '0');
    if (shift != 0 || rng() % 2 == 0) text += (rng() % 2 == 0 ? "e" : "E") + std::to_string(shift);
    std::int64_t value = 0;
    ASSERT_EQ(parse_whole_number(text, value), P::kWhole) << "'" << text << "' from " << signed_v;
    ASSERT_EQ(value, signed_v) << "'" << text << "'";

    // The same with a nonzero digit appended to the mantissa, whose point is
    // always written: it lands past the exponent's reach.
    const std::size_t e = text.find_first_of("eE");
    const std::string mantissa = text.substr(0, e), exponent = e == std::string::npos ? "" : text.substr(e);
    const std::string fraction = mantissa + std::to_string(1 + rng() % 9) + exponent;
    EXPECT_EQ(parse_whole_number(fraction, value), P::kNotWhole) << "'" << fraction << "'";
  }
}

}  // namespace
}  // namespace viabot::cli
