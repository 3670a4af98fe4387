// Whole runs: scenario files (include/viabot/io/scenario.hpp,
// include/viabot/app/*.hpp) and simulations built from objects
// (include/viabot/sim/simulation.hpp).
#include <algorithm>
#include <map>
#include <memory>
#include <optional>

#include "common.hpp"
#include "viabot/app/run_scenario.hpp"
#include "viabot/app/scenario_builder.hpp"
#include "viabot/core/error.hpp"
#include "viabot/io/output_error.hpp"
#include "viabot/io/scenario.hpp"
#include "viabot/sim/avoid_robots_task.hpp"
#include "viabot/sim/follow_task.hpp"
#include "viabot/sim/obstacle_avoidance_task.hpp"
#include "viabot/sim/simulation.hpp"

namespace viabot::python {
namespace {

py::object json_to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}


// The run's counters: robots by name, each with the fields of its
// summary.json entry (robot_stats_json), so that the two never drift apart.
py::dict stats_dict(const RunStats& s) {
  py::dict d;
  d["completed"] = s.completed;
  d["simulated_time"] = s.simulated_time;
  d["steps"] = s.steps;
  d["min_robot_separation"] = s.min_robot_separation;
  py::dict robots;
  for (const RobotStats& r : s.robots) robots[py::str(r.name)] = json_to_python(robot_stats_json(r));
  d["robots"] = robots;
  py::list intruders;
  for (const IntruderStats& i : s.intruders) intruders.append(json_to_python(intruder_stats_json(i)));
  d["intruders"] = intruders;
  return d;
}

template <class T>
py::array_t<T> array_of(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// Collects a run in memory, as columns; converted to numpy at the end.
class CollectingObserver final : public RunObserver {
 public:
  explicit CollectingObserver(int robots) : robots_(static_cast<std::size_t>(robots)) {}

  void on_sample(double t, int robot, const StateVector& q, const InputVector& u, Mode mode,
                 const std::string& behavior) override {
    Columns& c = robots_[static_cast<std::size_t>(robot)];
    c.t.push_back(t);
    c.x.push_back(q[0]);
    c.y.push_back(q[1]);
    c.theta.push_back(q[2]);
    c.v.push_back(u.size() > 0 ? u[0] : 0.0);
    c.w.push_back(u.size() > 1 ? u[1] : 0.0);
    c.mode.push_back(static_cast<std::int8_t>(mode));
    if (c.labels.empty() || c.labels[static_cast<std::size_t>(c.last_label)] != behavior) {
      auto it = std::find(c.labels.begin(), c.labels.end(), behavior);
      if (it == c.labels.end()) it = c.labels.insert(c.labels.end(), behavior);
      c.last_label = static_cast<std::int32_t>(it - c.labels.begin());
    }
    c.label.push_back(c.last_label);
  }
  void on_event(double t, int robot, std::string_view kind, const std::string& detail) override {
    events_.push_back({t, robot, std::string(kind), detail});
  }
  void on_set(double t, int robot, const std::string& behavior, std::string_view role, const Polytope& set) override {
    sets_.push_back({t, robot, behavior, std::string(role), set});
  }

  py::dict to_python(const std::function<std::string(int)>& name_of) const {
    py::dict robots;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const Columns& c = robots_[i];
      py::dict r;
      r["t"] = array_of(c.t);
      r["x"] = array_of(c.x);
      r["y"] = array_of(c.y);
      r["theta"] = array_of(c.theta);
      r["v"] = array_of(c.v);
      r["w"] = array_of(c.w);
      r["mode"] = array_of(c.mode);
      r["behavior_index"] = array_of(c.label);
      r["behavior_labels"] = c.labels;
      robots[py::str(name_of(static_cast<int>(i)))] = r;
    }
    py::dict events;
    std::vector<double> et;
    py::list robot, kind, detail;
    for (const auto& e : events_) {
      et.push_back(e.t);
      robot.append(e.robot >= 0 ? name_of(e.robot) : std::string());
      kind.append(e.kind);
      detail.append(e.detail);
    }
    events["t"] = array_of(et);
    events["robot"] = robot;
    events["kind"] = kind;
    events["detail"] = detail;
    py::list sets;
    for (const auto& s : sets_) {
      py::dict d;
      d["t"] = s.t;
      d["robot"] = name_of(s.robot);
      d["behavior"] = s.behavior;
      d["role"] = s.role;
      d["set"] = s.set;
      sets.append(d);
    }
    py::dict out;
    out["robots"] = robots;
    out["events"] = events;
    out["sets"] = sets;
    return out;
  }

 private:
  struct Columns {
    std::vector<double> t, x, y, theta, v, w;
    std::vector<std::int8_t> mode;
    std::vector<std::int32_t> label;
    std::vector<std::string> labels;
    std::int32_t last_label = 0;
  };
  struct Event {
    double t;
    int robot;
    std::string kind, detail;
  };
  struct Set {
    double t;
    int robot;
    std::string behavior, role;
    Polytope set;
  };
  std::vector<Columns> robots_;
  std::vector<Event> events_;
  std::vector<Set> sets_;
};

py::dict run_in_memory(Simulation& sim, const std::vector<std::string>& warnings,
                       const io::ScenarioSpec* spec = nullptr) {
  CollectingObserver observer(sim.robot_count());
  RunStats stats;
  {
    py::gil_scoped_release nogil;
    stats = sim.run(observer);
  }
  py::dict out = observer.to_python([&sim](int i) { return std::string(sim.robot_name(i)); });
  out["stats"] = stats_dict(stats);
  out["warnings"] = warnings;
  // The content of the output folder's summary.json, for scenario runs.
  out["summary"] = spec ? json_to_python(summary_json(*spec, sim, stats)) : py::object(py::none());
  return out;
}

// A scenario's file name with a NUL: a ScenarioError at that file, as for a
// file that cannot be read.
const std::string& scenario_file_argument(const std::string& file, const char* what) {
  if (std::string refusal = nul_in_path(file, what); !refusal.empty()) throw io::ScenarioError({file, 0, 0}, refusal);
  return file;
}

io::LoadOptions load_options(std::optional<std::int64_t> max_samples, std::optional<std::int64_t> max_robots,
                             std::optional<std::int64_t> max_facets, std::optional<std::int64_t> max_output_bytes,
                             const std::string& base_directory) {
  io::LoadOptions o;
  o.max_samples = max_samples;
  o.max_robots = max_robots;
  o.max_facets = max_facets;
  o.max_output_bytes = max_output_bytes;
  o.base_directory = base_directory;
  return o;
}

// A Simulation assembled from Python objects; run once.
class PySimulation {
 public:
  PySimulation(SimulationOptions options, World world) : sim_(std::move(world), options) {}

