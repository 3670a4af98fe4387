#pragma once
// Turns a validated ScenarioSpec (io/scenario.hpp) into a Simulation: robot
// models, the fixed part of every behavior (compose() of its static parts,
// Def. 6) and the supervisor tasks of its dynamic parts (obstacle avoidance,
// formation, patrol, interception, robot avoidance), plus the overlay a plot
// needs.
//
// Interception slots: the robots whose behavior uses one `intercept` behavior
// take its slots in the order the robots are listed (the k-th such robot
// takes slots[k]); more robots than slots is refused.
#include <string>
#include <vector>

#include "viabot/io/records.hpp"
#include "viabot/io/scenario.hpp"
#include "viabot/sim/simulation.hpp"

namespace viabot {

struct BuiltScenario {
  Simulation simulation;
  SceneOverlay scene;
  /// The box unbounded sets are clipped to for drawing (records.hpp).
  Box2 drawing_box;
  std::vector<std::string> warnings;
};

/// Throws ScenarioError (with the spec's locations) for what the loader
/// could not know, e.g. a follower too slow for its slot is only a warning.
BuiltScenario build_scenario(const io::ScenarioSpec& spec);

}  // namespace viabot
