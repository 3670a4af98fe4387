#include "viabot/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"
#include "viabot/sim/intercept_task.hpp"
#include "viabot/sim/obstacle_avoidance_task.hpp"
#include "viabot/sim/path_clearance.hpp"

namespace viabot {
namespace {

constexpr int kSubSamples = 4;  // instants checked inside every interval

bool is_multiple(double value, double unit) {
  const double ratio = value / unit;
  return std::abs(ratio - std::round(ratio)) <= 1e-9 * std::max(1.0, ratio);
}

// Largest excess of the held motion over max(bᵢ, aᵢ·x(0)) for the facets of
// `set` that lie within `reach` of the start, at the sub-sampled positions.
double interval_excess(const Polytope& set, const Vector2& x0, const std::vector<Vector2>& path, double reach) {
  double worst = 0.0;
  for (int i = 0; i < set.num_facets(); ++i) {
    const double a0 = set.A()(i, 0), a1 = set.A()(i, 1), b = set.b()[i];
    const double start = a0 * x0.x() + a1 * x0.y();
    if (b - start > reach) continue;
    const double bound = std::max(b, start);
    for (const Vector2& x : path) worst = std::max(worst, a0 * x.x() + a1 * x.y() - bound);
  }
  return worst;
}

// Is p inside the convex hull of `points` (closed)?
bool inside_hull(const std::vector<Vector2>& points, const Vector2& p) {
  if (points.size() < 3) return false;
  try {
    return Polytope::convex_hull(points).max_violation(p) <= 0.0;
  } catch (const GeometryError&) {
    return false;  // collinear interceptors enclose nothing
  }
}

}  // namespace

void SimulationOptions::validate() const {
  auto positive = [](double v, const char* what, const char* unit) {
    if (!(v > 0) || !std::isfinite(v)) {
      throw InputError(std::string("simulation: ") + what + " must be a finite number > 0 " + unit + " (got " +
                       format_value(v) + ")");
    }
  };
  positive(dt, "dt", "s");
  positive(duration, "duration", "s");
  if (!is_multiple(duration, dt)) {
    throw InputError("simulation: duration " + format_value(duration) + " s must be a multiple of dt " +
                     format_value(dt) + " s");
  }
  if (supervisor_period != 0.0) {
    positive(supervisor_period, "supervisor_period", "s");
    if (!is_multiple(supervisor_period, dt) || supervisor_period < dt * (1 - 1e-9)) {
      throw InputError("simulation: supervisor_period " + format_value(supervisor_period) +
                       " s must be a whole multiple of dt " + format_value(dt) + " s");
    }
  }
  positive(viability_tolerance, "viability_tolerance", "m");
  automaton.validate();
  if (remedy.enabled) {
    if (remedy.radius < 0 || !std::isfinite(remedy.radius)) {
      throw InputError("simulation: remedy radius must be a finite number >= 0 m (got " +
                       format_value(remedy.radius) + ")");
    }
    if (remedy.duration < 0 || !std::isfinite(remedy.duration)) {
      throw InputError("simulation: remedy duration must be a finite number >= 0 s (got " +
                       format_value(remedy.duration) + ")");
    }
  }
}

std::int64_t SimulationOptions::steps() const { return std::llround(duration / dt); }

std::int64_t SimulationOptions::supervisor_every() const {
  return supervisor_period == 0.0 ? 1 : std::max<std::int64_t>(1, std::llround(supervisor_period / dt));
}

struct Simulation::Impl final : SupervisorView {
  struct Robot {
    std::string name;
    std::shared_ptr<const RobotModel> model;
    StateVector q;
    Behavior base;
    std::vector<std::unique_ptr<SupervisorTask>> tasks;
    std::unique_ptr<BehaviorAutomaton> automaton;
    std::string label;
    Polytope applied_soft{2}, applied_hard{2};
    bool applied = false;
    std::uint32_t set_status = 0;
    bool outside_window = false;
    double remedy_until = -1.0;
    Polytope remedy_set{2};
    std::vector<DiskObstacle> point_obstacles;      // everything it avoids, for clearances
    std::vector<ConvexObstacle> polygon_obstacles;
    RobotStats stats;
  };

