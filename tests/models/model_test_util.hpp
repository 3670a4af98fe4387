#pragma once
// Seeded random draws for the model tests, made from raw mt19937_64 output
// (support/uniform_draws.hpp), the same on every standard library.
#include <cstdint>
#include <numbers>
#include <random>

#include "support/test_seed.hpp"
#include "support/uniform_draws.hpp"
#include "viabot/core/numeric.hpp"

namespace viabot::test {

class Rng {
 public:
  /// Seeded through test_seed() (support/test_seed.hpp).
  explicit Rng(std::uint64_t seed) : engine_(test_support::test_seed(seed)) {}
  /// Uniform in [0, 1).
  double unit() { return test_support::unit_from(engine_); }
  double uniform(double lo, double hi) { return test_support::uniform_from(engine_, lo, hi); }
  double angle() { return uniform(-std::numbers::pi, std::numbers::pi); }
  int below(int n) { return static_cast<int>(engine_() % static_cast<std::uint64_t>(n)); }
  Vector2 unit_vector() {
    const double a = angle();
    return {std::cos(a), std::sin(a)};
  }

 private:
  std::mt19937_64 engine_;
};

inline StateVector pose(double x, double y, double theta) { return planar_state(x, y, theta); }

inline InputVector input(double v, double w) { return arc_input(v, w); }

}  // namespace viabot::test
