// heading_sincos (core/heading_trig.hpp): reduced_sincos within 0.8 ulp of
// the exact values, odd and even to the bit, libm beyond its range; the
// memo returns the same bits, per thread.
#include "viabot/core/heading_trig.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

#include "support/test_seed.hpp"

namespace viabot {
namespace {

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// |v − exact| in units of the last place of exact (rounded to double).
double ulps(double v, long double exact) {
  const double e = static_cast<double>(exact);
  const double ulp = std::nextafter(std::abs(e), std::numeric_limits<double>::infinity()) - std::abs(e);
  return static_cast<double>(std::abs(static_cast<long double>(v) - exact) / ulp);
}

double uniform(std::mt19937_64& engine, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(engine() >> 11) * 0x1.0p-53);
}

TEST(HeadingSincos, WithinEightTenthsOfAnUlp) {
  if (std::numeric_limits<long double>::digits < 64) GTEST_SKIP() << "needs an extended long double reference";
  std::mt19937_64 engine(viabot::test_support::test_seed(31));
  double worst_sin = 0.0, worst_cos = 0.0;
  auto check = [&](double theta) {
    const SinCos h = reduced_sincos(theta);
    const long double t = theta;
    worst_sin = std::max(worst_sin, ulps(h.sin, std::sin(t)));
    worst_cos = std::max(worst_cos, ulps(h.cos, std::cos(t)));
  };
  for (int i = 0; i < 1000000; ++i) check(uniform(engine, -kReducedRange, kReducedRange));
  // Around every multiple of π/4 (the reduction's and the quadrants' edges)
  // and near 0.
  for (int j = -5; j <= 5; ++j) {
    const double edge = j * (std::numbers::pi / 4.0);
    double x = edge;
    for (int k = 0; k < 64; ++k) {
      check(x);
      check(-x);
      x = std::nextafter(x, 10.0);
    }
  }
  for (int e = -1074; e < 0; e += 7) check(std::ldexp(1.0, e));
  // Measured 0.78 and 0.79 ulp over 2·10⁷ angles; long double adds ~0.015.
  EXPECT_LE(worst_sin, 0.81);
  EXPECT_LE(worst_cos, 0.81);
  RecordProperty("worst_sin_ulp", std::to_string(worst_sin));
  RecordProperty("worst_cos_ulp", std::to_string(worst_cos));
}

TEST(HeadingSincos, OddEvenAndExactAtZero) {
  std::mt19937_64 engine(viabot::test_support::test_seed(32));
  for (int i = 0; i < 100000; ++i) {
    const double theta = uniform(engine, -kReducedRange, kReducedRange);
    ASSERT_EQ(bits(reduced_sincos(-theta).sin), bits(-reduced_sincos(theta).sin)) << theta;
    ASSERT_EQ(bits(reduced_sincos(-theta).cos), bits(reduced_sincos(theta).cos)) << theta;
  }
  EXPECT_EQ(reduced_sincos(0.0).cos, 1.0);
  EXPECT_EQ(bits(reduced_sincos(0.0).sin), bits(0.0));
  EXPECT_EQ(bits(reduced_sincos(-0.0).sin), bits(-0.0));
  EXPECT_EQ(reduced_sincos(5e-324).sin, 5e-324);
  EXPECT_EQ(reduced_sincos(1e-9).cos, 1.0);
}

TEST(HeadingSincos, LibmBeyondTheRange) {
  for (double theta : {std::nextafter(kReducedRange, 5.0), -4.5, 7.0, 1e6, -1e300}) {
    EXPECT_EQ(bits(reduced_sincos(theta).sin), bits(std::sin(theta))) << theta;
    EXPECT_EQ(bits(reduced_sincos(theta).cos), bits(std::cos(theta))) << theta;
  }
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(reduced_sincos(inf).sin));
  EXPECT_TRUE(std::isnan(reduced_sincos(-inf).cos));
}

