#include "viabot/app/scenario_builder.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "viabot/core/format.hpp"
#include "viabot/models/car_like.hpp"
#include "viabot/models/unicycle.hpp"
#include "viabot/sim/avoid_robots_task.hpp"
#include "viabot/sim/follow_task.hpp"
#include "viabot/sim/intercept_task.hpp"
#include "viabot/sim/obstacle_avoidance_task.hpp"
#include "viabot/sim/patrol_task.hpp"

namespace viabot {
namespace {

using io::BehaviorSpec;
using io::ProfileSpec;
using io::ScenarioError;
using io::ScenarioSpec;

VelocityProfile to_profile(const ProfileSpec& p) {
  switch (p.kind) {
    case ProfileSpec::Kind::kZero: return VelocityProfile::zero();
    case ProfileSpec::Kind::kForward: return VelocityProfile::forward();
    case ProfileSpec::Kind::kTurnLeft: return VelocityProfile::turn_left();
    case ProfileSpec::Kind::kConstant: {
      StateVector c(3);
      c << p.constant[0], p.constant[1], p.constant[2];
      return VelocityProfile::constant(c);
    }
    case ProfileSpec::Kind::kGoto: return VelocityProfile::go_to(p.point, p.speed, p.gain, p.slow_radius);
    case ProfileSpec::Kind::kSum: {
      std::vector<VelocityProfile> terms;
      for (const auto& t : p.terms) terms.push_back(to_profile(t));
      return VelocityProfile::sum(terms);
    }
    case ProfileSpec::Kind::kScale: return to_profile(p.terms.at(0)).scaled(p.factor);
  }
  return {};
}

std::shared_ptr<const RobotModel> to_model(const io::ModelSpec& m) {
  if (const auto* u = std::get_if<io::UnicycleModelSpec>(&m)) {
    return std::make_shared<Unicycle>(u->v_max, u->w_max, u->w_scale);
  }
  const auto& c = std::get<io::CarModelSpec>(m);
  return std::make_shared<CarLike>(c.v_max, c.r_min);
}

// Models are immutable, so robots with the same model parameters share one
// (in a fleet of identical robots that is one model instead of N).
class ModelCache {
 public:
  std::shared_ptr<const RobotModel> get(const io::ModelSpec& m) {
    auto [it, fresh] = models_.try_emplace(m);
    if (fresh) it->second = to_model(m);
    return it->second;
  }

 private:
  std::map<io::ModelSpec, std::shared_ptr<const RobotModel>> models_;
};

/// A behavior flattened into its fixed part and its supervisor tasks.
struct Flattened {
  std::vector<Behavior> statics;
  std::vector<std::unique_ptr<SupervisorTask>> tasks;
};

struct Builder {
  const ScenarioSpec& spec;
  std::map<std::string, int> robot_index;
  // Slots taken so far, per intercept behavior (by name: each robot holds
  // its own resolved copy of a named behavior).
  std::map<std::string, int> slots_taken;
  SceneOverlay scene;
  int robot = 0;  // the robot being built

  void flatten(const BehaviorSpec& b, Flattened& out) {
    const std::string name = b.name.empty() ? spec.robots[static_cast<std::size_t>(robot)].name + ".behavior" : b.name;
    std::visit([&](const auto& kind) { add(kind, name, b, out); }, b.kind);
  }

  void add(const io::BasicBehavior& k, const std::string& name, const BehaviorSpec&, Flattened& out) {
    Behavior part;
    part.name = name;
    if (k.set) (k.set->hard ? part.hard_set : part.soft_set) = k.set->polytope;
    if (k.hard_set) part.hard_set = part.hard_set.intersect(k.hard_set->polytope);
    part.profile = to_profile(k.profile);
    if (k.window) part.window = {k.window->t0, k.window->t1};
    out.statics.push_back(std::move(part));
  }

  void add(const io::ComposeBehavior& k, const std::string&, const BehaviorSpec&, Flattened& out) {
    for (const auto& p : k.parts) flatten(p, out);
  }

  void add(const io::ObstacleAvoidanceBehavior& k, const std::string&, const BehaviorSpec&, Flattened& out) {
    std::vector<DiskObstacle> points;
    for (const auto& c : k.points) {
      points.push_back({c, k.safety_distance});
      scene.point_obstacles.push_back(PointObstacle{c, k.safety_distance});
    }
    std::vector<ConvexObstacle> polygons;
    for (const auto& p : k.polygons) {
      ConvexObstacle o;
      o.shape = p.polytope;
      o.vertices = p.polytope.vertices_2d();
      o.safety_distance = k.safety_distance;
      scene.polygon_obstacles.push_back(PolygonObstacle{o.vertices, k.safety_distance});
      polygons.push_back(std::move(o));
    }
    out.tasks.push_back(std::make_unique<ObstacleAvoidanceTask>(std::move(points), std::move(polygons), k.width));
  }

