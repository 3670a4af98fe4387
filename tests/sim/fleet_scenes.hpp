#pragma once
// Fleets for the simulator's tests: formation squads and interceptors,
// built in code. Each is a small copy of a scenario kind that the
// benchmarks and the surveillance examples run, chosen so that every
// built-in task and every set operation of a supervisor instant is used.
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "viabot/models/unicycle.hpp"
#include "viabot/sim/avoid_robots_task.hpp"
#include "viabot/sim/follow_task.hpp"
#include "viabot/sim/intercept_task.hpp"
#include "viabot/sim/obstacle_avoidance_task.hpp"
#include "viabot/sim/patrol_task.hpp"
#include "viabot/sim/simulation.hpp"

namespace viabot::test {

// Squads of formation_patrol_1000.yaml, dt 0.05 s, on a 20 m grid along x:
// each a leader patrolling an 8 m square (its corridor a bounded soft set
// that changes leg by leg) and two wings in 8-gon slots 2 m to either side
// of it (bounded soft sets that move at every instant), all avoiding each
// other. Every update of a moving bounded set asks for its Chebyshev centre
// (the z1 target) and its intersection with the hard rows.
inline Simulation make_squads(int squads, double duration) {
  SimulationOptions options;
  options.dt = 0.05;
  options.duration = duration;
  Simulation sim(World{}, options);
  const auto leader_model = std::make_shared<Unicycle>(0.6, 2.0);
  const auto wing_model = std::make_shared<Unicycle>(3.0, 4.0);
  auto add = [&](const std::string& name, std::shared_ptr<const RobotModel> model, double x, double y,
                 std::unique_ptr<SupervisorTask> task) {
    RobotSetup setup;
    setup.name = name;
    setup.model = std::move(model);
    setup.start = StateVector(3);
    setup.start << x, y, 0.0;
    setup.behavior.name = name;
    setup.tasks.push_back(std::move(task));
    setup.tasks.push_back(std::make_unique<AvoidRobotsTask>(0.4, 3.0));
    sim.add_robot(std::move(setup));
  };
  const Polytope slot = Polytope::regular_polygon(8, 0.6);
  for (int k = 0; k < squads; ++k) {
    const double x0 = 20.0 * k;
    PatrolRoute route;
    route.waypoints = {{x0, 0.0}, {x0 + 8.0, 0.0}, {x0 + 8.0, 8.0}, {x0, 8.0}};
    route.width = 4.0;
    route.speed = 0.5;
    route.tolerance = 1.0;
    // Appended, not "s" + …: GCC 12 warns about that form (-Wrestrict, a
    // known false positive).
    const std::string name = std::string(1, 's').append(std::to_string(k));
    const int leader = 3 * k;
    add(name + "_leader", leader_model, x0, 0.0, std::make_unique<PatrolTask>(route));
    add(name + "_l", wing_model, x0 - 1.0, 2.0, std::make_unique<FollowTask>(leader, Vector2(0.0, 2.0), slot, 0.0));
    add(name + "_r", wing_model, x0 - 1.0, -2.0, std::make_unique<FollowTask>(leader, Vector2(0.0, -2.0), slot, 0.0));
  }
  return sim;
}

// Surveillance: an intruder looping round a 6 m square at 0.5 m/s (48 s a
// lap), three interceptors in slots 1 m from it, each also avoiding a post
// just outside the square's lower side, within a fixed soft and a fixed
// hard box of their own. So every built-in task of this kind writes in
// place (the intercept octagon moves at every instant, the post's row comes
// into reach and leaves it at every lap), two parts of each set that are not
// the whole plane are met (the boxes with the octagon and with the post's
// row), and the interceptors' hull is built at every sample for the
// "surrounded" counter.
inline Simulation make_interceptors(double duration) {
  SimulationOptions options;
  options.dt = 0.05;
  options.duration = duration;
  World world;
  world.intruders.push_back(
      {"intruder", IntruderPath::from_waypoints({{-3.0, -3.0}, {3.0, -3.0}, {3.0, 3.0}, {-3.0, 3.0}}, 0.5, true)});
  Simulation sim(world, options);
  const auto model = std::make_shared<Unicycle>(2.0, 4.0);
  const Polytope soft_box = Polytope::box(Vector2(-8.0, -8.0), Vector2(8.0, 8.0));
  const Polytope hard_box = Polytope::box(Vector2(-9.0, -9.0), Vector2(9.0, 9.0));
  for (int i = 0; i < 3; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / 3.0;
    const Vector2 slot(std::cos(angle), std::sin(angle));
    RobotSetup setup;
    setup.name = std::string(1, 'i').append(std::to_string(i));
    setup.model = model;
    setup.start = StateVector(3);
    setup.start << -3.0 + slot.x(), -3.0 + slot.y(), 0.0;
    setup.behavior.name = "intercept";
    setup.behavior.soft_set = soft_box;
    setup.behavior.hard_set = hard_box;
    setup.tasks.push_back(std::make_unique<InterceptTask>(0, slot, 0.3, 8, SensingModel{}));
    setup.tasks.push_back(
        std::make_unique<ObstacleAvoidanceTask>(std::vector<DiskObstacle>{{Vector2(0.0, -4.2), 0.1}},
                                                std::vector<ConvexObstacle>{}, 1.0));
    sim.add_robot(std::move(setup));
  }
  return sim;
}

}  // namespace viabot::test
