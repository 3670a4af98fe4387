#include "viabot/sweep/run_record.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>

#include "viabot/app/scenario_builder.hpp"

namespace viabot::sweep {
namespace {

// Counts the events that RunStats does not.
class CountingObserver final : public RunObserver {
 public:
  void on_event(double, int, std::string_view kind, const std::string&) override {
    if (kind == "empty_set") ++deadlocks;
  }
  std::int64_t deadlocks = 0;
};

void collect_avoid_radius(const io::BehaviorSpec& b, double& radius) {
  if (const auto* a = std::get_if<io::AvoidRobotsBehavior>(&b.kind)) radius = std::min(radius, a->radius);
  if (const auto* c = std::get_if<io::ComposeBehavior>(&b.kind)) {
    for (const auto& part : c->parts) collect_avoid_radius(part, radius);
  }
}

void measure(const io::ScenarioSpec& spec, RunRecord& r) {
  auto built = build_scenario(spec);
  CountingObserver observer;
  const RunStats stats = built.simulation.run(observer);
  double clearance = std::numeric_limits<double>::infinity();
  double enter = 0.0;
  bool all_entered = true;
  for (const auto& robot : stats.robots) {
    r.viability_violations += robot.viability_violations;
    r.hard_violations += robot.hard_violations;
    r.stuck_events += robot.stuck_events;
    for (const auto& c : robot.clearances) clearance = std::min(clearance, c.min_clearance);
    if (robot.time_to_enter) {
      enter = std::max(enter, *robot.time_to_enter);
    } else {
      all_entered = false;
    }
  }
  r.deadlock_events = observer.deadlocks;
  if (std::isfinite(clearance)) r.min_clearance = clearance;
  if (all_entered && !stats.robots.empty()) r.time_to_enter = enter;
  if (std::isfinite(stats.min_robot_separation)) r.min_robot_distance = stats.min_robot_separation;
  double radius = std::numeric_limits<double>::infinity();
  for (const auto& robot : spec.robots) collect_avoid_radius(robot.behavior, radius);
  if (std::isfinite(radius) && r.min_robot_distance) r.collision = *r.min_robot_distance < radius;
  r.completed = stats.completed;
  if (!stats.completed) r.message = "the simulation stopped before the end";
}

nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

RunRecord evaluate_run(const SweepSpec& spec, std::int64_t run) {
  RunRecord r;
  r.index = run;
  r.seed = run_seed(spec.base_seed, run);
  r.values = draw_parameters(spec, run);
  try {
    measure(run_scenario_spec(spec, run), r);
  } catch (const std::exception& e) {
    // A draw the scenario does not allow (InputError and its kin) or a
    // failure of the run itself: the run failed, the sweep goes on.
    RunRecord failed;
    failed.index = r.index;
    failed.seed = r.seed;
    failed.values = std::move(r.values);
    failed.message = e.what();
    return failed;
  }
  return r;
}

std::string to_log_line(const RunRecord& r) {
  nlohmann::json j = {
      {"index", r.index},
      {"seed", r.seed},
      {"values", r.values},
      {"completed", r.completed},
      {"message", r.message},
      {"viability_violations", r.viability_violations},
      {"hard_violations", r.hard_violations},
      {"min_clearance", opt(r.min_clearance)},
      {"time_to_enter", opt(r.time_to_enter)},
      {"stuck_events", r.stuck_events},
      {"deadlock_events", r.deadlock_events},
      {"min_robot_distance", opt(r.min_robot_distance)},
      {"collision", r.collision ? nlohmann::json(*r.collision) : nlohmann::json(nullptr)},
  };
  // ensure_ascii keeps the line free of raw newlines and tabs in any case.
  std::string text = j.dump(-1, ' ', true);
  return text + "\t" + hex64(fnv1a64(text)) + "\n";
}

std::optional<RunRecord> from_log_line(std::string_view line) {
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  const auto tab = line.rfind('\t');
  if (tab == std::string_view::npos || line.size() - tab - 1 != 16) return std::nullopt;
  const auto text = line.substr(0, tab);
  if (hex64(fnv1a64(text)) != line.substr(tab + 1)) return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(text);
    RunRecord r;
    r.index = j.at("index").get<std::int64_t>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.values = j.at("values").get<std::vector<std::string>>();
    r.completed = j.at("completed").get<bool>();
    r.message = j.at("message").get<std::string>();
    r.viability_violations = j.at("viability_violations").get<std::int64_t>();
    r.hard_violations = j.at("hard_violations").get<std::int64_t>();
    auto od = [&](const char* key) -> std::optional<double> {
      const auto& v = j.at(key);
      if (v.is_null()) return std::nullopt;
      return v.get<double>();
    };
    r.min_clearance = od("min_clearance");
    r.time_to_enter = od("time_to_enter");
    r.stuck_events = j.at("stuck_events").get<std::int64_t>();
    r.deadlock_events = j.at("deadlock_events").get<std::int64_t>();
    r.min_robot_distance = od("min_robot_distance");
    if (!j.at("collision").is_null()) r.collision = j.at("collision").get<bool>();
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace viabot::sweep
