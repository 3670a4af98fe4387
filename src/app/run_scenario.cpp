#include "viabot/app/run_scenario.hpp"

#include <cmath>
#include <optional>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "viabot/io/html_replay.hpp"
#include "viabot/io/output_reader.hpp"
#include "viabot/io/export_format.hpp"
#include "viabot/io/output_writer.hpp"
#include "viabot/io/plot.hpp"

namespace viabot {
namespace {

TrajectoryRow::Mode to_row_mode(Mode m) {
  return m == Mode::kViable ? TrajectoryRow::Mode::kViable : TrajectoryRow::Mode::kNotViable;
}

// Streams what the run produces into the output folder's writers.
class FolderObserver final : public RunObserver {
 public:
  FolderObserver(const Simulation& sim, TrajectoryWriter& trajectory, EventWriter& events, SetsWriter& sets,
                 const Box2& clip, std::function<void(double)> progress)
      : sim_(sim), trajectory_(trajectory), events_(events), sets_(sets), clip_(clip), progress_(std::move(progress)) {
    row_.robot.reserve(32);
  }

  void on_sample(double t, int robot, const StateVector& q, const InputVector& u, Mode mode,
                 const std::string& behavior) override {
    fill_row(row_, t, robot, q, u, mode, behavior);
    trajectory_.write(row_);
  }

  void on_event(double t, int robot, std::string_view kind, const std::string& detail) override {
    events_.write({t, std::string(sim_.robot_name(robot)), std::string(kind), detail});
  }

  void on_set(double t, int robot, const std::string& behavior, std::string_view role, const Polytope& set) override {
    if (!set.is_bounded() && !clip_set_) {
      clip_set_ = Polytope::box(Vector2(clip_.x_min, clip_.y_min), Vector2(clip_.x_max, clip_.y_max));
    }
    sets_.write(snapshot(t, robot, behavior, role, set));
  }

  // Rows and sets are formatted on the worker threads (RunObserver::
  // prepares()): in a fleet's run with its whole output, formatting them
  // one after another on the calling thread took most of the time.
  bool prepares() const override { return true; }
  bool prepare_sample(double t, int robot, const StateVector& q, const InputVector& u, Mode mode,
                      const std::string& behavior, std::string& text) const override {
    TrajectoryRow row;
    fill_row(row, t, robot, q, u, mode, behavior);
    return TrajectoryWriter::format(row, text);
  }
  bool prepare_set(double t, int robot, const std::string& behavior, std::string_view role, const Polytope& set,
                   std::string& text) const override {
    // The clip box is built by on_set() at the first unbounded set; until
    // then, and for anything that throws, on_set() does the work itself, in
    // order, and throws where it would have.
    if (!set.is_bounded() && !clip_set_) return false;
    try {
      return SetsWriter::format(snapshot(t, robot, behavior, role, set), text);
    } catch (const std::exception&) {
      return false;
    }
  }
  void on_prepared_sample(std::string_view text) override { trajectory_.write_formatted(text); }
  void on_prepared_set(std::string_view text) override { sets_.write_formatted(text); }

  bool on_progress(double fraction) override {
    if (progress_) progress_(fraction);
    return true;
  }

 private:
  const Simulation& sim_;
  TrajectoryWriter& trajectory_;
  EventWriter& events_;
  SetsWriter& sets_;
  void fill_row(TrajectoryRow& row, double t, int robot, const StateVector& q, const InputVector& u, Mode mode,
                const std::string& behavior) const {
    row.t = t;
    row.robot = sim_.robot_name(robot);
    row.x = q[0];
    row.y = q[1];
    row.theta = q[2];
    row.v = u.size() > 0 ? u[0] : 0.0;
    row.w = u.size() > 1 ? u[1] : 0.0;
    row.mode = to_row_mode(mode);
    row.behavior = behavior;
  }

