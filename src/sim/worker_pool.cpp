#include "worker_pool.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace viabot {
namespace {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// Returns the first value of `a` that `done` accepts: polls, then blocks.
template <class T, class Done>
T await(const std::atomic<T>& a, Done done) {
  for (int i = 0; i < WorkerPool::kSpinRounds; ++i) {
    const T v = a.load(std::memory_order_acquire);
    if (done(v)) return v;
    cpu_relax();
  }
  for (;;) {
    const T v = a.load(std::memory_order_acquire);
    if (done(v)) return v;
    a.wait(v, std::memory_order_acquire);
  }
}

}  // namespace

WorkerPool::WorkerPool(int threads)
    : cursors_(static_cast<std::size_t>(threads < 1 ? 1 : threads)),
      errors_(static_cast<std::size_t>(threads < 1 ? 1 : threads)) {
  drain_ = [this](int t) {
    const int count = size();
    for (int k = 0; k < count; ++k) {
      Cursor& c = cursors_[static_cast<std::size_t>((t + k) % count)];
      const bool own = k == 0;
      std::uint64_t left = c.left.load(std::memory_order_relaxed);
      for (;;) {
        const auto front = static_cast<std::uint32_t>(left), back = static_cast<std::uint32_t>(left >> 32);
        if (front >= back) break;
        const std::uint64_t rest = own ? (std::uint64_t{back} << 32 | (front + 1)) : (std::uint64_t{back - 1} << 32 | front);
        if (!c.left.compare_exchange_weak(left, rest, std::memory_order_relaxed)) continue;
        const int b = static_cast<int>(own ? front : back - 1);
        try {
          (*block_fn_)(b);
        } catch (...) {
          std::lock_guard lock(block_error_mutex_);
          if (b < failed_block_.load(std::memory_order_relaxed)) {
            failed_block_.store(b, std::memory_order_relaxed);
            block_error_ = std::current_exception();
          }
        }
        left = c.left.load(std::memory_order_relaxed);
      }
    }
  };
  for (int w = 1; w < threads; ++w) workers_.emplace_back([this, w] { loop(w); });
}

WorkerPool::~WorkerPool() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (auto& w : workers_) w.join();
}

void WorkerPool::run(const std::function<void(int)>& job) {
  if (workers_.empty()) {
    job(0);
    return;
  }
  job_ = &job;
  pending_.store(static_cast<std::int32_t>(workers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);  // publishes job_ and pending_
  generation_.notify_all();
  try {
    job(0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  await(pending_, [](std::int32_t v) { return v == 0; });
  for (auto& e : errors_) {
    if (e) {
      std::exception_ptr first = e;
      for (auto& x : errors_) x = nullptr;
      std::rethrow_exception(first);
    }
  }
}

void WorkerPool::run_blocks(int blocks, const std::function<void(int)>& fn) {
  const int count = size();
  for (int t = 0; t < count; ++t) {
    const auto front = static_cast<std::uint64_t>(static_cast<long>(blocks) * t / count);
    const auto back = static_cast<std::uint64_t>(static_cast<long>(blocks) * (t + 1) / count);
    cursors_[static_cast<std::size_t>(t)].left.store(back << 32 | front, std::memory_order_relaxed);
  }
  block_fn_ = &fn;
  failed_block_.store(blocks, std::memory_order_relaxed);
  block_error_ = nullptr;
  run(drain_);  // publishes the cursors; returns when every block is done
  if (block_error_) {
    std::exception_ptr e = std::move(block_error_);
    block_error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void WorkerPool::loop(int w) {
  std::uint32_t seen = 0;
  for (;;) {
    seen = await(generation_, [seen](std::uint32_t v) { return v != seen; });
    if (stop_.load(std::memory_order_relaxed)) return;
    try {
      (*job_)(w);
    } catch (...) {
      errors_[static_cast<std::size_t>(w)] = std::current_exception();
    }
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

}  // namespace viabot