  int add_robot(std::string name, std::shared_ptr<RobotModel> model, const Array& start, const Behavior& behavior,
                std::optional<double> avoid_obstacles, const std::optional<py::object>& avoid_robots,
                const std::optional<py::dict>& follow) {
    if (!model) throw InputError("Simulation.add_robot: robot '" + name + "' needs a model");
    RobotSetup s;
    s.name = std::move(name);
    s.start = to_state(start, "Simulation.add_robot: start", model->state_size());
    s.model = std::move(model);
    s.behavior = behavior;
    if (avoid_obstacles) {
      const World& w = sim_.world();
      s.tasks.push_back(std::make_unique<ObstacleAvoidanceTask>(w.point_obstacles, w.polygon_obstacles,
                                                                *avoid_obstacles));
    }
    if (avoid_robots) s.tasks.push_back(avoid_robots_task(*avoid_robots, s.name));
    if (follow) {
      const py::dict& f = *follow;
      for (const auto& item : f) {
        const std::string key = py::str(item.first);
        if (key != "leader" && key != "offset" && key != "set" && key != "delay" && key != "heading_gain") {
          throw InputError("Simulation.add_robot: robot '" + s.name + "': follow has an unknown key '" + key +
                           "'; allowed: leader, offset, set, delay, heading_gain");
        }
      }
      if (!f.contains("leader") || !f.contains("offset") || !f.contains("set")) {
        throw InputError("Simulation.add_robot: robot '" + s.name + "': follow needs leader, offset and set");
      }
      const std::string who = "Simulation.add_robot: robot '" + s.name + "': follow";
      const std::string leader =
          cast_argument<std::string>(f["leader"], who + "['leader']", "the name of a robot (a str)");
      const int li = sim_.robot_index(leader);
      if (li < 0) {
        throw InputError("Simulation.add_robot: robot '" + s.name + "' follows '" + leader +
                         "', which is not a robot added before it");
      }
      const double delay = f.contains("delay") ? cast_argument<double>(f["delay"], who + "['delay']", "a number") : 0.0;
      const double gain =
          f.contains("heading_gain") ? cast_argument<double>(f["heading_gain"], who + "['heading_gain']", "a number")
                                     : 1.0;
      const std::string offset_name = who + "['offset']";
      const Array offset = Array::ensure(f["offset"]);
      if (!offset) {
        throw InputError(offset_name + " must be (x, y), two numbers (got " + describe_value(f["offset"]) + ")");
      }
      const Vector2 slot_offset = to_vector2(offset, offset_name.c_str());
      const Polytope slot = cast_argument<Polytope>(f["set"], who + "['set']", "a Polytope");
      s.tasks.push_back(std::make_unique<FollowTask>(li, slot_offset, slot, delay, gain));
    }
    return sim_.add_robot(std::move(s));
  }