  // Precondition: clip_set_ is built if `set` is unbounded.
  SetSnapshot snapshot(double t, int robot, const std::string& behavior, std::string_view role,
                       const Polytope& set) const {
    SetSnapshot s;
    s.robot = sim_.robot_name(robot);
    s.behavior = behavior;
    s.role = role == "hard" ? SetRole::kHard : SetRole::kSoft;
    s.t = t;
    if (set.is_bounded()) {
      s.vertices = set.vertices_2d();
    } else {
      s.unbounded = true;
      s.clip = clip_;
      s.vertices = set.vertices_2d(*clip_set_);
    }
    return s;
  }

  Box2 clip_;
  // clip_ as a set, built at the first unbounded set and kept: a fleet
  // writes a set per robot at most instants. Written only by on_set(),
  // between phases; prepare_set() reads it on the worker threads.
  std::optional<Polytope> clip_set_;
  std::function<void(double)> progress_;
  TrajectoryRow row_;
};

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// JSON has no infinity: a distance never measured (no other robot, no
// obstacle in range) is written as null.
nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json robot_stats_json(const RobotStats& r) {
  nlohmann::json jr;
  jr["name"] = r.name;
  jr["time_to_enter"] = optional_number(r.time_to_enter);
  jr["entries"] = r.entries;
  jr["exits"] = r.exits;
  jr["viability_violations"] = r.viability_violations;
  jr["max_viability_exit"] = r.max_viability_exit;
  jr["hard_violations"] = r.hard_violations;
  jr["max_hard_exit"] = r.max_hard_exit;
  jr["input_violations"] = r.input_violations;
  jr["stuck_events"] = r.stuck_events;
  jr["remedies"] = r.remedies;
  jr["samples"] = r.samples;
  jr["fraction_viable"] = r.samples > 0 ? static_cast<double>(r.samples_viable) / static_cast<double>(r.samples) : 0.0;
  jr["path_length"] = r.path_length;
  jr["min_robot_distance"] = finite_or_null(r.min_robot_distance);
  if (r.has_goal) {
    jr["time_to_goal"] = optional_number(r.time_to_goal);
    jr["deadlock_events"] = r.deadlock_events;
  }
  nlohmann::json clear = nlohmann::json::array();
  for (const auto& c : r.clearances) {
    clear.push_back({{"obstacle", c.obstacle},
                     {"min_clearance", finite_or_null(c.min_clearance)},
                     {"min_distance", finite_or_null(c.min_distance)}});
  }
  jr["obstacle_clearances"] = std::move(clear);
  return jr;
}

nlohmann::json intruder_stats_json(const IntruderStats& i) {
  return {{"name", i.name},
          {"interceptors", i.interceptors},
          {"time_reached", optional_number(i.time_reached)},
          {"time_surrounded", i.time_surrounded},
          {"fraction_surrounded_after_reached", i.fraction_surrounded_after_reached}};
}

namespace {

// What the outputs need of the spec once the simulation is built: the
// summary's head and the plots' title.
struct SpecHead {
  std::string file, description;
  double dt = 0.0, duration = 0.0;
  std::uint64_t seed = 0;