  World world_;
  SimulationOptions options_;
  std::vector<Robot> robots_;
  std::vector<RobotSnapshot> snapshots_;
  // Snapshots at past supervisor instants, for delayed links.
  std::deque<std::pair<double, std::vector<RobotSnapshot>>> history_;
  double max_delay_ = 0.0;
  double now_ = 0.0;
  int self_ = 0;
  RunObserver* observer_ = nullptr;
  bool ran_ = false;

  // SupervisorView
  double time() const override { return now_; }
  int self() const override { return self_; }
  const World& world() const override { return world_; }
  std::span<const RobotSnapshot> robots() const override { return snapshots_; }
  std::uint64_t seed() const override { return options_.seed; }
  void event(std::string_view kind, std::string detail) const override {
    observer_->on_event(now_, self_, kind, detail);
  }
  const RobotSnapshot& delayed(int j, double delay) const override {
    const double when = now_ - delay;
    for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
      if (it->first <= when + 1e-12 * std::max(1.0, std::abs(when))) return it->second[static_cast<std::size_t>(j)];
    }
    return history_.front().second[static_cast<std::size_t>(j)];
  }

  void supervise(double t) {
    now_ = t;
    history_.emplace_back(t, snapshots_);
    while (history_.size() > 1 && history_[1].first <= t - max_delay_ - 1e-12) history_.pop_front();
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      Robot& r = robots_[i];
      self_ = static_cast<int>(i);
      const bool remedy_active = t < r.remedy_until;
      if (r.tasks.empty() && r.applied && !remedy_active && r.remedy_until < 0) continue;
      Polytope soft = r.base.soft_set, hard = r.base.hard_set;
      std::vector<VelocityProfile> profiles{r.base.profile};
      Vector2 set_velocity = Vector2::Zero();
      std::string label = r.base.name;
      for (auto& task : r.tasks) {
        TaskOutput out = task->update(*this);
        soft = soft.intersect(out.soft);
        hard = hard.intersect(out.hard);
        profiles.push_back(std::move(out.profile));
        if (set_velocity.isZero() && !out.set_velocity.isZero()) set_velocity = out.set_velocity;
        if (!out.label.empty()) label = out.label;
      }
      if (remedy_active) {
        soft = r.remedy_set;
      } else if (r.remedy_until >= 0) {
        r.remedy_until = -1.0;  // expired: the task's set returns
        observer_->on_event(t, self_, "remedy_end", "the behavior's own set is back");
      }
      r.label = label;
      if (!r.tasks.empty()) r.automaton->update_profile(VelocityProfile::sum(profiles));
      const bool soft_changed = !r.applied || !(soft == r.applied_soft);
      const bool hard_changed = !r.applied || !(hard == r.applied_hard);
      if (soft_changed || hard_changed) {
        const std::uint32_t status = r.automaton->update_sets(soft, hard, t, set_velocity);
        report_set_status(r, status, t);
        if (soft_changed) observer_->on_set(t, self_, r.label, "soft", soft);
        if (hard_changed) observer_->on_set(t, self_, r.label, "hard", hard);
        r.applied_soft = std::move(soft);
        r.applied_hard = std::move(hard);
        r.applied = true;
      }
    }
  }

  void report_set_status(Robot& r, std::uint32_t status, double t) {
    const std::uint32_t appeared = status & ~r.set_status;
    if (appeared & StepStatus::kEmptySet) {
      observer_->on_event(t, self_, "empty_set",
                          "soft and hard sets no longer intersect; fallback: keep to the hard set, else stop");
    }
    if (appeared & StepStatus::kThinSet) {
      observer_->on_event(t, self_, "thin_set", "the soft set is thinner than the model can be sure to enter");
    }
    if ((r.set_status & StepStatus::kEmptySet) && !(status & StepStatus::kEmptySet)) {
      observer_->on_event(t, self_, "set_restored", "soft and hard sets intersect again");
    }
    r.set_status = status;
  }

  void apply_remedy(Robot& r, double t, const Vector2& x) {
    const double r_min = r.model->min_reachable_radius(options_.dt);
    const double radius = options_.remedy.radius > 0
                              ? options_.remedy.radius
                              : std::max(10.0 * r_min, r.model->max_speed() * options_.automaton.stuck_time);
    const double duration = options_.remedy.duration > 0 ? options_.remedy.duration : options_.automaton.stuck_time;
    r.remedy_set = Polytope::regular_polygon(8, radius, x);
    r.remedy_until = t + duration;
    ++r.stats.remedies;
    std::ostringstream detail;
    detail << "new set C' = octagon of radius " << format_value(radius) << " m about (" << format_value(x.x())
           << ", " << format_value(x.y()) << ") for " << format_value(duration) << " s";
    observer_->on_event(t, self_, "remedy", detail.str());
    r.automaton->update_sets(r.remedy_set, r.applied_hard, t, Vector2::Zero());
    observer_->on_set(t, self_, r.label, "soft", r.remedy_set);
    r.applied_soft = r.remedy_set;
  }

  void handle_status(Robot& r, const StepResult& s, double t, const Vector2& x) {
    if (s.has(StepStatus::kEnteredSet)) {
      ++r.stats.entries;
      if (!r.stats.time_to_enter) r.stats.time_to_enter = s.event_time;
      observer_->on_event(s.event_time, self_, "enter", r.label);
    }
    if (s.has(StepStatus::kLeftSet)) {
      ++r.stats.exits;
      observer_->on_event(s.event_time, self_, "leave", r.label);
    }
    if (s.has(StepStatus::kStuck)) {
      ++r.stats.stuck_events;
      observer_->on_event(t, self_, "stuck",
                          "at rest in z0 for " + format_value(options_.automaton.stuck_time) +
                              " s while the profile asks for motion: only the trivial trajectory is viable");
      if (options_.remedy.enabled && t >= r.remedy_until) apply_remedy(r, t, x);
    }
    const bool outside = s.has(StepStatus::kOutsideWindow);
    if (outside != r.outside_window) {
      observer_->on_event(t, self_, outside ? "outside_window" : "inside_window",
                          outside ? "the behavior's time window does not cover t: stop" : r.label);
      r.outside_window = outside;
    }
  }

  void check_interval(Robot& r, const StepResult& s, const StateVector& q, double dt) {
    RobotStats& st = r.stats;
    const RobotModel& model = *r.model;
    const Vector2 x0 = RobotModel::position(q);
    std::array<Vector2, kSubSamples> sub;
    for (int k = 0; k < kSubSamples; ++k) {
      sub[static_cast<std::size_t>(k)] = RobotModel::position(model.advance(q, s.u, dt * (k + 1) / kSubSamples));
    }
    const std::vector<Vector2> path(sub.begin(), sub.end());
    const double reach = model.max_speed() * dt + options_.viability_tolerance;
    if (s.mode == Mode::kViable && !s.has(StepStatus::kOutsideWindow) && !s.has(StepStatus::kEmptySet)) {
      const double excess = std::max(interval_excess(r.applied_soft, x0, path, reach),
                                     interval_excess(r.applied_hard, x0, path, reach));
      if (excess > options_.viability_tolerance) ++st.viability_violations;
      st.max_viability_exit = std::max(st.max_viability_exit, excess);
    }
    const double hard_excess = interval_excess(r.applied_hard, x0, path, reach);
    if (hard_excess > options_.viability_tolerance) ++st.hard_violations;
    st.max_hard_exit = std::max(st.max_hard_exit, hard_excess);
    if (!model.input_set().contains(s.u, 1e-12)) ++st.input_violations;
    for (std::size_t i = 0; i < r.point_obstacles.size(); ++i) {
      const auto& o = r.point_obstacles[i];
      const double d = min_distance_along_arc(q, s.u, dt, model, o.center, o.safety_distance + reach);
      st.clearances[i].min_distance = std::min(st.clearances[i].min_distance, d);
      st.clearances[i].min_clearance = std::min(st.clearances[i].min_clearance, d - o.safety_distance);
    }
    for (std::size_t i = 0; i < r.polygon_obstacles.size(); ++i) {
      const auto& o = r.polygon_obstacles[i];
      double d = distance_to(o, x0);
      for (const Vector2& x : path) d = std::min(d, distance_to(o, x));
      auto& c = st.clearances[r.point_obstacles.size() + i];
      c.min_distance = std::min(c.min_distance, d);
      c.min_clearance = std::min(c.min_clearance, d - o.safety_distance);
    }
    st.path_length += (path.back() - x0).norm();
  }
};

