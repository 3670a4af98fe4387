// wrap_angle() shortcuts the angles one turn out of (−π, π]; it must give
// what std::remainder gives, to the bit, for every input.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "support/test_seed.hpp"
#include "support/uniform_draws.hpp"
#include "viabot/core/numeric.hpp"

namespace viabot {
namespace {

double reference(double a) {
  constexpr double kPi = std::numbers::pi;
  double r = std::remainder(a, 2.0 * kPi);
  if (r <= -kPi) r += 2.0 * kPi;
  return r;
}

void expect_same(double a) {
  const double got = wrap_angle(a), want = reference(a);
  ASSERT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want))
      << std::hexfloat << "a = " << a << ": got " << got << ", want " << want;
  ASSERT_GT(got, -std::numbers::pi);
  ASSERT_LE(got, std::numbers::pi);
}

TEST(WrapAngle, MatchesRemainderToTheBitAtTheBreakpoints) {
  constexpr double kPi = std::numbers::pi;
  std::vector<double> edges;
  for (int k = -9; k <= 9; ++k) edges.push_back(k * kPi);
  edges.push_back(4.0 * kPi);
  edges.push_back(-4.0 * kPi);
  edges.push_back(2.0 * kPi + kPi);
  for (const double e : edges) {
    double a = e, b = e;
    for (int s = 0; s < 8; ++s) {
      expect_same(a);
      expect_same(b);
      a = std::nextafter(a, std::numeric_limits<double>::infinity());
      b = std::nextafter(b, -std::numeric_limits<double>::infinity());
    }
  }
  expect_same(0.0);
  expect_same(-0.0);
  expect_same(1e300);
  expect_same(-1e300);
}

TEST(WrapAngle, MatchesRemainderToTheBitOnRandomAngles) {
  std::mt19937_64 rng(viabot::test_support::test_seed(20261217));
  for (int i = 0; i < 1000000; ++i) {
    expect_same(i % 8 == 0 ? test_support::uniform_from(rng, -1e6, 1e6)
                           : test_support::uniform_from(rng, -5.0 * std::numbers::pi, 5.0 * std::numbers::pi));
  }
}

}  // namespace
}  // namespace viabot