  void add(const io::AvoidRobotsBehavior& k, const std::string&, const BehaviorSpec&, Flattened& out) {
    // The scenario layer cannot see the task; its defaults must be the task's.
    static_assert(io::AvoidRobotsBehavior{}.pass_gain == AvoidRobotsTask::kDefaultPassGain &&
                  io::AvoidRobotsBehavior{}.yield_gain == AvoidRobotsTask::kDefaultYieldGain &&
                  io::AvoidRobotsBehavior{}.slide_speed == AvoidRobotsTask::kDefaultSlideSpeed);
    out.tasks.push_back(std::make_unique<AvoidRobotsTask>(k.radius, k.range, k.pass_gain, k.yield_gain, k.slide_speed));
  }

  void add(const io::FollowBehavior& k, const std::string& name, const BehaviorSpec&, Flattened& out) {
    const auto it = robot_index.find(k.leader);
    if (it == robot_index.end()) throw ScenarioError(k.leader_where, "follow.leader '" + k.leader + "' is not a robot");
    const auto& leader = spec.robots[static_cast<std::size_t>(it->second)];
    const auto& me = spec.robots[static_cast<std::size_t>(robot)];
    // (A follower too slow for its slot is the loader's warning.)
    auto task = std::make_unique<FollowTask>(it->second, k.offset, k.set.polytope, k.delay);
    out.tasks.push_back(std::move(task));
    if (k.profile) {
      Behavior extra;
      extra.name = name;
      extra.profile = to_profile(*k.profile);
      out.statics.push_back(std::move(extra));
    }
    scene.formation_links.push_back({leader.name, me.name});
  }

  void add(const io::PatrolBehavior& k, const std::string&, const BehaviorSpec& b, Flattened& out) {
    PatrolRoute route;
    route.waypoints = k.waypoints;
    route.closed = k.closed;
    route.width = k.width;
    route.speed = k.speed;
    route.tolerance = k.tolerance;
    try {
      out.tasks.push_back(std::make_unique<PatrolTask>(route));
    } catch (const InputError& e) {
      throw ScenarioError(b.where, e.what());
    }
    scene.routes.push_back({spec.robots[static_cast<std::size_t>(robot)].name, k.waypoints, k.closed, k.width});
  }