  // avoid_robots=(radius, range) or a dict with radius and range and the
  // optional liveness gains; the defaults are the task's own, and the task
  // checks the values.
  static std::unique_ptr<AvoidRobotsTask> avoid_robots_task(const py::object& spec, const std::string& robot) {
    const std::string who = "Simulation.add_robot: robot '" + robot + "': avoid_robots";
    double a[5] = {0.0, 0.0, AvoidRobotsTask::kDefaultPassGain, AvoidRobotsTask::kDefaultYieldGain,
                   AvoidRobotsTask::kDefaultSlideSpeed};
    static const char* const kKeys[5] = {"radius", "range", "pass_gain", "yield_gain", "slide_speed"};
    try {
      if (py::isinstance<py::dict>(spec)) {
        const py::dict d = spec.cast<py::dict>();
        for (const auto& item : d) {
          const std::string key = py::str(item.first);
          if (std::find_if(std::begin(kKeys), std::end(kKeys), [&](const char* k) { return key == k; }) ==
              std::end(kKeys)) {
            throw InputError(who + " has an unknown key '" + key +
                             "'; allowed: radius, range, pass_gain, yield_gain, slide_speed");
          }
        }
        for (int k = 0; k < 5; ++k) {
          if (d.contains(kKeys[k])) {
            a[k] = d[kKeys[k]].cast<double>();
          } else if (k < 2) {
            throw InputError(who + " needs '" + kKeys[k] + "'");
          }
        }
      } else {
        const auto pair = spec.cast<std::vector<double>>();
        if (pair.size() != 2) {
          throw InputError(who + " must be (radius, range) or a dict (got " + std::to_string(pair.size()) +
                           " numbers)");
        }
        a[0] = pair[0];
        a[1] = pair[1];
      }
    } catch (const py::cast_error&) {
      throw InputError(who + " must be (radius, range) or a dict of numbers");
    }
    try {
      return std::make_unique<AvoidRobotsTask>(a[0], a[1], a[2], a[3], a[4]);
    } catch (const InputError& e) {
      throw InputError("Simulation.add_robot: robot '" + robot + "': " + e.what());
    }
  }