  explicit SpecHead(const io::ScenarioSpec& spec)
      : file(spec.file), description(spec.description), dt(spec.dt), duration(spec.duration), seed(spec.seed) {}
  const std::string& title() const { return description.empty() ? file : description; }
};

// `supervisor_period`: the simulation's option (0: every step).
nlohmann::json summary_json(const SpecHead& spec, double supervisor_period, const RunStats& stats) {
  nlohmann::json j;
  j["scenario"] = spec.file;
  if (!spec.description.empty()) j["title"] = spec.description;
  j["dt"] = spec.dt;
  j["duration"] = spec.duration;
  j["seed"] = spec.seed;
  j["supervisor_period"] = supervisor_period == 0.0 ? spec.dt : supervisor_period;
  j["steps"] = stats.steps;
  j["simulated_time"] = stats.simulated_time;
  j["run_completed"] = stats.completed;
  j["min_robot_separation"] = finite_or_null(stats.min_robot_separation);
  j["robots_with_goal"] = stats.robots_with_goal;
  j["robots_at_goal"] = stats.robots_at_goal;
  std::int64_t violations = 0, hard = 0, inputs = 0;
  nlohmann::json robots = nlohmann::json::array();
  for (const auto& r : stats.robots) {
    violations += r.viability_violations;
    hard += r.hard_violations;
    inputs += r.input_violations;
    robots.push_back(robot_stats_json(r));
  }
  j["robots"] = std::move(robots);
  j["viability_violations"] = violations;
  j["hard_violations"] = hard;
  j["input_violations"] = inputs;
  nlohmann::json intruders = nlohmann::json::array();
  for (const auto& i : stats.intruders) intruders.push_back(intruder_stats_json(i));
  j["intruders"] = std::move(intruders);
  return j;
}

// Runs `built` and writes its outputs; the simulation is used up (freed
// before the summary is built).
RunResult run_built(BuiltScenario&& built, const SpecHead& spec, const RunRequest& request) {
  built.simulation.set_execution({request.threads, request.record_every, request.trajectory});
  const std::vector<ExportFormat> formats = parse_export_formats(request.formats);
  OutputDirectory dir = OutputDirectory::create(request.out, request.force);
  TrajectoryWriter trajectory = dir.open_trajectory();
  EventWriter events = dir.open_events();
  SetsWriter sets = dir.open_sets();
  FolderObserver observer(built.simulation, trajectory, events, sets, built.drawing_box, request.progress);
  for (const auto& w : built.warnings) events.write({0.0, "", "warning", w});
  RunResult result;
  result.stats = built.simulation.run(observer);
  trajectory.close();
  events.close();
  sets.close(built.scene);
  if (request.plot) {
    // The plot is drawn from the files just written, as `viabot plot` would
    // draw it, titled with the scenario's description.
    RunOutput written = read_output_directory(dir.path());
    PlotInput input{std::move(written.trajectory), std::move(written.sets), std::move(written.events),
                    std::move(written.scene), spec.title()};
    write_plot(dir, input);
  }
  if (request.html) {
    // The replay too, from the files just written, titled like the plot.
    ReplayOptions replay;
    replay.title = spec.title();
    replay_output_directory(dir.path(), replay, /*force=*/true);
  }
  if (!formats.empty()) {
    // The exports are made from the files just written, so they hold
    // exactly what the CSV files hold.
    write_exports(dir, read_output_directory(dir.path()), formats);
  }
  const double supervisor_period = built.simulation.options().supervisor_period;
  // Everything the simulation holds goes before the summary's JSON is built
  // beside the stats: for 10⁴ robots, 20 MB beside 35 MB, and the run's
  // last peak of memory.
  { const Simulation finished = std::move(built.simulation); }
  result.summary = summary_json(spec, supervisor_period, result.stats);
  dir.write_summary(result.summary);
  return result;
}

}  // namespace

nlohmann::json summary_json(const io::ScenarioSpec& spec, const Simulation& sim, const RunStats& stats) {
  return summary_json(SpecHead(spec), sim.options().supervisor_period, stats);
}

RunResult run_scenario(const io::ScenarioSpec& spec, const RunRequest& request) {
  BuiltScenario built = build_scenario(spec);
  return run_built(std::move(built), SpecHead(spec), request);
}

RunResult run_scenario(io::ScenarioSpec&& spec, const RunRequest& request) {
  BuiltScenario built = build_scenario(spec);
  const SpecHead head(spec);
  spec = io::ScenarioSpec();  // every part of it freed now
#if defined(__GLIBC__)
  // The spec's many small blocks are free now, and the parser's before
  // them, but glibc keeps such pages mapped: hand them back, so that a
  // long run of a big fleet holds what the simulation needs (circle_10000
  // with --no-trajectory: 34 MB resident through its run, where it held
  // the 153 MB of its loading).
  malloc_trim(0);
#endif
  return run_built(std::move(built), head, request);
}

}  // namespace viabot
