// What `viabot validate` accepts, `viabot run` must run: the loader's rule
// for a duration that is a whole number of samples is the simulator's. Over
// random control periods and durations at and around whole multiples (exact,
// within rounding, just beyond the 1e-9 tolerance, and far off), the loader
// accepts a file exactly when SimulationOptions::validate() accepts its two
// numbers, and then gives the simulator's number of samples.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "support/test_seed.hpp"
#include "support/uniform_draws.hpp"
#include "viabot/core/error.hpp"
#include "viabot/io/scenario.hpp"
#include "viabot/sim/simulation.hpp"

namespace viabot {
namespace {

std::string scenario_text(double dt, double duration) {
  char head[96];
  std::snprintf(head, sizeof head, "dt: %.17g\nduration: %.17g\n", dt, duration);
  return std::string(head) + R"(robots:
  - {name: r, model: {type: unicycle, v_max: 0.1, w_max: 1}, start: [0, 0, 0], behavior: {profile: forward}}
)";
}

TEST(LoaderAndSimulator, AgreeOnWhichDurationsAreWholeNumbersOfSamples) {
  std::mt19937_64 rng(test_support::test_seed(20261222));
  // Relative offsets of the ratio from k: inside the tolerance, at its
  // edge on both sides, beyond it; then half a sample off.
  constexpr double kOffsets[] = {0.0, 1e-15, -1e-15, 1e-12, -1e-12, 9e-10, -9e-10, 1.1e-9, -1.1e-9, 2e-9, -2e-9, 1e-6};
  int accepted = 0, refused = 0;
  for (int i = 0; i < 6000; ++i) {
    const double dt = std::pow(10.0, test_support::uniform_from(rng, -6.0, 1.0));
    const auto k = static_cast<double>(1 + rng() % 40000);
    const std::size_t pick = rng() % (std::size(kOffsets) + 1);
    const double ratio = pick < std::size(kOffsets) ? k * (1.0 + kOffsets[pick]) : k + 0.5;
    const double duration = ratio * dt;  // up to the rounding of the product
    if (!(duration >= dt) || duration > 1e7) continue;
    SimulationOptions options;
    options.dt = dt;
    options.duration = duration;
    bool simulator_accepts = true;
    try {
      options.validate();
    } catch (const InputError&) {
      simulator_accepts = false;
    }
    bool loader_accepts = true;
    std::string message;
    io::ScenarioSpec spec;
    try {
      spec = io::parse_scenario(scenario_text(dt, duration), "samples.yaml");
    } catch (const InputError& e) {
      loader_accepts = false;
      message = e.what();
    }
    ASSERT_EQ(loader_accepts, simulator_accepts)
        << std::hexfloat << "dt = " << dt << ", duration = " << duration << ": " << message;
    if (loader_accepts) {
      ++accepted;
      ASSERT_EQ(spec.samples_per_robot, options.steps() + 1) << std::hexfloat << dt << " " << duration;
    } else {
      ++refused;
      ASSERT_NE(message.find("duration must be a whole multiple of dt"), std::string::npos) << message;
    }
  }
  EXPECT_GT(accepted, 2000);  // 6 of the 13 kinds are inside the tolerance
  EXPECT_GT(refused, 2000);
}

}  // namespace
}  // namespace viabot
