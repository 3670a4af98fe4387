#pragma once
// RVO2's Circle example for unicycles, the fleet benchmark (docs/fleet.md):
// n robots spaced `spacing` apart on a circle of radius R = n·spacing/(2π),
// robot i at angle a_i = 2πi/n heading for its antipode −x_i (a go_to
// profile at the preferred speed), each with an AvoidRobotsTask. The files
// scenarios/bench/circle_{100,1000,10000}.yaml describe the same fleets for
// `viabot run`; this builds one in code, for tests, benchmarks and users who
// scale it up. Robots are named "r0" … "r{n−1}" and share one Unicycle.
#include "viabot/sim/avoid_robots_task.hpp"
#include "viabot/sim/simulation.hpp"

namespace viabot {

struct CircleFleet {
  int robots = 100;               // n ≥ 1
  double spacing = 5.0;           // arc length between neighbours [m]
  double v_max = 2.0;             // the unicycle's speed bound [m/s] (and its ω bound [rad/s])
  double preferred_speed = 1.0;   // the go_to profile's speed [m/s]
  double safety_radius = 1.5;     // AvoidRobotsTask's r [m]
  double range = 15.0;            // AvoidRobotsTask's neighbour range [m]
  double pass_gain = AvoidRobotsTask::kDefaultPassGain;
  double dt = 0.25;               // [s]
  double duration = 0.0;          // [s]; 0 = three times the straight-line time 2R / preferred_speed, in whole samples
};

/// The fleet as a Simulation (no obstacles, supervisor at every sample).
/// Throws InputError (or its ModelError, BehaviorError) for parameters the
/// parts refuse, and for robots < 1.
Simulation make_circle_fleet(const CircleFleet& fleet);

}  // namespace viabot
