#pragma once
// A fixed pool of threads for the simulator's phases (internal to the sim
// layer). run(job) calls job(c) once for every chunk c = 0 … T − 1, chunk 0
// on the calling thread, and returns when all T calls have returned.
//
// Guarantees:
//   - every call of run() happens-after everything the calling thread did
//     before it, and everything the chunks did happens-before run() returns,
//     so phases separated by run() need no other synchronisation;
//   - an exception thrown by a chunk is rethrown by run(): the one of the
//     lowest chunk index, so which one wins does not depend on timing; the
//     pool stays usable;
//   - run() allocates nothing.
//
// Why it spins: a fleet step is a few hundred microseconds, and it has
// two phases. Waking a thread blocked in the kernel costs tens of
// microseconds on a virtual machine, which cut the 2-thread speed-up to
// 1.4×. A waiting thread first polls for about kSpinRounds pauses, then
// blocks (std::atomic::wait, a futex): a short gap between phases costs no
// system call, and an idle pool (between runs, or while the observer works)
// costs no CPU.
#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace viabot {

class WorkerPool {
 public:
  /// threads ≥ 1; threads − 1 workers are started.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  void run(const std::function<void(int)>& job);

  /// Calls fn(b) once for every block b = 0 … blocks − 1, spread over the
  /// threads, and returns when all are done. Thread t first takes the blocks
  /// of its own share, [t·B/T, (t+1)·B/T), in order, then helps the others
  /// with what is left of theirs, taking it from the back. So a thread keeps
  /// mostly the same robots from phase to phase (their data stays in its
  /// cache), and a faster core is not left waiting for a slower one: the
  /// two cores of a virtual machine often run at different speeds (1.3×
  /// apart was measured here, 1.8× at times). Helping from the back keeps
  /// the blocks a helper takes at the far end of the share, the same ones
  /// from phase to phase while the speeds hold; taken from the front, next
  /// to the block the owner was running, they changed hands at every phase
  /// (two threads: 0.94× the time at N = 1000 and 0.95× at N = 10000). Which thread runs a block varies from run to
  /// run; callers keep results independent of it (one buffer per block).
  /// Every block runs even when some throw; the exception of the lowest
  /// block is rethrown, whatever the timing. Allocates nothing once the
  /// cursors have grown to the pool's size (at construction).
  void run_blocks(int blocks, const std::function<void(int)>& fn);

  /// Polls before blocking; a few tens of microseconds on current x86.
  static constexpr int kSpinRounds = 1 << 12;

 private:
  void loop(int w);

  // One cache line each: the cursors are the only words the threads share
  // while they work.
  // The blocks a share has left, [front, back), in one word: its owner
  // takes them from the front, a helper from the back.
  struct alignas(64) Cursor {
    std::atomic<std::uint64_t> left{0};
  };
  std::vector<Cursor> cursors_;
  const std::function<void(int)>* block_fn_ = nullptr;
  std::function<void(int)> drain_;  // the job of run_blocks(), built once
  std::atomic<int> failed_block_{0};  // lowest block that threw (blocks when none)
  std::exception_ptr block_error_;
  std::mutex block_error_mutex_;

  std::vector<std::thread> workers_;
  std::vector<std::exception_ptr> errors_;
  const std::function<void(int)>* job_ = nullptr;
  // Written by run() (release), read by the workers (acquire); 32 bits, the
  // width Linux's futex waits on directly.
  std::atomic<std::uint32_t> generation_{0};
  std::atomic<std::int32_t> pending_{0};  // workers still in the current job
  std::atomic<bool> stop_{false};
};

}  // namespace viabot
