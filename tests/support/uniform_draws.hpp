#pragma once
// Doubles from a test's engine, made from its raw output: the top 53 bits of
// one draw. Every randomized test makes its doubles with these (or with the
// helpers built on them), never with std::*_distribution, whose results
// differ between standard libraries: a failing case must reproduce anywhere.
#include <random>

namespace viabot::test_support {

/// Uniform in [0, 1).
inline double unit_from(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }
/// Uniform in [lo, hi).
inline double uniform_from(std::mt19937_64& engine, double lo, double hi) {
  return lo + (hi - lo) * unit_from(engine);
}

}  // namespace viabot::test_support
