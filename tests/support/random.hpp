#pragma once
// Seeded random numbers for property tests, made from the raw engine output
// (support/uniform_draws.hpp): the same cases on every standard library.
#include <cstdint>
#include <random>

#include "support/test_seed.hpp"
#include "support/uniform_draws.hpp"
#include "viabot/core/numeric.hpp"

namespace viabot::testing {

class Random {
 public:
  /// Seeded through test_seed() (support/test_seed.hpp).
  explicit Random(std::uint64_t seed) : engine_(test_support::test_seed(seed)) {}
  /// Uniform in [0, 1), 53 random bits.
  double unit() { return test_support::unit_from(engine_); }
  double uniform(double lo, double hi) { return test_support::uniform_from(engine_, lo, hi); }
  /// Log-uniform in [lo, hi], lo > 0.
  double log_uniform(double lo, double hi) { return lo * std::pow(hi / lo, unit()); }
  int integer(int lo, int hi) { return lo + static_cast<int>(unit() * (hi - lo + 1)); }
  bool coin(double p = 0.5) { return unit() < p; }
  Vector2 point(double half) { return {uniform(-half, half), uniform(-half, half)}; }
  std::uint64_t raw() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace viabot::testing
