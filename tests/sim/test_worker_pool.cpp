#include "sim/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "support/test_seed.hpp"

namespace viabot {
namespace {

// Every run calls each chunk exactly once, and what the chunks wrote with
// plain stores is visible when run() returns: the phases of a fleet step
// rely on both. Many short runs back to back exercise the polling path.
TEST(WorkerPool, EveryChunkOncePerRunAndItsWritesVisible) {
  for (int threads = 1; threads <= 4; ++threads) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    WorkerPool pool(threads);
    ASSERT_EQ(pool.size(), threads);
    std::vector<long> calls(static_cast<std::size_t>(threads), 0);
    std::vector<long> data(static_cast<std::size_t>(threads) * 64, 0);
    long expected = 0;
    for (int run = 0; run < 5000; ++run) {
      const std::function<void(int)> job = [&](int c) {
        ++calls[static_cast<std::size_t>(c)];
        for (int k = 0; k < 64; ++k) data[static_cast<std::size_t>(c * 64 + k)] += run + k;
      };
      pool.run(job);
      long sum = 0;
      for (const long v : data) sum += v;
      expected += static_cast<long>(threads) * (64L * run + 64L * 63 / 2);
      ASSERT_EQ(sum, expected) << "run " << run;
    }
    for (const long c : calls) EXPECT_EQ(c, 5000);
  }
}

TEST(WorkerPool, ChunkZeroRunsOnTheCallingThread) {
  WorkerPool pool(3);
  std::vector<std::thread::id> who(3);
  const std::function<void(int)> job = [&](int c) { who[static_cast<std::size_t>(c)] = std::this_thread::get_id(); };
  pool.run(job);
  EXPECT_EQ(who[0], std::this_thread::get_id());
  EXPECT_NE(who[1], std::this_thread::get_id());
  EXPECT_NE(who[2], std::this_thread::get_id());
  EXPECT_NE(who[1], who[2]);
}

// Workers that have given up polling block in the kernel; a run after a
// pause longer than the polling must still wake them.
TEST(WorkerPool, WakesWorkersThatBlocked) {
  WorkerPool pool(2);
  int last = -1;
  for (int round = 0; round < 5; ++round) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::function<void(int)> job = [&](int c) {
      if (c == 1) last = round;
    };
    pool.run(job);
    EXPECT_EQ(last, round);
  }
}

// The lowest chunk's exception wins whatever the timing, and the pool can
// be used again afterwards.
TEST(WorkerPool, RethrowsTheLowestChunksExceptionAndStaysUsable) {
  WorkerPool pool(4);
  for (int round = 0; round < 200; ++round) {
    const std::function<void(int)> job = [&](int c) {
      if (c == 0) std::this_thread::yield();  // let higher chunks throw first
      if (c >= 1 + round % 3) throw std::runtime_error("chunk " + std::to_string(c));
    };
    try {
      pool.run(job);
      FAIL() << "no exception in round " << round;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "chunk " + std::to_string(1 + round % 3));
    }
  }
  int ran = 0;
  const std::function<void(int)> count = [&](int c) {
    if (c == 0) ran = 1;
  };
  pool.run(count);
  EXPECT_EQ(ran, 1);
}

// run_blocks: each block exactly once, for block counts below, at and above
// the thread count, with the blocks' plain writes visible afterwards.
TEST(WorkerPool, RunBlocksRunsEveryBlockOnce) {
  std::mt19937 rng(viabot::test_support::test_seed(20261217));
  for (int threads = 1; threads <= 4; ++threads) {
    WorkerPool pool(threads);
    for (int round = 0; round < 500; ++round) {
      const int blocks = static_cast<int>(rng() % 70);
      SCOPED_TRACE("threads " + std::to_string(threads) + ", blocks " + std::to_string(blocks));
      std::vector<int> runs(static_cast<std::size_t>(blocks), 0);
      const std::function<void(int)> fn = [&](int b) { ++runs[static_cast<std::size_t>(b)]; };
      pool.run_blocks(blocks, fn);
      for (const int r : runs) ASSERT_EQ(r, 1);
    }
  }
}

// A thread held up in its own share does not hold the others up: they take
// what is left of it.
TEST(WorkerPool, RunBlocksSharesOutTheBlocksOfASlowThread) {
  WorkerPool pool(2);
  std::vector<std::thread::id> who(40);
  const auto caller = std::this_thread::get_id();
  const std::function<void(int)> fn = [&](int b) {
    who[static_cast<std::size_t>(b)] = std::this_thread::get_id();
    if (b == 0) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  };
  pool.run_blocks(40, fn);
  EXPECT_EQ(who[0], caller);  // the caller's share is blocks 0 … 19
  int taken = 0;
  for (int b = 1; b < 20; ++b) taken += who[static_cast<std::size_t>(b)] != caller;
  EXPECT_GT(taken, 0) << "the worker took none of the slow thread's blocks";
}

// Every block runs although some throw, and the lowest block's exception
// is the one rethrown, whatever the order the threads met them in.
TEST(WorkerPool, RunBlocksRethrowsTheLowestBlocksException) {
  WorkerPool pool(3);
  for (int round = 0; round < 200; ++round) {
    const int first = 3 + round % 17;
    std::vector<std::atomic<int>> runs(30);
    const std::function<void(int)> fn = [&](int b) {
      runs[static_cast<std::size_t>(b)].fetch_add(1);
      if (b >= first && b % 2 == first % 2) throw std::runtime_error("block " + std::to_string(b));
    };
    try {
      pool.run_blocks(30, fn);
      FAIL() << "no exception in round " << round;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "block " + std::to_string(first));
    }
    for (const auto& r : runs) ASSERT_EQ(r.load(), 1);
  }
}

}  // namespace
}  // namespace viabot
