// sets.json's records are written as text directly (append_json), not as a
// JSON tree: they must be the tree's dump() to the byte, whatever the names
// and numbers hold.
#include "output_format.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "support/test_seed.hpp"
#include "support/uniform_draws.hpp"

namespace viabot {
namespace {

double random_double(std::mt19937_64& rng) {
  switch (rng() % 6) {
    case 0: {  // any finite bit pattern: subnormals, huge, tiny
      for (;;) {
        const double x = std::bit_cast<double>(rng());
        if (std::isfinite(x)) return x;
      }
    }
    case 1:
      return test_support::uniform_from(rng, -1000.0, 1000.0);
    case 2: {  // coordinates of a big fleet, and times
      const double mantissa = test_support::uniform_from(rng, -1.0, 1.0);
      return std::ldexp(mantissa, static_cast<int>(rng() % 40) - 10);
    }
    case 3: {  // integral values, which dump() writes with ".0", and ±0
      const auto whole = static_cast<double>(static_cast<std::int64_t>(rng() % 2000001) - 1000000);
      const double zero_or_one = rng() % 4 == 0 ? 0.0 : 1.0;
      const double sign = rng() % 2 == 0 ? -1.0 : 1.0;
      return whole * zero_or_one * sign;
    }
    case 4: {  // around the switches between fixed and exponent forms
      const double power = std::pow(10.0, static_cast<double>(static_cast<int>(rng() % 40) - 20));
      return power * test_support::uniform_from(rng, 0.9, 1.1);
    }
    default: {
      constexpr double kEdges[] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                                   std::numeric_limits<double>::denorm_min(), 1e15, 1e16, 1e-4, 1e-5, 0.1,
                                   -0.0, 5e-324, 123456789012345678.0};
      return kEdges[rng() % std::size(kEdges)];
    }
  }
}

// Plain printable ASCII most of the time (the fast path), else anything a
// name may hold: quotes, backslashes, control characters, commas, UTF-8.
std::string random_name(std::mt19937_64& rng) {
  static const std::string kPieces[] = {"a", "Z", "7", " ", "_", ",", "\"", "\\", "/", "\n", "\t", "\x01",
                                        "\x1f", "\x7f", "\xc3\xa9", "\xe2\x82\xac", "\xf0\x9f\xa4\x96", "{", "}"};
  std::string s;
  const bool plain = rng() % 2 == 0;
  const auto length = 1 + rng() % 12;
  for (std::uint64_t i = 0; i < length; ++i) s += plain ? kPieces[rng() % 5] : kPieces[rng() % std::size(kPieces)];
  return s;
}

SetSnapshot random_snapshot(std::mt19937_64& rng) {
  SetSnapshot s;
  s.t = random_double(rng);
  s.robot = random_name(rng);
  s.behavior = random_name(rng);
  s.role = rng() % 2 == 0 ? SetRole::kSoft : SetRole::kHard;
  s.unbounded = rng() % 2 == 0;
  const auto count = rng() % 9;
  for (std::uint64_t i = 0; i < count; ++i) s.vertices.push_back(Vector2{random_double(rng), random_double(rng)});
  s.clip = {random_double(rng), random_double(rng), random_double(rng), random_double(rng)};
  return s;
}

TEST(OutputFormat, SetRecordsAreTheTreesDumpToTheByte) {
  std::mt19937_64 rng(viabot::test_support::test_seed(2026));
  for (int i = 0; i < 20000; ++i) {
    const SetSnapshot s = random_snapshot(rng);
    ASSERT_TRUE(output_format::is_finite(s));
    std::string text = "prefix";
    output_format::append_json(text, s);
    ASSERT_EQ(text, "prefix" + output_format::to_json(s).dump()) << "case " << i;
  }
}

TEST(OutputFormat, ANameThatIsNotUtf8IsRefusedAsTheTreeRefusesIt) {
  SetSnapshot s;
  s.robot = "r\xff";
  std::string text;
  EXPECT_THROW(output_format::to_json(s).dump(), nlohmann::json::type_error);
  EXPECT_THROW(output_format::append_json(text, s), nlohmann::json::type_error);
}

TEST(OutputFormat, IsFiniteFindsEveryNonFiniteNumber) {
  SetSnapshot s;
  s.vertices = {{0.0, 1.0}, {2.0, 3.0}};
  s.clip = {0.0, 0.0, 1.0, 1.0};
  EXPECT_TRUE(output_format::is_finite(s));
  for (int field = 0; field < 9; ++field) {
    for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
      SetSnapshot b = s;
      double* slots[] = {&b.t, &b.vertices[0].x(), &b.vertices[0].y(), &b.vertices[1].x(), &b.vertices[1].y(),
                         &b.clip.x_min, &b.clip.y_min, &b.clip.x_max, &b.clip.y_max};
      *slots[field] = bad;
      EXPECT_FALSE(output_format::is_finite(b)) << "field " << field;
      EXPECT_ANY_THROW(output_format::check_finite(b, "sets.json: set 0")) << "field " << field;
    }
  }
}

}  // namespace
}  // namespace viabot
