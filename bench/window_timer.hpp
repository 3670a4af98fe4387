#pragma once
// An observer that times a window of a run's steps and then stops it, for
// the fleet benchmarks.
#include <chrono>
#include <cstdint>

#include "viabot/sim/simulation.hpp"

namespace viabot::bench {

// Reads the clock after step begin_ − 1 and after step end_ − 1 (the
// observer's progress calls), and stops the run there: the window is the
// steps begin_ … end_ − 1.
class WindowTimer final : public RunObserver {
 public:
  bool on_progress(double) override {
    ++done_;
    if (done_ == begin_) start_ = std::chrono::steady_clock::now();
    if (done_ == end_) seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    return done_ < end_;
  }
  std::int64_t begin_ = 0, end_ = 0, done_ = 0;
  std::chrono::steady_clock::time_point start_;
  double seconds_ = 0.0;
};

}  // namespace viabot::bench
