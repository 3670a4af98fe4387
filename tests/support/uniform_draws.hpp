#pragma once
// Doubles from a test's engine, made from its raw output: the top 53 bits of
// one draw. Every randomized test makes its doubles with these (or with the
// helpers built on them), never with std::*_distribution, whose results
// differ between standard libraries: a failing case must reproduce anywhere.
//
// For the same reason no two draws go in the arguments of one call, or in
// the two operands of one arithmetic operator: C++ leaves their order open
// (GCC evaluates arguments right to left, clang left to right), so
// f(unit(rng), unit(rng)) is another case under each compiler. Braces
// (Vector2{unit(rng), unit(rng)}, an Eigen comma initializer) or named
// locals evaluate left to right, as written.
#include <random>

namespace viabot::test_support {

/// Uniform in [0, 1).
inline double unit_from(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }
/// Uniform in [lo, hi).
inline double uniform_from(std::mt19937_64& engine, double lo, double hi) {
  return lo + (hi - lo) * unit_from(engine);
}

}  // namespace viabot::test_support