  void add(const io::InterceptBehavior& k, const std::string&, const BehaviorSpec& b, Flattened& out) {
    int intruder = -1;
    for (std::size_t i = 0; i < spec.intruders.size(); ++i) {
      if (spec.intruders[i].name == k.intruder) intruder = static_cast<int>(i);
    }
    if (intruder < 0) throw ScenarioError(k.intruder_where, "intercept.intruder '" + k.intruder + "' is not an intruder");
    int& taken = slots_taken[b.name.empty() ? "#robot" + std::to_string(robot) : b.name];
    Vector2 slot = Vector2::Zero();
    if (!k.slots.empty()) {
      if (taken >= static_cast<int>(k.slots.size())) {
        throw ScenarioError(b.where, "intercept behavior '" + b.name + "' has " + std::to_string(k.slots.size()) +
                                         " slots but more robots use it; give one slot per interceptor");
      }
      slot = k.slots[static_cast<std::size_t>(taken)];
    }
    ++taken;
    SensingModel sensing;
    sensing.period = spec.sensing.period > 0 ? spec.sensing.period : spec.supervisor_period;
    sensing.noise = spec.sensing.noise;
    sensing.uncertainty_radius = spec.sensing.uncertainty_radius;
    out.tasks.push_back(std::make_unique<InterceptTask>(intruder, slot, k.radius, k.facets, sensing));
  }
};

IntruderPath to_path(const io::IntruderSpec& s) {
  if (!s.trajectory.empty()) {
    std::vector<double> times;
    std::vector<Vector2> points;
    for (const auto& row : s.trajectory) {
      times.push_back(row[0]);
      points.emplace_back(row[1], row[2]);
    }
    return IntruderPath::from_samples(std::move(times), std::move(points));
  }
  return IntruderPath::from_waypoints(s.waypoints, s.waypoints.size() > 1 ? s.speed : 1.0, s.loop);
}

void grow(Box2& box, bool& any, const Vector2& p) {
  if (!any) {
    box = {p.x(), p.y(), p.x(), p.y()};
    any = true;
    return;
  }
  box.x_min = std::min(box.x_min, p.x());
  box.y_min = std::min(box.y_min, p.y());
  box.x_max = std::max(box.x_max, p.x());
  box.y_max = std::max(box.y_max, p.y());
}

}  // namespace

BuiltScenario build_scenario(const ScenarioSpec& spec) {
  SimulationOptions options;
  options.dt = spec.dt;
  options.duration = spec.duration;
  options.supervisor_period = spec.supervisor_period;
  options.seed = spec.seed;
  options.remedy.enabled = spec.remedy.enabled;
  options.automaton.stuck_time = spec.remedy.stuck_time;

  World world;
  for (const auto& s : spec.intruders) world.intruders.push_back({s.name, to_path(s)});
  Builder builder{spec, {}, {}, {}, 0};
  for (std::size_t i = 0; i < spec.robots.size(); ++i) builder.robot_index[spec.robots[i].name] = static_cast<int>(i);

  Simulation sim(world, options);
  sim.reserve(spec.robots.size());
  ModelCache models;
  for (std::size_t i = 0; i < spec.robots.size(); ++i) {
    const auto& r = spec.robots[i];
    builder.robot = static_cast<int>(i);
    Flattened flat;
    builder.flatten(r.behavior, flat);
    RobotSetup setup;
    setup.name = r.name;
    setup.model = models.get(r.model);
    setup.start = StateVector(3);
    setup.start << r.start[0], r.start[1], r.start[2];
    const std::string name = r.behavior.name.empty() ? r.name + ".behavior" : r.behavior.name;
    try {
      setup.behavior = flat.statics.empty() ? identity_behavior(name) : compose(flat.statics, name);
    } catch (const BehaviorError& e) {
      throw ScenarioError(r.behavior.where, e.what());
    }
    setup.tasks = std::move(flat.tasks);
    try {
      sim.add_robot(std::move(setup));
    } catch (const InputError& e) {
      throw ScenarioError(r.where, e.what());
    }
  }

  BuiltScenario built{std::move(sim), std::move(builder.scene), {}, {}};
  for (const auto& w : spec.warnings) built.warnings.push_back(w.to_string());

  // The intruders' true paths and the estimates the robots were given.
  const double sensing_period = spec.sensing.period > 0 ? spec.sensing.period : spec.supervisor_period;
  for (std::size_t j = 0; j < world.intruders.size(); ++j) {
    IntruderTrack track;
    track.name = world.intruders[j].name;
    SensingModel sensing;
    sensing.period = sensing_period;
    sensing.noise = spec.sensing.noise;
    sensing.uncertainty_radius = spec.sensing.uncertainty_radius;
    const auto n = static_cast<std::int64_t>(std::floor(spec.duration / sensing_period + 1e-9));
    for (std::int64_t k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) * sensing_period;
      track.path.push_back({t, world.intruders[j].path.position(t)});
      const auto e = estimate_intruder(world.intruders[j].path, sensing, spec.seed, static_cast<int>(j), t);
      track.estimates.push_back({t, e.position, sensing.uncertainty_radius});
    }
    built.scene.intruders.push_back(std::move(track));
  }

  // The drawing box: everything bounded in the scene, grown by its larger
  // side on every side (records.hpp's convention), within the coordinate
  // range: a scene that reaches towards ±kMaxCoordinate would otherwise get
  // a box that no set may have, and its first unbounded set would stop the
  // run.
  Box2 box;
  bool any = false;
  for (const auto& r : spec.robots) grow(box, any, Vector2(r.start[0], r.start[1]));
  for (const auto& s : spec.sets) {
    if (s.polytope.is_bounded()) {
      for (const auto& v : s.polytope.vertices_2d()) grow(box, any, v);
    }
  }
  for (const auto& o : built.scene.point_obstacles) grow(box, any, o.center);
  for (const auto& o : built.scene.polygon_obstacles) {
    for (const auto& v : o.vertices) grow(box, any, v);
  }
  for (const auto& r : built.scene.routes) {
    for (const auto& v : r.waypoints) grow(box, any, v);
  }
  for (const auto& t : built.scene.intruders) {
    for (const auto& p : t.path) grow(box, any, p.p);
  }
  const double side = std::max({box.x_max - box.x_min, box.y_max - box.y_min, 1.0});
  const auto within = [](double c) { return std::clamp(c, -kMaxCoordinate, kMaxCoordinate); };
  built.drawing_box = {within(box.x_min - side), within(box.y_min - side), within(box.x_max + side),
                       within(box.y_max + side)};
  return built;
}

}  // namespace viabot