TEST(HeadingSincos, MemoReturnsTheSameBits) {
  std::mt19937_64 engine(viabot::test_support::test_seed(33));
  for (int i = 0; i < 100000; ++i) {
    const double theta = uniform(engine, -8.0, 8.0);
    // Twice: the first call fills the memo, the second reads it.
    for (int k = 0; k < 2; ++k) {
      const SinCos h = heading_sincos(theta);
      ASSERT_EQ(bits(h.sin), bits(reduced_sincos(theta).sin)) << "theta " << theta << " call " << k;
      ASSERT_EQ(bits(h.cos), bits(reduced_sincos(theta).cos)) << "theta " << theta << " call " << k;
    }
  }
}

TEST(HeadingSincos, SignedZerosAndNaNAreNotConfused) {
  EXPECT_EQ(bits(heading_sincos(0.0).sin), bits(0.0));
  EXPECT_EQ(bits(heading_sincos(-0.0).sin), bits(-0.0));
  EXPECT_EQ(bits(heading_sincos(0.0).sin), bits(0.0));
  EXPECT_TRUE(std::isnan(heading_sincos(std::numeric_limits<double>::quiet_NaN()).sin));
  EXPECT_EQ(heading_sincos(1.0).cos, reduced_sincos(1.0).cos);  // after a NaN: recomputed
}

TEST(HeadingSincos, AnObjectsOwnMemoReturnsTheSameBits) {
  // Two memos, one asked for a repeated angle, the other for the angles in
  // between (as a task's memo and the thread's are), and the signed zeros.
  std::mt19937_64 engine(viabot::test_support::test_seed(34));
  SinCosMemo own, other;
  const double kept = 2.75;
  for (int i = 0; i < 10000; ++i) {
    const double theta = i % 3 == 0 ? kept : uniform(engine, -8.0, 8.0);
    SinCosMemo& memo = i % 3 == 0 ? own : other;
    const SinCos h = memo(theta);
    ASSERT_EQ(bits(h.sin), bits(reduced_sincos(theta).sin)) << "theta " << theta;
    ASSERT_EQ(bits(h.cos), bits(reduced_sincos(theta).cos)) << "theta " << theta;
  }
  EXPECT_EQ(bits(own(0.0).sin), bits(0.0));
  EXPECT_EQ(bits(own(-0.0).sin), bits(-0.0));
  EXPECT_TRUE(std::isnan(SinCosMemo{}(std::numeric_limits<double>::quiet_NaN()).cos));
}

TEST(HeadingSincos, ThroughAnOwnMemoLeavesACorrectEntryForTheThread) {
  std::mt19937_64 engine(viabot::test_support::test_seed(35));
  SinCosMemo own;
  for (int i = 0; i < 10000; ++i) {
    const double theta = i % 2 == 0 ? -1.25 : uniform(engine, -8.0, 8.0);
    const SinCos through = heading_sincos_through(own, theta);
    const SinCos after = heading_sincos(theta);
    ASSERT_EQ(bits(through.sin), bits(reduced_sincos(theta).sin)) << "theta " << theta;
    ASSERT_EQ(bits(after.sin), bits(reduced_sincos(theta).sin)) << "theta " << theta;
    ASSERT_EQ(bits(after.cos), bits(reduced_sincos(theta).cos)) << "theta " << theta;
    heading_sincos(theta + 1.0);  // the thread's memo moves on, as other robots make it
  }
}

TEST(HeadingSincos, EachThreadHasItsOwnMemo) {
  // Threads alternating between two angles, each checking every answer:
  // a shared entry would hand one thread the other's heading.
  constexpr int kThreads = 4;
  std::vector<int> wrong(kThreads, 0);
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t) {
    pool.emplace_back([t, &wrong] {
      const double mine = 0.1 + t;
      for (int i = 0; i < 20000; ++i) {
        const double theta = (i % 2 == 0) ? mine : -mine;
        if (heading_sincos(theta).sin != reduced_sincos(theta).sin) ++wrong[static_cast<std::size_t>(t)];
      }
    });
  }
  for (std::thread& th : pool) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(wrong[static_cast<std::size_t>(t)], 0) << "thread " << t;
}

}  // namespace
}  // namespace viabot
