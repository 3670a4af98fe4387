// heading_sincos (core/heading_trig.hpp): exactly libm's values, per thread.
#include "viabot/core/heading_trig.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <thread>
#include <vector>

namespace viabot {
namespace {

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

TEST(HeadingSincos, BitIdenticalToLibm) {
  std::mt19937_64 engine(31);
  for (int i = 0; i < 100000; ++i) {
    const double theta = (static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5) * 8.0;
    // Twice: the first call fills the memo, the second reads it.
    for (int k = 0; k < 2; ++k) {
      const SinCos h = heading_sincos(theta);
      ASSERT_EQ(bits(h.sin), bits(std::sin(theta))) << "theta " << theta << " call " << k;
      ASSERT_EQ(bits(h.cos), bits(std::cos(theta))) << "theta " << theta << " call " << k;
    }
  }
}

TEST(HeadingSincos, SignedZerosAndNaNAreNotConfused) {
  EXPECT_EQ(bits(heading_sincos(0.0).sin), bits(0.0));
  EXPECT_EQ(bits(heading_sincos(-0.0).sin), bits(-0.0));
  EXPECT_EQ(bits(heading_sincos(0.0).sin), bits(0.0));
  EXPECT_TRUE(std::isnan(heading_sincos(std::numeric_limits<double>::quiet_NaN()).sin));
  EXPECT_EQ(heading_sincos(1.0).cos, std::cos(1.0));  // after a NaN: recomputed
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
        if (heading_sincos(theta).sin != std::sin(theta)) ++wrong[static_cast<std::size_t>(t)];
      }
    });
  }
  for (std::thread& th : pool) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(wrong[static_cast<std::size_t>(t)], 0) << "thread " << t;
}

}  // namespace
}  // namespace viabot