  py::dict run() {
    if (ran_) throw InputError("Simulation.run: a simulation runs once; build a new one to run again");
    ran_ = true;
    return run_in_memory(sim_, {});
  }
  Simulation& sim() { return sim_; }

 private:
  Simulation sim_;
  bool ran_ = false;
};

}  // namespace

void bind_sim(py::module_& m) {
  py::class_<io::ScenarioSpec>(m, "Scenario", R"doc(
A validated scenario (C++ io::ScenarioSpec): every number finite and in its
documented range, every name defined, every composition non-empty, the run
within its resource limits. Made by load_scenario() / parse_scenario();
run by run_scenario().)doc")
      .def_readonly("file", &io::ScenarioSpec::file)
      .def_readonly("description", &io::ScenarioSpec::description)
      .def_readonly("dt", &io::ScenarioSpec::dt, "Control period [s].")
      .def_readonly("duration", &io::ScenarioSpec::duration, "[s]")
      .def_readonly("seed", &io::ScenarioSpec::seed)
      .def_readonly("supervisor_period", &io::ScenarioSpec::supervisor_period, "[s]")
      .def_readonly("samples_per_robot", &io::ScenarioSpec::samples_per_robot)
      .def_property_readonly("robots",
                             [](const io::ScenarioSpec& s) {
                               std::vector<std::string> names;
                               for (const auto& r : s.robots) names.push_back(r.name);
                               return names;
                             },
                             "Robot names, in file order.")
      .def_property_readonly("sets",
                             [](const io::ScenarioSpec& s) {
                               py::dict d;
                               for (const auto& set : s.sets) d[py::str(set.name)] = set.polytope;
                               return d;
                             },
                             "The named sets, as Polytopes.")
      .def_property_readonly("warnings",
                             [](const io::ScenarioSpec& s) {
                               std::vector<std::string> w;
                               for (const auto& x : s.warnings) w.push_back(x.to_string());
                               return w;
                             })
      .def("__repr__", [](const io::ScenarioSpec& s) { return "<viabot Scenario '" + s.file + "'>"; });

  m.def(
      "load_scenario",
      [](const std::string& path, std::optional<std::int64_t> max_samples, std::optional<std::int64_t> max_robots,
         std::optional<std::int64_t> max_facets, std::optional<std::int64_t> max_output_bytes) {
        return io::load_scenario_file(scenario_file_argument(path, "the path"),
                                      load_options(max_samples, max_robots, max_facets, max_output_bytes, ""));
      },
      py::arg("path"), py::kw_only(), py::arg("max_samples") = py::none(), py::arg("max_robots") = py::none(),
      py::arg("max_facets") = py::none(), py::arg("max_output_bytes") = py::none(),
      "Reads and validates a scenario file (docs/scenarios.md). Raises ScenarioError 'FILE:LINE:COLUMN: what is "
      "wrong; what is allowed' for the first fault, also for a file that cannot be read or a path with a NUL "
      "character. The max_* arguments override the file's limits.");
  m.def(
      "parse_scenario",
      [](const std::string& text, const std::string& file_name, std::optional<std::int64_t> max_samples,
         std::optional<std::int64_t> max_robots, std::optional<std::int64_t> max_facets,
         std::optional<std::int64_t> max_output_bytes, const std::string& base_directory) {
        return io::parse_scenario(text, scenario_file_argument(file_name, "the file_name"),
                                  load_options(max_samples, max_robots, max_facets, max_output_bytes,
                                               path_argument(base_directory, "parse_scenario: base_directory")));
      },
      py::arg("text"), py::arg("file_name") = "<string>", py::kw_only(), py::arg("max_samples") = py::none(),
      py::arg("max_robots") = py::none(), py::arg("max_facets") = py::none(),
      py::arg("max_output_bytes") = py::none(), py::arg("base_directory") = "",
      "Validates scenario text; file_name is used in messages and to resolve relative trajectory files (unless "
      "base_directory is given). A file_name with a NUL character raises ScenarioError, a base_directory with one "
      "InputError.");

  m.def(
      "_run_scenario_in_memory",
      [](const io::ScenarioSpec& spec) {
        BuiltScenario built = build_scenario(spec);
        py::dict out = run_in_memory(built.simulation, built.warnings, &spec);
        out["drawing_box"] = py::make_tuple(built.drawing_box.x_min, built.drawing_box.y_min,
                                            built.drawing_box.x_max, built.drawing_box.y_max);
        return out;
      },
      py::arg("spec"));
  m.def(
      "_run_scenario_to_folder",
      [](const io::ScenarioSpec& spec, const std::string& out, bool force, bool plot) {
        RunRequest request;
        if (std::string refusal = nul_in_path(out, "run_scenario: the output folder out"); !refusal.empty()) {
          throw OutputError(refusal);
        }
        request.out = out;
        request.force = force;
        request.plot = plot;
        RunResult r;
        {
          py::gil_scoped_release nogil;
          r = run_scenario(spec, request);
        }
        py::dict d;
        d["stats"] = stats_dict(r.stats);
        d["summary"] = json_to_python(r.summary);
        return d;
      },
      py::arg("spec"), py::arg("out"), py::arg("force") = false, py::arg("plot") = false);

  py::class_<PySimulation>(m, "_Simulation")
      .def(py::init([](double dt, double duration, double supervisor_period, std::uint64_t seed, double stuck_time,
                       double rest_speed, bool remedy, double viability_tolerance,
                       const std::vector<std::array<double, 3>>& point_obstacles,
                       const std::vector<std::pair<Array, double>>& polygon_obstacles) {
             SimulationOptions o;
             o.dt = dt;
             o.duration = duration;
             o.supervisor_period = supervisor_period;
             o.seed = seed;
             o.automaton.stuck_time = stuck_time;
             o.automaton.rest_speed = rest_speed;
             o.remedy.enabled = remedy;
             o.viability_tolerance = viability_tolerance;
             World w;
             for (const auto& p : point_obstacles) w.point_obstacles.push_back({Vector2(p[0], p[1]), p[2]});
             for (const auto& [verts, d] : polygon_obstacles) {
               const auto v = to_matrix(verts, "Simulation: polygon obstacle vertices", 2);
               std::vector<Vector2> pts;
               for (Eigen::Index i = 0; i < v.rows(); ++i) pts.emplace_back(v(i, 0), v(i, 1));
               w.polygon_obstacles.push_back(ConvexObstacle::from_points(pts, d));
             }
             return std::make_unique<PySimulation>(o, std::move(w));
           }),
           py::arg("dt"), py::arg("duration"), py::arg("supervisor_period"), py::arg("seed"), py::arg("stuck_time"),
           py::arg("rest_speed"), py::arg("remedy"), py::arg("viability_tolerance"), py::arg("point_obstacles"),
           py::arg("polygon_obstacles"))
      .def("add_robot", &PySimulation::add_robot, py::arg("name"), py::arg("model"), py::arg("start"),
           py::arg("behavior"), py::arg("avoid_obstacles") = py::none(), py::arg("avoid_robots") = py::none(),
           py::arg("follow") = py::none())
      .def("run", &PySimulation::run)
      .def(
          "_set_threads",
          [](PySimulation& s, int threads, int min_robots_per_thread) {
            ExecutionOptions e = s.sim().execution();
            e.threads = threads;
            e.min_robots_per_thread = min_robots_per_thread;
            e.validate();
            s.sim().set_execution(e);
          },
          py::arg("threads"), py::arg("min_robots_per_thread"),
          "For the tests: step the robots on `threads` threads (ExecutionOptions), so that Python callbacks run "
          "on C++ worker threads with the GIL released.")
      .def_property_readonly("robot_count", [](PySimulation& s) { return s.sim().robot_count(); })
      .def("robot_index", [](PySimulation& s, const std::string& n) { return s.sim().robot_index(n); });
}

}  // namespace viabot::python
