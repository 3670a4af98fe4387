#include "viabot/sim/circle_fleet.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "viabot/core/error.hpp"
#include "viabot/models/unicycle.hpp"

namespace viabot {

Simulation make_circle_fleet(const CircleFleet& fleet) {
  if (fleet.robots < 1)
    throw InputError("make_circle_fleet: robots must be at least 1 (got " + std::to_string(fleet.robots) + ")");
  const double radius = fleet.spacing * fleet.robots / (2 * std::numbers::pi);
  SimulationOptions options;
  options.dt = fleet.dt;
  // The default: three times the straight-line time, rounded up to whole
  // samples (a run's duration is a multiple of dt).
  options.duration =
      fleet.duration > 0.0 ? fleet.duration : std::ceil(3.0 * 2.0 * radius / fleet.preferred_speed / fleet.dt) * fleet.dt;
  Simulation sim(World{}, options);
  sim.reserve(static_cast<std::size_t>(fleet.robots));
  const auto model = std::make_shared<Unicycle>(fleet.v_max, fleet.v_max);
  for (int i = 0; i < fleet.robots; ++i) {
    const double a = 2 * std::numbers::pi * i / fleet.robots;
    const Vector2 x(radius * std::cos(a), radius * std::sin(a));
    RobotSetup setup;
    // Constructed, not assigned from "r" + …: GCC 12's -Wrestrict misfires
    // on the inlined assignment (GCC bug 105329).
    setup.name = std::string(1, 'r').append(std::to_string(i));
    setup.model = model;
    setup.start = StateVector(3);
    setup.start << x.x(), x.y(), a + std::numbers::pi;
    setup.behavior.name = "circle";
    setup.behavior.profile = VelocityProfile::go_to(-x, fleet.preferred_speed, 1.0, 1.0);
    setup.tasks.push_back(std::make_unique<AvoidRobotsTask>(fleet.safety_radius, fleet.range, fleet.pass_gain));
    sim.add_robot(std::move(setup));
  }
  return sim;
}

}  // namespace viabot