Simulation::Simulation(World world, SimulationOptions options) : impl_(std::make_unique<Impl>()) {
  options.validate();
  impl_->world_ = std::move(world);
  impl_->options_ = options;
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

int Simulation::add_robot(RobotSetup setup) {
  Impl& s = *impl_;
  const std::string who = "robot '" + setup.name + "'";
  if (setup.name.empty()) throw InputError("simulation: a robot needs a non-empty name");
  if (robot_index(setup.name) >= 0) throw InputError("simulation: two robots are named '" + setup.name + "'");
  if (!setup.model) throw InputError(who + ": no robot model");
  if (setup.start.size() != setup.model->state_size() || !setup.start.allFinite()) {
    throw InputError(who + ": start must be " + std::to_string(setup.model->state_size()) + " finite numbers");
  }
  Impl::Robot r;
  r.name = setup.name;
  r.model = std::move(setup.model);
  r.q = setup.start;
  r.q[2] = wrap_angle(r.q[2]);
  r.base = std::move(setup.behavior);
  r.tasks = std::move(setup.tasks);
  r.label = r.base.name;
  try {
    r.automaton = std::make_unique<BehaviorAutomaton>(*r.model, r.base, s.options_.dt, s.options_.automaton);
  } catch (const BehaviorError& e) {
    throw BehaviorError(who + ": " + e.what());
  }
  for (const auto& task : r.tasks) {
    if (const auto* oa = dynamic_cast<const ObstacleAvoidanceTask*>(task.get())) {
      r.point_obstacles.insert(r.point_obstacles.end(), oa->points().begin(), oa->points().end());
      r.polygon_obstacles.insert(r.polygon_obstacles.end(), oa->polygons().begin(), oa->polygons().end());
    }
  }
  for (std::size_t i = 0; i < r.point_obstacles.size(); ++i) {
    const Vector2 c = r.point_obstacles[i].center;
    r.stats.clearances.push_back({"point " + std::to_string(i) + " (" + format_value(c.x()) + ", " +
                                  format_value(c.y()) + ")"});
  }
  for (std::size_t i = 0; i < r.polygon_obstacles.size(); ++i) {
    r.stats.clearances.push_back({"polygon " + std::to_string(i)});
  }
  r.stats.name = r.name;
  s.robots_.push_back(std::move(r));
  RobotSnapshot snap;
  const auto& added = s.robots_.back();
  snap.q = added.q;
  snap.u = added.model->stop_input(added.q);
  snap.velocity = StateVector::Zero(added.model->state_size());
  s.snapshots_.push_back(snap);
  return static_cast<int>(s.robots_.size()) - 1;
}

int Simulation::robot_count() const { return static_cast<int>(impl_->robots_.size()); }
int Simulation::robot_index(const std::string& name) const {
  for (std::size_t i = 0; i < impl_->robots_.size(); ++i) {
    if (impl_->robots_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}
const std::string& Simulation::robot_name(int i) const { return impl_->robots_.at(static_cast<std::size_t>(i)).name; }
const RobotModel& Simulation::robot_model(int i) const {
  return *impl_->robots_.at(static_cast<std::size_t>(i)).model;
}
const World& Simulation::world() const { return impl_->world_; }
const SimulationOptions& Simulation::options() const { return impl_->options_; }

RunStats Simulation::run(RunObserver& observer) {
  Impl& s = *impl_;
  if (s.ran_) throw Error("simulation: run() may be called only once");
  s.ran_ = true;
  s.observer_ = &observer;
  const double dt = s.options_.dt;
  const std::int64_t steps = s.options_.steps();
  const std::int64_t every = s.options_.supervisor_every();
  // Link delays bound how much history the supervisor keeps.
  s.max_delay_ = 0.0;
  for (const auto& r : s.robots_) {
    for (const auto& task : r.tasks) s.max_delay_ = std::max(s.max_delay_, task->link_delay());
  }

  // Intruders and the robots that intercept them.
  RunStats stats;
  std::vector<std::vector<int>> interceptors(s.world_.intruders.size());
  for (std::size_t i = 0; i < s.robots_.size(); ++i) {
    for (const auto& task : s.robots_[i].tasks) {
      if (const auto* it = dynamic_cast<const InterceptTask*>(task.get())) {
        interceptors[static_cast<std::size_t>(it->intruder())].push_back(static_cast<int>(i));
      }
    }
  }
  for (std::size_t j = 0; j < s.world_.intruders.size(); ++j) {
    IntruderStats is;
    is.name = s.world_.intruders[j].name;
    for (int i : interceptors[j]) is.interceptors.push_back(s.robots_[static_cast<std::size_t>(i)].name);
    stats.intruders.push_back(std::move(is));
  }
  std::vector<double> time_after_reached(s.world_.intruders.size(), 0.0);

  bool stopped = false;
  std::int64_t k = 0;
  for (; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (k % every == 0) s.supervise(t);
    if (k == 0) {
      for (auto& r : s.robots_) {
        r.automaton->reset(0.0, r.q);
        if (r.automaton->mode() == Mode::kViable) r.stats.time_to_enter = 0.0;
      }
    }
    // Separation between robots at the sample.
    for (std::size_t i = 0; i < s.robots_.size(); ++i) {
      for (std::size_t j = i + 1; j < s.robots_.size(); ++j) {
        const double d = (RobotModel::position(s.robots_[i].q) - RobotModel::position(s.robots_[j].q)).norm();
        s.robots_[i].stats.min_robot_distance = std::min(s.robots_[i].stats.min_robot_distance, d);
        s.robots_[j].stats.min_robot_distance = std::min(s.robots_[j].stats.min_robot_distance, d);
        stats.min_robot_separation = std::min(stats.min_robot_separation, d);
      }
    }
    for (std::size_t i = 0; i < s.robots_.size(); ++i) {
      Impl::Robot& r = s.robots_[i];
      s.self_ = static_cast<int>(i);
      s.now_ = t;
      const StepResult res = r.automaton->step(t, r.q);
      s.handle_status(r, res, t, RobotModel::position(r.q));
      observer.on_sample(t, static_cast<int>(i), r.q, res.u, res.mode, r.label);
      ++r.stats.samples;
      if (res.mode == Mode::kViable) ++r.stats.samples_viable;
      RobotSnapshot& snap = s.snapshots_[i];
      snap.u = res.u;
      snap.mode = res.mode;
      snap.velocity = r.model->velocity(r.q, res.u);
      if (k < steps) {
        s.check_interval(r, res, r.q, dt);
        r.q = r.model->advance(r.q, res.u, dt);
      }
      snap.q = r.q;
    }
    // Interception metrics, on the samples.
    for (std::size_t j = 0; j < interceptors.size(); ++j) {
      if (interceptors[j].empty() || k == steps) continue;
      IntruderStats& is = stats.intruders[j];
      bool all_in = true;
      std::vector<Vector2> hull;
      for (int i : interceptors[j]) {
        all_in = all_in && s.snapshots_[static_cast<std::size_t>(i)].mode == Mode::kViable;
        hull.push_back(RobotModel::position(s.snapshots_[static_cast<std::size_t>(i)].q));
      }
      if (all_in && !is.time_reached) is.time_reached = t;
      if (inside_hull(hull, s.world_.intruders[j].path.position(t + dt))) {
        is.time_surrounded += dt;
        if (is.time_reached) time_after_reached[j] += dt;
      }
    }
    if (!observer.on_progress(static_cast<double>(k) / static_cast<double>(std::max<std::int64_t>(1, steps)))) {
      stopped = true;
      ++k;
      break;
    }
  }
  for (std::size_t j = 0; j < stats.intruders.size(); ++j) {
    auto& is = stats.intruders[j];
    if (is.time_reached) {
      const double span = s.options_.duration - *is.time_reached;
      is.fraction_surrounded_after_reached = span > 0 ? time_after_reached[j] / span : 0.0;
    }
  }
  stats.completed = !stopped;
  stats.steps = std::min(k, steps + 1);
  stats.simulated_time = static_cast<double>(std::min(k - 1, steps)) * dt;
  for (auto& r : s.robots_) stats.robots.push_back(r.stats);
  return stats;
}

}  // namespace viabot
