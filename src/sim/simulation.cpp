#include "viabot/sim/simulation.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <deque>
#include <exception>
#include <typeinfo>
#include <functional>
#include <sstream>
#include <string_view>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"
#include "viabot/sim/avoid_robots_task.hpp"
#include "viabot/sim/intercept_task.hpp"
#include "viabot/sim/neighbor_grid.hpp"
#include "viabot/sim/obstacle_avoidance_task.hpp"
#include "viabot/sim/path_clearance.hpp"
#include "name_index.hpp"
#include "worker_pool.hpp"

namespace viabot {
namespace {

constexpr int kSubSamples = 4;  // instants checked inside every interval
constexpr double kMaxSamples = 1e15;  // below 2^53: counts and k·dt stay exact
constexpr int kPathPoints = kSubSamples + 1;  // the sample and the sub-samples
constexpr std::size_t kBruteForceRobots = 64;  // up to this many, every pair is checked
// Robots per block when several threads share a step: small enough that the
// last block of a phase keeps a core waiting only a few microseconds, large
// enough that claiming one (an atomic add) costs nothing beside its work.
constexpr std::size_t kBlockRobots = 16;

bool is_multiple(double value, double unit) {
  const double ratio = value / unit;
  return std::abs(ratio - std::round(ratio)) <= 1e-9 * std::max(1.0, ratio);
}

// Largest excess of the held motion over max(bᵢ, aᵢ·x(0)) for the facets of
// `set` that lie within `reach` of the start, at the sub-sampled positions.
// Inlined: a free robot's sets (the whole plane) have no facet, and the call
// cost more than the empty loop.
[[gnu::always_inline]] inline double interval_excess(const Polytope& set, const Vector2& x0,
                                                     std::span<const Vector2> path, double reach) {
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

// Is p inside the convex hull of `points` (closed)? The hull is built in
// `hull`, whose buffer the run keeps.
bool inside_hull(std::span<const Vector2> points, const Vector2& p, Polytope& hull) {
  if (points.size() < 3) return false;
  try {
    hull.assign_convex_hull(points);
    return hull.max_violation(p) <= 0.0;
  } catch (const GeometryError&) {
    return false;  // collinear interceptors enclose nothing
  }
}

// Rethrows the exception in flight with the robot and the instant in front
// of its message, when it is one of the computing layers' (geometry, model,
// behavior, input): an error inside a run (a moving set pushed beyond the
// coordinate range, a user's profile that returned a NaN) then says where
// it happened. It keeps its type. Anything else, such as an observer's
// output error (a full disk), passes unchanged.
[[noreturn]] void rethrow_for_robot(std::string_view robot, double t, const char* phase) {
  try {
    throw;
  } catch (const Error& e) {
    const std::string text = "robot '" + std::string(robot) + "' at t = " + format_value(t) + " s (" + phase + "): " + e.what();
    const std::type_info& type = typeid(e);
    if (type == typeid(GeometryError)) throw GeometryError(text);
    if (type == typeid(ModelError)) throw ModelError(text);
    if (type == typeid(BehaviorError)) throw BehaviorError(text);
    if (type == typeid(InputError)) throw InputError(text);
    throw;
  }
}

// A robot's supervisor tasks, contiguous for the loops over them: a single
// task (a fleet robot's robot avoidance) is kept in the list itself, more
// in a vector of their own. 16 bytes in the record, and no heap block for
// one task (a vector of one pointer is 24 bytes and a 32-byte block).
class TaskList {
 public:
  using Task = std::unique_ptr<SupervisorTask>;
  TaskList() = default;
  explicit TaskList(std::vector<Task>&& tasks) {
    if (tasks.size() == 1 && tasks.front() != nullptr) {
      one_ = std::move(tasks.front());
    } else if (!tasks.empty()) {
      many_ = std::make_unique<std::vector<Task>>(std::move(tasks));
    }
  }
  std::size_t size() const { return one_ != nullptr ? 1 : many_ != nullptr ? many_->size() : 0; }
  bool empty() const { return size() == 0; }
  Task* begin() { return one_ != nullptr ? &one_ : many_ != nullptr ? many_->data() : nullptr; }
  Task* end() { return begin() + size(); }
  const Task* begin() const { return one_ != nullptr ? &one_ : many_ != nullptr ? many_->data() : nullptr; }
  const Task* end() const { return begin() + size(); }
  Task& operator[](std::size_t k) { return begin()[k]; }

 private:
  Task one_;  // the only task, if there is one; else null
  std::unique_ptr<std::vector<Task>> many_;  // else the tasks, if there are any
};

// What one block of robots reports, in the order it reports it. Direct mode forwards
// to the observer at once (one thread); buffered mode keeps the calls until
// flush(), which replays them in order.
class alignas(64) Sink {
 public:
  void set_direct(RunObserver* observer) { direct_ = observer; }

  void sample(double t, int robot, const StateVector& q, const InputVector& u, Mode mode,
              const std::string* label) {
    if (direct_ != nullptr) return direct_->on_sample(t, robot, q, u, mode, *label);
    order_.push_back({Kind::kSample, samples_.size()});
    samples_.push_back({t, robot, q, u, mode, label});
  }
  void event(double t, int robot, std::string_view kind, const std::string& detail) {
    if (direct_ != nullptr) return direct_->on_event(t, robot, kind, detail);
    order_.push_back({Kind::kEvent, events_.size()});
    events_.push_back({t, robot, std::string(kind), detail});
  }
  void set(double t, int robot, const std::string& behavior, std::string_view role, const Polytope& set) {
    if (direct_ != nullptr) return direct_->on_set(t, robot, behavior, role, set);
    order_.push_back({Kind::kSet, sets_.size()});
    sets_.push_back({t, robot, behavior, std::string(role), set});
  }
  /// Whether prepare() would have anything to do.
  bool has_records_to_prepare() const { return !samples_.empty() || !sets_.empty(); }
  /// The observer's prepare_sample() and prepare_set() for the kept
  /// records, into this block's text (RunObserver::prepares()); on a worker
  /// thread, beside other blocks' sinks.
  void prepare(const RunObserver& observer) {
    text_.clear();
    auto keep = [this](bool prepared, std::size_t begin, Prepared& into) {
      if (!prepared) text_.resize(begin);  // the contract says nothing was appended; make sure
      into = prepared ? Prepared{begin, text_.size(), true} : Prepared{};
    };
    for (SampleRecord& s : samples_) {
      const std::size_t begin = text_.size();
      keep(observer.prepare_sample(s.t, s.robot, s.q, s.u, s.mode, *s.label, text_), begin, s.prepared);
    }
    for (SetRecord& s : sets_) {
      const std::size_t begin = text_.size();
      keep(observer.prepare_set(s.t, s.robot, s.behavior, s.role, s.set, text_), begin, s.prepared);
    }
  }
  void flush(RunObserver& observer) {
    for (const Entry& e : order_) {
      switch (e.kind) {
        case Kind::kSample: {
          const SampleRecord& s = samples_[e.index];
          if (s.prepared.done()) {
            observer.on_prepared_sample(s.prepared.in(text_));
          } else {
            observer.on_sample(s.t, s.robot, s.q, s.u, s.mode, *s.label);
          }
          break;
        }
        case Kind::kEvent: {
          const EventRecord& s = events_[e.index];
          observer.on_event(s.t, s.robot, s.kind, s.detail);
          break;
        }
        case Kind::kSet: {
          const SetRecord& s = sets_[e.index];
          if (s.prepared.done()) {
            observer.on_prepared_set(s.prepared.in(text_));
          } else {
            observer.on_set(s.t, s.robot, s.behavior, s.role, s.set);
          }
          break;
        }
      }
    }
    order_.clear();
    samples_.clear();
    events_.clear();
    sets_.clear();
    text_.clear();
  }
  /// Gives the buffers' memory back (swapped with empty ones: clear() and
  /// assigning {} keep the capacity).
  void release() {
    std::vector<Entry>().swap(order_);
    std::vector<SampleRecord>().swap(samples_);
    std::vector<EventRecord>().swap(events_);
    std::vector<SetRecord>().swap(sets_);
    std::string().swap(text_);
  }

 private:
  enum class Kind : std::uint8_t { kSample, kEvent, kSet };
  struct Entry {
    Kind kind;
    std::size_t index;
  };
  // A record's prepared bytes, [begin, end) of text_, if it was prepared.
  struct Prepared {
    std::size_t begin = 0, end = 0;
    bool prepared = false;
    bool done() const { return prepared; }
    std::string_view in(const std::string& text) const { return std::string_view(text).substr(begin, end - begin); }
  };
  struct SampleRecord {
    double t;
    int robot;
    StateVector q;
    InputVector u;
    Mode mode;
    const std::string* label;
    Prepared prepared = {};
  };
  struct EventRecord {
    double t;
    int robot;
    std::string kind, detail;
  };
  struct SetRecord {
    double t;
    int robot;
    std::string behavior, role;
    Polytope set;
    Prepared prepared = {};
  };
  RunObserver* direct_ = nullptr;
  std::string text_;  // the prepared records, one after another
  std::vector<Entry> order_;
  std::vector<SampleRecord> samples_;
  std::vector<EventRecord> events_;
  std::vector<SetRecord> sets_;
};

}  // namespace

void ExecutionOptions::validate() const {
  if (threads < 1 || threads > 1024) {
    throw InputError("simulation: threads must be an integer in [1, 1024] (got " + std::to_string(threads) + ")");
  }
  if (record_every < 1) {
    throw InputError("simulation: record_every must be an integer >= 1 (got " + std::to_string(record_every) + ")");
  }
  if (min_robots_per_thread < 1) {
    throw InputError("simulation: min_robots_per_thread must be an integer >= 1 (got " +
                     std::to_string(min_robots_per_thread) + ")");
  }
}

void SimulationOptions::validate() const {
  auto positive = [](double v, const char* what, const char* unit) {
    if (!(v > 0) || !std::isfinite(v)) {
      throw InputError(std::string("simulation: ") + what + " must be a finite number > 0 " + unit + " (got " +
                       format_value(v) + ")");
    }
  };
  positive(dt, "dt", "s");
  positive(duration, "duration", "s");
  // The samples are counted in 64-bit integers and their times computed as
  // k·dt: past 2^53 samples neither is exact (at 1e19 the count overflowed
  // into a negative number of steps of a "completed" run).
  if (!(duration / dt <= kMaxSamples)) {
    throw InputError("simulation: duration / dt = " + format_value(duration / dt) + " samples (duration " +
                     format_value(duration) + " s, dt " + format_value(dt) + " s); allowed: at most 1e15");
  }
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
  positive(deadlock.time, "deadlock time", "s");
  if (!(deadlock.goal_tolerance >= 0) || !std::isfinite(deadlock.goal_tolerance)) {
    throw InputError("simulation: deadlock goal_tolerance must be a finite number >= 0 m (got " +
                     format_value(deadlock.goal_tolerance) + ")");
  }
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

struct Simulation::Impl {
  // What a few robots need and most do not: the obstacles they avoid and
  // their clearances, a task's label, and a remedy's set. Kept apart, so
  // that a fleet's records stay small (one pointer each, allocated for a
  // robot with obstacles, at its first task label or at its first remedy).
  struct Extras {
    std::vector<DiskObstacle> points;  // every obstacle it avoids
    std::vector<ConvexObstacle> polygons;
    std::vector<ObstacleClearance> measured;  // RobotStats::clearances: the points', then the polygons'
    std::string label;                   // the last label a task gave (Robot::label())
    std::optional<Polytope> remedy_set;  // the remedy's octagon, from its first remedy on
    double remedy_until = -1.0;          // the end of the remedy in force (Robot::in_remedy)
  };

  // A robot's counters during the run, RobotStats at its end (stats_of()),
  // without what every robot has alike or few robots have: the samples
  // (every robot has one per step of the run) and the clearances (in
  // Clearances) and the name (in Impl::names_); a time not yet reached is
  // a NaN (the times reached are finite). 104 bytes instead of 184 per robot
  // of a fleet.
  struct Counters {
    static constexpr double kNotYet = std::numeric_limits<double>::quiet_NaN();
    double time_to_enter = kNotYet;
    double time_to_goal = kNotYet;
    std::int64_t viability_violations = 0;
    std::int64_t hard_violations = 0;
    std::int64_t input_violations = 0;
    std::int64_t samples_viable = 0;
    double max_viability_exit = 0.0;
    double max_hard_exit = 0.0;
    double min_robot_distance = std::numeric_limits<double>::infinity();
    double path_length = 0.0;
    int entries = 0;
    int exits = 0;
    int stuck_events = 0;
    int remedies = 0;
    int deadlock_events = 0;
    bool has_goal = false;
    static bool reached(double time) { return !std::isnan(time); }
  };

  // Members in the order of their alignment, flags together. Its name is
  // Impl::name(i); its state is its snapshot's q (snapshots_[i].q, the one
  // copy: the supervisor reads it there, and the step moves it there), and
  // its model the automaton's (the Impl's models_ keep them alive).
  struct Robot {
    Robot(const RobotModel& model, const Behavior& behavior, double dt, const AutomatonOptions& options)
        : automaton(model, behavior, dt, options) {}
    const RobotModel& model() const { return automaton.model(); }

    // In the record, not behind a pointer: no heap block of its own, whose
    // chunk header and pointer cost 24 bytes per robot of a fleet.
    BehaviorAutomaton automaton;
    // The fixed part of its behavior (RobotSetup::behavior), in bases_:
    // robots added one after another with the same fixed part, whole-plane
    // sets and no profile of its own (see add_robot()) share one.
    const Behavior* base_ = nullptr;
    const Behavior& base() const { return *base_; }
    TaskList tasks;
    std::unique_ptr<Extras> extras;  // only with obstacles to avoid, or from its first remedy on
    // Deadlock detection (DeadlockOptions).
    double best_goal_distance = std::numeric_limits<double>::infinity();
    double last_progress = 0.0;
    Counters stats;
    // Where the constant is in the automaton's profile, when that is
    // base.profile + a constant (automaton_has_base): then only that term
    // is rewritten (VelocityProfile::replace_added_constant), or removed to
    // give base back. A term's index: 32 bits.
    std::uint32_t automaton_constant = 0;
    // The StepStatus bits that update_sets() returned last (kEmptySet and
    // kThinSet, which fit in 8 bits).
    std::uint8_t set_status = 0;
    // The flags, one bit each: with set_status in a byte, the record is 528
    // bytes, not 544 (a fleet has one record per robot).
    bool applied : 1 = false;
    bool profile_is_base : 1 = true;   // the automaton's profile is base.profile
    bool applied_is_base : 1 = false;  // applied_soft/hard() equal base.soft_set/hard_set
    bool automaton_has_base : 1 = false;
    // base.profile is kept only in the automaton's profile (which is base
    // or base + a constant), and base.profile itself is empty: see
    // add_robot().
    bool base_profile_in_automaton : 1 = false;
    bool outside_window : 1 = false;
    // A set changed while output was not being recorded: reported at the
    // next recorded sample, with the time it was set (pending_set_times_).
    bool soft_pending : 1 = false;
    bool hard_pending : 1 = false;
    bool deadlock_reported : 1 = false;
    // Its only task is robot avoidance (avoidance()): composed in place.
    bool avoids_only : 1 = false;
    // A remedy is in force, until extras->remedy_until, or has just ended
    // (supervise_composed() then reports it).
    bool in_remedy : 1 = false;
    bool label_is_tasks : 1 = false;  // label() is extras->label
    // Its goal, when stats.has_goal: the first go_to term of its fixed
    // profile, read where that profile is kept (not copied into every
    // record): in base, or in the automaton's profile, which holds base's
    // terms in their order (and perhaps a constant) when
    // base_profile_in_automaton.
    Vector2 goal() const {
      const VelocityProfile& fixed = base_profile_in_automaton ? automaton.behavior().profile : base().profile;
      for (const auto& term : fixed.terms()) {
        if (term.kind == VelocityProfile::Kind::kGoTo) return term.goal;
      }
      VIABOT_ASSERT(false, "a robot with a goal has a go_to term in its fixed profile");
      return Vector2::Zero();
    }
    // The behavior column's text: its fixed behavior's name, or the last
    // label a task gave, copied into extras->label (whose buffer stays).
    const std::string& label() const { return label_is_tasks ? extras->label : base().name; }
    AvoidRobotsTask& avoidance() const { return static_cast<AvoidRobotsTask&>(*tasks.begin()[0]); }
    // The sets in force: the automaton's, the one copy kept (once applied;
    // before, its behavior's own).
    const Polytope& applied_soft() const { return automaton.behavior().soft_set; }
    const Polytope& applied_hard() const { return automaton.behavior().hard_set; }
  };

  // The supervisor's view for one block: its own `self`, its own sink.
  // One cache line or more each, like the sinks: blocks on different
  // threads write their own views (the profile scratch) at every robot.
  struct alignas(64) BlockView final : SupervisorView {
    const Impl* impl = nullptr;
    Sink* sink = nullptr;
    int self_index = 0;
    double time() const override { return impl->now_; }
    int self() const override { return self_index; }
    const World& world() const override { return impl->world_; }
    std::span<const RobotSnapshot> robots() const override { return impl->snapshots_; }
    std::uint64_t seed() const override { return impl->options_.seed; }
    void event(std::string_view kind, std::string detail) const override {
      sink->event(impl->now_, self_index, kind, detail);
    }
    const RobotSnapshot& delayed(int j, double delay) const override { return impl->delayed(j, delay); }
    void set_self_heading_memo(SinCosMemo& memo) { self_heading_memo_ = &memo; }
    StateVector profile;  // scratch of the composition
    // Scratch of supervise_avoiding(): a robot's avoidance rows, as a list
    // and as a set, and their intersection with a fixed hard set.
    std::vector<Eigen::Vector3d> avoidance_row_list;
    Polytope avoidance_rows{2}, composed_hard{2};
    // Scratch of supervise_robot(): the composed sets, the spare that two
    // parts are met in, each task's output (by its index in the robot's
    // list) and the profiles to add.
    Polytope soft{2}, hard{2}, met{2};
    std::vector<TaskOutput> outputs;
    std::vector<const VelocityProfile*> profiles;
  };

  World world_;
  SimulationOptions options_;
  ExecutionOptions execution_;
  // The robots' models, each once in a row of robots that share it; the
  // automata point to them, so they are declared before robots_ (and
  // destroyed after).
  std::vector<std::shared_ptr<const RobotModel>> models_;
  // The robots' fixed behaviors (Robot::base_), where their addresses stay.
  std::deque<Behavior> bases_;
  std::vector<Robot> robots_;
  // The robots' names, one after another: robot i's is
  // names_[name_ends_[i − 1], name_ends_[i]) (from 0 for robot 0). A few
  // bytes and an offset per robot, where a std::string in every record was
  // 32 bytes.
  std::string names_;
  std::vector<std::uint32_t> name_ends_;
  std::string_view name(std::size_t i) const {
    const std::uint32_t begin = i == 0 ? 0 : name_ends_[i - 1];
    return std::string_view(names_).substr(begin, name_ends_[i] - begin);
  }
  // Name → index, so that adding N robots checks names in O(N), not O(N²).
  NameIndex index_of_;
  auto name_of() const {
    return [this](int i) -> std::string_view { return name(static_cast<std::size_t>(i)); };
  }
  std::vector<RobotSnapshot> snapshots_;
  // Snapshots at past supervisor instants, for delayed links: entries
  // [0, history_count_) in time order; the ones beyond are spare buffers,
  // reused so that keeping the history allocates nothing once grown.
  std::vector<std::pair<double, std::vector<RobotSnapshot>>> history_;
  std::size_t history_count_ = 0;
  double max_delay_ = 0.0;
  double now_ = 0.0;
  bool ran_ = false;
  bool record_trajectory_ = true;
  // Per robot, the times at which its soft and hard sets changed while
  // output was not being recorded (Robot::soft_pending, hard_pending). Only
  // a run that records every few steps has such instants: sized in run()
  // for it alone, instead of 16 bytes in every record.
  std::vector<std::array<double, 2>> pending_set_times_;

  // Per-step fleet data, laid out for the loops that read them.
  std::vector<Vector2> positions_;  // x_i(t_k), what the grid is built over
  std::vector<Vector2> paths_;      // kPathPoints per robot: x_i at t_k + m·dt/kSubSamples
  NeighborLists lists_;  // within cutoff_ at t_k, shared by avoidance and separation
  double cutoff_ = 10.0;
  double fastest_step_ = 0.0;  // the largest max_speed()·dt among the robots [m]
  std::vector<Sink> sinks_;
  std::vector<BlockView> views_;
  std::vector<double> block_min_;
  // Per block: whether every robot's position at the next instant keeps its
  // neighbour candidates (NeighborLists::keeps), found where it moved.
  std::vector<char> block_kept_;

  // A robot's fixed behavior, kept in bases_: the last one kept, if it is
  // the same and has whole-plane sets and no profile (the same bits: its
  // name, the sets' scale and the window's ends), else a new one. A
  // fleet's robots whose profiles live in their automata then share one,
  // instead of 152 bytes each.
  const Behavior& keep_base(Behavior&& b) {
    auto bare = [](const Behavior& x) {
      return x.profile.is_zero() && x.soft_set.is_whole_space() && x.hard_set.is_whole_space();
    };
    auto same_bits = [](double u, double v) {
      return std::bit_cast<std::uint64_t>(u) == std::bit_cast<std::uint64_t>(v);
    };
    if (!bases_.empty() && bare(b) && bare(bases_.back())) {
      const Behavior& last = bases_.back();
      if (b.name == last.name && b.soft_set.dim() == last.soft_set.dim() &&
          b.hard_set.dim() == last.hard_set.dim() && same_bits(b.soft_set.scale(), last.soft_set.scale()) &&
          same_bits(b.hard_set.scale(), last.hard_set.scale()) && same_bits(b.window.t0, last.window.t0) &&
          same_bits(b.window.t1, last.window.t1)) {
        return last;
      }
    }
    return bases_.emplace_back(std::move(b));
  }

  // The robot's RobotStats, after a run of `steps` steps.
  RobotStats stats_of(std::size_t i, std::int64_t steps) const {
    const Robot& r = robots_[i];
    const Counters& c = r.stats;
    RobotStats st;
    st.name = name(i);
    if (Counters::reached(c.time_to_enter)) st.time_to_enter = c.time_to_enter;
    st.entries = c.entries;
    st.exits = c.exits;
    st.viability_violations = c.viability_violations;
    st.max_viability_exit = c.max_viability_exit;
    st.hard_violations = c.hard_violations;
    st.max_hard_exit = c.max_hard_exit;
    st.input_violations = c.input_violations;
    st.stuck_events = c.stuck_events;
    st.remedies = c.remedies;
    st.samples = steps;
    st.samples_viable = c.samples_viable;
    if (r.extras != nullptr) st.clearances = r.extras->measured;
    st.min_robot_distance = c.min_robot_distance;
    st.path_length = c.path_length;
    if (Counters::reached(c.time_to_goal)) st.time_to_goal = c.time_to_goal;
    st.deadlock_events = c.deadlock_events;
    st.has_goal = c.has_goal;
    return st;
  }

  const RobotSnapshot& delayed(int j, double delay) const {
    // No task has a link delay: no history is kept, and the snapshot of now
    // is the one asked for.
    if (history_count_ == 0) return snapshots_[static_cast<std::size_t>(j)];
    const double when = now_ - delay;
    for (std::size_t k = history_count_; k-- > 0;) {
      if (history_[k].first <= when + 1e-12 * std::max(1.0, std::abs(when))) {
        return history_[k].second[static_cast<std::size_t>(j)];
      }
    }
    return history_.front().second[static_cast<std::size_t>(j)];
  }

  void remember_snapshots(double t) {
    if (history_count_ == history_.size()) history_.emplace_back();
    history_[history_count_].first = t;
    history_[history_count_].second = snapshots_;  // same size: no allocation
    ++history_count_;
    while (history_count_ > 1 && history_[1].first <= t - max_delay_ - 1e-12) {
      std::rotate(history_.begin(), history_.begin() + 1,
                  history_.begin() + static_cast<std::ptrdiff_t>(history_count_));
      --history_count_;
    }
  }

  // A fleet's records (each with its automaton) and tasks (allocated one by
  // one, away from the records) do not fit in the cache; asking for them
  // two robots ahead hides their fetch behind the work on the robots before
  // (at N = 10000 a robot-step took 0.85× the time, at N = 1000 the same,
  // when the automata were allocated apart too).
  static void prefetch_bytes(const void* p, std::size_t bytes) {
    const char* c = static_cast<const char*>(p);
    for (std::size_t offset = 0; offset < bytes; offset += 64) __builtin_prefetch(c + offset);
  }
  void prefetch_automaton(std::size_t i) const {
    prefetch_bytes(&robots_[i].automaton, sizeof(BehaviorAutomaton));
  }
  // The profile's terms, on the heap behind the automaton: asked for one
  // robot ahead, when the automaton that points to them, asked for two
  // ahead, is in the cache.
  void prefetch_profile(std::size_t i) const {
    const auto& terms = robots_[i].automaton.behavior().profile.terms();
    prefetch_bytes(terms.data(), terms.size() * sizeof(VelocityProfile::Term));
  }
  void prefetch_automaton_and_task(std::size_t i) const {
    const Robot& r = robots_[i];
    if (r.avoids_only) prefetch_bytes(&r.avoidance(), sizeof(AvoidRobotsTask));
    prefetch_automaton(i);
  }

  std::size_t block_begin(int c) const {
    return robots_.size() * static_cast<std::size_t>(c) / sinks_.size();
  }

  // A soft or hard set came into force at t: report it now, or at the next
  // recorded sample.
  void set_changed(Robot& r, int i, bool soft, double t, bool record_now, Sink& sink) {
    if (!record_trajectory_ && t > 0) return;
    if (record_now) {
      sink.set(t, i, r.label(), soft ? "soft" : "hard", soft ? r.applied_soft() : r.applied_hard());
    } else {
      VIABOT_ASSERT(static_cast<std::size_t>(i) < pending_set_times_.size(),
                    "a set is pending only in a run that records every few steps");
      pending_set_times_[static_cast<std::size_t>(i)][soft ? 0 : 1] = t;
    }
    // The flags are bit-fields, which a conditional expression cannot name
    // as one lvalue (clang refuses it): each is set by itself.
    if (soft) {
      r.soft_pending = !record_now;
    } else {
      r.hard_pending = !record_now;
    }
  }

  void supervise_robot(std::size_t i, double t, bool record_now, BlockView& view, Sink& sink) {
    Robot& r = robots_[i];
    const int self = static_cast<int>(i);
    view.self_index = self;
    view.set_self_heading_memo(r.automaton.heading_memo());
    if (!r.in_remedy) {
      if (r.tasks.empty() && r.applied) return;
      if (r.avoids_only) return supervise_avoiding(r, self, t, record_now, view, sink);
    }
    const bool remedy_active = r.in_remedy && t < r.extras->remedy_until;
    supervise_composed(r, self, t, remedy_active, record_now, view, sink);
  }

  // supervise_robot()'s general case, out of line so that the checks above
  // stay inlined in the phase's loop (inlined whole, it was not, and a
  // free-flow robot-step of the Circle cost 18 instructions more).
  [[gnu::noinline]] void supervise_composed(Robot& r, int self, double t, bool remedy_active, bool record_now,
                                            BlockView& view, Sink& sink) {
    // Composition by the paper's rule: sets intersect, profiles add. It is
    // built in the block's scratch and each task writes into its own
    // TaskOutput there, so that nothing is allocated once their buffers
    // have grown. The whole plane is the identity of the intersection, so
    // it is skipped; two parts that are not are met in a spare polytope,
    // which then changes places with the result.
    VIABOT_ASSERT(!r.base_profile_in_automaton, "a robot whose base profile is the automaton's composed in general");
    Polytope& soft = view.soft;
    Polytope& hard = view.hard;
    soft = r.base().soft_set;
    hard = r.base().hard_set;
    auto meet = [&view](Polytope& into, const Polytope& part) {
      if (part.is_whole_space()) return;
      if (into.is_whole_space()) {
        into = part;
      } else {
        view.met.assign_intersection(into, part);
        std::swap(into, view.met);
      }
    };
    if (view.outputs.size() < r.tasks.size()) view.outputs.resize(r.tasks.size());
    view.profiles.clear();
    Vector2 set_velocity = Vector2::Zero();
    const std::string* label = &r.base().name;
    for (std::size_t k = 0; k < r.tasks.size(); ++k) {
      TaskOutput& out = view.outputs[k];
      r.tasks[k]->update_into(view, out);
      meet(soft, out.soft);
      meet(hard, out.hard);
      if (!out.profile.is_zero()) {
        if (view.profiles.empty()) view.profiles.push_back(&r.base().profile);
        view.profiles.push_back(&out.profile);
      }
      if (set_velocity.isZero() && !out.set_velocity.isZero()) set_velocity = out.set_velocity;
      if (!out.label.empty()) label = &out.label;
    }
    if (label == &r.base().name) {
      r.label_is_tasks = false;
    } else {
      if (r.extras == nullptr) r.extras = std::make_unique<Impl::Extras>();
      if (r.extras->label != *label) r.extras->label = *label;
      r.label_is_tasks = true;
    }
    if (remedy_active) {
      soft = *r.extras->remedy_set;
    } else if (r.in_remedy) {
      r.in_remedy = false;  // expired: the task's set returns
      sink.event(t, self, "remedy_end", "the behavior's own set is back");
    }
    if (!view.profiles.empty()) {
      r.automaton.profile_in_force().assign_sum(view.profiles);
      r.automaton_has_base = false;
      r.profile_is_base = false;
    } else if (!r.profile_is_base) {
      restore_base_profile(r);
    }
    apply_sets(r, self, soft, hard, t, set_velocity, record_now, sink);
  }

  // The automaton's profile becomes base.profile + c: by rewriting the
  // constant when it holds base + c′ already, else by adding c to base
  // (restored first when c sorts elsewhere among base's constants, or the
  // profile was composed otherwise).
  static void add_to_base_profile(Robot& r, const StateVector& c) {
    VelocityProfile& profile = r.automaton.profile_in_force();
    if (r.automaton_has_base && profile.replace_added_constant(r.automaton_constant, c)) return;
    if (!r.profile_is_base) restore_base_profile(r);
    r.automaton_constant = static_cast<std::uint32_t>(profile.add_constant(c));
    r.automaton_has_base = true;
    r.profile_is_base = false;
  }

  // The automaton's profile becomes base.profile again.
  static void restore_base_profile(Robot& r) {
    if (r.automaton_has_base) {
      r.automaton.profile_in_force().remove_term(r.automaton_constant);
    } else {
      VIABOT_ASSERT(!r.base_profile_in_automaton, "a robot whose base profile is the automaton's composed another");
      r.automaton.update_profile(r.base().profile);
    }
    r.automaton_has_base = false;
    r.profile_is_base = true;
  }

  // supervise_robot() for a robot whose only task is robot avoidance, with
  // the same result: its rows and profile vector are read from the task
  // directly, and while no row is within reach and the sets in force are
  // the fixed ones, no set is built or compared at all.
  void supervise_avoiding(Robot& r, int self, double t, bool record_now, BlockView& view, Sink& sink) {
    // Its label is its behavior's name (robot avoidance gives none), as
    // add_robot() and supervise_robot() leave it: not compared, which cost
    // two cache lines of the record per robot-step.
    if (r.avoidance().update_rows(view, view.profile, view.avoidance_row_list)) {
      add_to_base_profile(r, view.profile);
    } else if (!r.profile_is_base) {
      restore_base_profile(r);
    }
    const auto& rows = view.avoidance_row_list;
    if (rows.empty() && r.applied && r.applied_is_base) return;
    // The rows go into the block's own polytope, whose buffer a crowd has
    // grown already, and the automaton copies them into its own: no
    // allocation at the supervisor's rate, nor in the intersection with a
    // fixed hard set of the robot's own (built in the block's polytope too).
    const Polytope* hard = &r.base().hard_set;
    if (!rows.empty()) {
      view.avoidance_rows.assign_halfplanes(rows);
      if (r.base().hard_set.is_whole_space()) {
        hard = &view.avoidance_rows;
      } else {
        view.composed_hard.assign_intersection(r.base().hard_set, view.avoidance_rows);
        hard = &view.composed_hard;
      }
    }
    apply_sets(r, self, r.base().soft_set, *hard, t, Vector2::Zero(), record_now, sink);
  }

  // The composed sets come into force if they differ from those applied.
  void apply_sets(Robot& r, int self, const Polytope& soft, const Polytope& hard, double t, const Vector2& set_velocity,
                  bool record_now, Sink& sink) {
    const bool soft_changed = !r.applied || !(soft == r.applied_soft());
    const bool hard_changed = !r.applied || !(hard == r.applied_hard());
    if (soft_changed || hard_changed) {
      const Vector2 x = RobotModel::position(snapshots_[static_cast<std::size_t>(self)].q);
      const std::uint32_t status = r.automaton.update_sets(soft, hard, t, set_velocity, &x);
      report_set_status(r, self, status, t, sink);
      r.applied = true;
      r.applied_is_base = r.applied_soft() == r.base().soft_set && r.applied_hard() == r.base().hard_set;
      if (soft_changed) set_changed(r, self, true, t, record_now, sink);
      if (hard_changed) set_changed(r, self, false, t, record_now, sink);
    }
  }

  void report_set_status(Robot& r, int self, std::uint32_t status, double t, Sink& sink) {
    const std::uint32_t appeared = status & ~r.set_status;
    if (appeared & StepStatus::kEmptySet) {
      sink.event(t, self, "empty_set",
                 "soft and hard sets no longer intersect; fallback: keep to the hard set, else stop");
    }
    if (appeared & StepStatus::kThinSet) {
      sink.event(t, self, "thin_set", "the soft set is thinner than the model can be sure to enter");
    }
    if ((r.set_status & StepStatus::kEmptySet) && !(status & StepStatus::kEmptySet)) {
      sink.event(t, self, "set_restored", "soft and hard sets intersect again");
    }
    static_assert(StepStatus::kEmptySet <= 0xff && StepStatus::kThinSet <= 0xff);
    r.set_status = static_cast<std::uint8_t>(status & (StepStatus::kEmptySet | StepStatus::kThinSet));
  }

  void apply_remedy(Robot& r, int self, double t, const Vector2& x, bool record_now, Sink& sink) {
    const double r_min = r.model().min_reachable_radius(options_.dt);
    const double radius = options_.remedy.radius > 0
                              ? options_.remedy.radius
                              : std::max(10.0 * r_min, r.model().max_speed() * options_.automaton.stuck_time);
    const double duration = options_.remedy.duration > 0 ? options_.remedy.duration : options_.automaton.stuck_time;
    if (r.extras == nullptr) r.extras = std::make_unique<Impl::Extras>();
    r.extras->remedy_set = Polytope::regular_polygon(8, radius, x);
    r.extras->remedy_until = t + duration;
    r.in_remedy = true;
    ++r.stats.remedies;
    std::ostringstream detail;
    detail << "new set C' = octagon of radius " << format_value(radius) << " m about (" << format_value(x.x())
           << ", " << format_value(x.y()) << ") for " << format_value(duration) << " s";
    sink.event(t, self, "remedy", detail.str());
    r.automaton.update_sets(*r.extras->remedy_set, r.applied_hard(), t, Vector2::Zero());
    r.applied_is_base = false;
    set_changed(r, self, true, t, record_now, sink);
  }

  void handle_status(Robot& r, int self, const StepResult& s, double t, const Vector2& x, bool record_now,
                     Sink& sink) {
    if (s.status == StepStatus::kNone && !r.outside_window) return;
    if (s.has(StepStatus::kEnteredSet)) {
      ++r.stats.entries;
      if (!Counters::reached(r.stats.time_to_enter)) r.stats.time_to_enter = s.event_time;
      sink.event(s.event_time, self, "enter", r.label());
    }
    if (s.has(StepStatus::kLeftSet)) {
      ++r.stats.exits;
      sink.event(s.event_time, self, "leave", r.label());
    }
    if (s.has(StepStatus::kStuck)) {
      ++r.stats.stuck_events;
      sink.event(t, self, "stuck",
                 "at rest in z0 for " + format_value(options_.automaton.stuck_time) +
                     " s while the profile asks for motion: only the trivial trajectory is viable");
      if (options_.remedy.enabled && (!r.in_remedy || t >= r.extras->remedy_until)) {
        apply_remedy(r, self, t, x, record_now, sink);
      }
    }
    const bool outside = s.has(StepStatus::kOutsideWindow);
    if (outside != r.outside_window) {
      sink.event(t, self, outside ? "outside_window" : "inside_window",
                 outside ? "the behavior's time window does not cover t: stop" : r.label());
      r.outside_window = outside;
    }
  }

  void track_goal(Robot& r, int self, double t, const Vector2& x, Sink& sink) {
    if (!r.stats.has_goal || Counters::reached(r.stats.time_to_goal)) return;
    const Vector2 goal = r.goal();
    const double d = (x - goal).norm();
    // DeadlockOptions::goal_tolerance, or its default for this robot:
    // computed here rather than kept in every record.
    const double step = r.model().max_speed() * options_.dt;
    const double tolerance =
        options_.deadlock.goal_tolerance > 0 ? options_.deadlock.goal_tolerance : std::max(0.1, step);
    if (d <= tolerance) {
      r.stats.time_to_goal = t;
      return;
    }
    if (d < r.best_goal_distance - step) {
      r.best_goal_distance = d;
      r.last_progress = t;
      r.deadlock_reported = false;
      return;
    }
    // best_goal_distance stays the distance at the last progress: lowering it
    // on every small gain would make a robot slower than v_max never count
    // as progressing.
    if (!r.deadlock_reported && t - r.last_progress >= options_.deadlock.time * (1 - 1e-12)) {
      r.deadlock_reported = true;
      ++r.stats.deadlock_events;
      sink.event(t, self, "deadlock",
                 "robot '" + std::string(name(static_cast<std::size_t>(self))) + "' has not come closer to its goal (" + format_value(goal.x()) + ", " +
                     format_value(goal.y()) + ") for " + format_value(t - r.last_progress) + " s; " +
                     format_value(d) + " m away");
    }
  }

  // The interval counters on the robot's sub-sampled motion `sub` from q;
  // fills its kPathPoints positions.
  void check_interval(Robot& r, const StepResult& s, const StateVector& q, double dt,
                      const std::array<Vector2, kSubSamples>& sub, Vector2* path_out) {
    Counters& st = r.stats;
    const RobotModel& model = r.model();
    const Vector2 x0 = RobotModel::position(q);
    path_out[0] = x0;
    for (int k = 0; k < kSubSamples; ++k) path_out[k + 1] = sub[static_cast<std::size_t>(k)];
    const std::span<const Vector2> path(sub);
    const double reach = model.max_speed() * dt + options_.viability_tolerance;
    const double hard_excess = interval_excess(r.applied_hard(), x0, path, reach);
    if (s.mode == Mode::kViable && !s.has(StepStatus::kOutsideWindow) && !s.has(StepStatus::kEmptySet)) {
      const double excess = std::max(interval_excess(r.applied_soft(), x0, path, reach), hard_excess);
      if (excess > options_.viability_tolerance) ++st.viability_violations;
      st.max_viability_exit = std::max(st.max_viability_exit, excess);
    }
    if (hard_excess > options_.viability_tolerance) ++st.hard_violations;
    st.max_hard_exit = std::max(st.max_hard_exit, hard_excess);
    // A command of two inputs meets a planar input set inline (the same
    // bits as contains()).
    const Polytope& inputs = model.input_set();
    const bool input_inside = inputs.dim() == 2 && s.u.size() == 2 ? inputs.max_violation_2d(s.u[0], s.u[1]) <= 1e-12
                                                                   : inputs.contains(s.u, 1e-12);
    if (!input_inside) ++st.input_violations;
    if (r.extras != nullptr) {
      Extras& obstacles = *r.extras;
      for (std::size_t i = 0; i < obstacles.points.size(); ++i) {
        const auto& o = obstacles.points[i];
        const double d = min_distance_along_arc(q, s.u, dt, model, o.center, o.safety_distance + reach);
        auto& c = obstacles.measured[i];
        c.min_distance = std::min(c.min_distance, d);
        c.min_clearance = std::min(c.min_clearance, d - o.safety_distance);
      }
      for (std::size_t i = 0; i < obstacles.polygons.size(); ++i) {
        const auto& o = obstacles.polygons[i];
        double d = distance_to(o, x0);
        for (const Vector2& x : path) d = std::min(d, distance_to(o, x));
        auto& c = obstacles.measured[obstacles.points.size() + i];
        c.min_distance = std::min(c.min_distance, d);
        c.min_clearance = std::min(c.min_clearance, d - o.safety_distance);
      }
    }
    st.path_length += (path.back() - x0).norm();
  }

  void step_robot(std::size_t i, double t, bool interval, bool record_now, Sink& sink) {
    Robot& r = robots_[i];
    const int self = static_cast<int>(i);
    RobotSnapshot& snap = snapshots_[i];
    StateVector& q = snap.q;  // the robot's state, moved here at the end
    const Vector2 x = RobotModel::position(q);
    const StepResult res = r.automaton.step(t, q);
    handle_status(r, self, res, t, x, record_now, sink);
    track_goal(r, self, t, x, sink);
    if (record_now) {
      if (r.soft_pending) sink.set(pending_set_times_[i][0], self, r.label(), "soft", r.applied_soft());
      if (r.hard_pending) sink.set(pending_set_times_[i][1], self, r.label(), "hard", r.applied_hard());
      r.soft_pending = r.hard_pending = false;
      if (record_trajectory_) sink.sample(t, self, q, res.u, res.mode, &r.label());
    }
    if (res.mode == Mode::kViable) ++r.stats.samples_viable;
    assign_small(snap.u, res.u);
    snap.mode = res.mode;
    assign_small(snap.velocity, r.model().velocity(q, res.u));
    Vector2* path = &paths_[i * kPathPoints];
    if (interval) {
      std::array<Vector2, kSubSamples> sub;
      const StateVector next = r.model().advance_sampled(q, res.u, options_.dt, sub);
      check_interval(r, res, q, options_.dt, sub, path);
      assign_small(q, next);
    } else {
      for (int m = 0; m < kPathPoints; ++m) path[m] = x;
    }
    positions_[i] = RobotModel::position(q);  // the next step's grid
  }

  // Minimum distance of robot i to the others over the interval, on the
  // shared sub-sample instants.
  double separation_of(std::size_t i) {
    const Vector2* pi = &paths_[i * kPathPoints];
    double best = std::numeric_limits<double>::infinity();
    // Every path point lies within fastest_step_ of its start, so a pair
    // whose starts are farther apart than √best + 2·fastest_step_ cannot
    // come closer than √best at any instant: its other points are skipped
    // (most neighbours in free flow). The margins, 1 µm and 1e-9, are far
    // above the rounding of coordinates up to kMaxCoordinate, so best is
    // the same to the bit.
    double skip_beyond = std::numeric_limits<double>::infinity();  // a squared start distance
    auto pair = [&](std::size_t j) {
      const Vector2* pj = &paths_[j * kPathPoints];
      double d2 = (pi[0] - pj[0]).squaredNorm();
      if (d2 > skip_beyond) return;
      for (int m = 1; m < kPathPoints; ++m) d2 = std::min(d2, (pi[m] - pj[m]).squaredNorm());
      if (d2 < best) {
        best = d2;
        const double r = std::sqrt(best) + 2.0 * fastest_step_ + 1e-6;
        skip_beyond = r * r * (1.0 + 1e-9);
      }
    };
    if (robots_.size() <= kBruteForceRobots) {
      for (std::size_t j = 0; j < robots_.size(); ++j) {
        if (j != i) pair(j);
      }
    } else {
      // Nearest indices first: the list is in index order, and neighbours
      // in index are mostly neighbours in space (a fleet is written squad by
      // squad, a Circle robot by robot), so the first pairs set a small best
      // and the farther ones are skipped. best is a minimum, the same in any
      // order, and a skip only drops a pair that cannot lower it.
      const std::span<const std::uint32_t> list = lists_.of(i);
      const auto split = std::upper_bound(list.begin(), list.end(), static_cast<std::uint32_t>(i));
      for (auto below = split; below != list.begin();) pair(*--below);
      for (auto above = split; above != list.end(); ++above) pair(*above);
    }
    const double d = std::sqrt(best);
    Counters& st = robots_[i].stats;
    st.min_robot_distance = std::min(st.min_robot_distance, d);
    return d;
  }
  double block_separation(std::size_t begin, std::size_t end) {
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t i = begin; i < end; ++i) m = std::min(m, separation_of(i));
    return m;
  }
};

Simulation::Simulation(World world, SimulationOptions options) : impl_(std::make_unique<Impl>()) {
  options.validate();
  world.validate();
  impl_->world_ = std::move(world);
  impl_->options_ = options;
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::reserve(std::size_t robots) {
  impl_->robots_.reserve(robots);
  impl_->name_ends_.reserve(robots);
  impl_->snapshots_.reserve(robots);
  impl_->index_of_.reserve(robots, impl_->name_of());
}

int Simulation::add_robot(RobotSetup setup) {
  Impl& s = *impl_;
  const std::string who = "robot '" + setup.name + "'";
  if (setup.name.empty()) throw InputError("simulation: a robot needs a non-empty name");
  if (robot_index(setup.name) >= 0) throw InputError("simulation: two robots are named '" + setup.name + "'");
  if (!setup.model) throw InputError(who + ": no robot model");
  if (setup.start.size() != setup.model->state_size() || !setup.start.allFinite()) {
    throw InputError(who + ": start must be " + std::to_string(setup.model->state_size()) + " finite numbers");
  }
  if (!(RobotModel::position(setup.start).cwiseAbs().maxCoeff() <= kMaxCoordinate)) {
    throw InputError(who + ": start position " + format_point(setup.start.data(), 2) +
                     " must lie within [-1e6, 1e6] m in x and y (kMaxCoordinate), as scenario files must");
  }
  std::optional<Impl::Robot> built;
  try {
    built.emplace(*setup.model, setup.behavior, s.options_.dt, s.options_.automaton);
  } catch (const BehaviorError& e) {
    throw BehaviorError(who + ": " + e.what());
  }
  Impl::Robot& r = *built;
  r.tasks = TaskList(std::move(setup.tasks));
  Impl::Extras obstacles;
  for (const auto& task : r.tasks) {
    if (const auto* oa = dynamic_cast<const ObstacleAvoidanceTask*>(task.get())) {
      obstacles.points.insert(obstacles.points.end(), oa->points().begin(), oa->points().end());
      obstacles.polygons.insert(obstacles.polygons.end(), oa->polygons().begin(), oa->polygons().end());
    }
  }
  for (std::size_t i = 0; i < obstacles.points.size(); ++i) {
    const Vector2 c = obstacles.points[i].center;
    obstacles.measured.push_back({"point " + std::to_string(i) + " (" + format_value(c.x()) + ", " +
                                  format_value(c.y()) + ")"});
  }
  for (std::size_t i = 0; i < obstacles.polygons.size(); ++i) {
    obstacles.measured.push_back({"polygon " + std::to_string(i)});
  }
  if (!obstacles.points.empty() || !obstacles.polygons.empty()) {
    r.extras = std::make_unique<Impl::Extras>(std::move(obstacles));
  }
  for (const auto& term : setup.behavior.profile.terms()) {
    if (term.kind == VelocityProfile::Kind::kGoTo) {
      r.stats.has_goal = true;
      break;
    }
  }
  // A robot whose only task is robot avoidance has a profile that is only
  // ever base or base + the avoidance constant (supervise_avoiding), so
  // base need not be kept apart: the automaton's copy serves (144 bytes
  // less per robot of a fleet), and its fixed part is then often the same
  // as the previous robot's. Not with remedies, which compose in general.
  if (r.tasks.size() == 1 && dynamic_cast<const AvoidRobotsTask*>(r.tasks[0].get()) != nullptr &&
      !s.options_.remedy.enabled) {
    setup.behavior.profile = VelocityProfile();
    r.base_profile_in_automaton = true;
  }
  r.base_ = &s.keep_base(std::move(setup.behavior));
  RobotSnapshot snap;
  snap.q = setup.start;
  snap.q[2] = wrap_angle(snap.q[2]);
  snap.u = r.model().stop_input(snap.q);
  snap.velocity = StateVector::Zero(r.model().state_size());
  if (s.models_.empty() || s.models_.back() != setup.model) s.models_.push_back(std::move(setup.model));
  if (s.names_.size() + setup.name.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw InputError(who + ": the robots' names come to more than 4 GiB");
  }
  s.names_ += setup.name;
  s.name_ends_.push_back(static_cast<std::uint32_t>(s.names_.size()));
  s.robots_.push_back(std::move(r));
  s.index_of_.insert(static_cast<int>(s.robots_.size() - 1), s.name_of());
  s.snapshots_.push_back(snap);
  return static_cast<int>(s.robots_.size()) - 1;
}

int Simulation::robot_count() const { return static_cast<int>(impl_->robots_.size()); }
int Simulation::robot_index(const std::string& name) const {
  return impl_->index_of_.find(name, impl_->name_of());
}
std::string_view Simulation::robot_name(int i) const {
  (void)impl_->name_ends_.at(static_cast<std::size_t>(i));  // std::out_of_range for a robot that is not there
  return impl_->name(static_cast<std::size_t>(i));
}
const RobotModel& Simulation::robot_model(int i) const {
  return impl_->robots_.at(static_cast<std::size_t>(i)).model();
}
const World& Simulation::world() const { return impl_->world_; }
const SimulationOptions& Simulation::options() const { return impl_->options_; }

void Simulation::set_execution(ExecutionOptions execution) {
  execution.validate();
  impl_->execution_ = execution;
}
const ExecutionOptions& Simulation::execution() const { return impl_->execution_; }

double Simulation::separation_cutoff() const {
  double cutoff = 10.0;
  for (const auto& r : impl_->robots_) {
    for (const auto& task : r.tasks) {
      if (const auto* a = dynamic_cast<const AvoidRobotsTask*>(task.get())) cutoff = std::max(cutoff, a->range());
    }
  }
  return cutoff;
}

RunStats Simulation::run(RunObserver& observer) {
  Impl& s = *impl_;
  if (s.ran_) throw Error("simulation: run() may be called only once");
  s.ran_ = true;
  const double dt = s.options_.dt;
  const std::int64_t steps = s.options_.steps();
  const std::int64_t every = s.options_.supervisor_every();
  const std::int64_t record_every = s.execution_.record_every;
  s.record_trajectory_ = s.execution_.record_trajectory;
  const std::size_t n = s.robots_.size();
  // Only such a run leaves a set change unrecorded (set_changed()).
  if (s.record_trajectory_ && record_every > 1) s.pending_set_times_.assign(n, {0.0, 0.0});
  // Link delays bound how much history the supervisor keeps.
  s.max_delay_ = 0.0;
  for (const auto& r : s.robots_) {
    for (const auto& task : r.tasks) s.max_delay_ = std::max(s.max_delay_, task->link_delay());
  }

  // Robot avoidance: neighbour lists over the snapshot, rows out of reach
  // left out, and the range the guarantee needs checked.
  s.cutoff_ = separation_cutoff();
  const double period = dt * static_cast<double>(every);
  double fastest = 0.0;
  for (const auto& r : s.robots_) fastest = std::max(fastest, r.model().max_speed());
  s.fastest_step_ = fastest * dt;
  // The neighbour lists' skin: a robot at full speed moves half of it in
  // four steps, so the candidates last about that long; at most the
  // cutoff, so that they cover at most 4 times the neighbours' disk.
  // Circle of 1000, instructions per robot-step: skin 0 (rebuilt at every
  // step) 3750, 4·v·dt 3196, 8·v·dt (this rule) 3113, 16·v·dt 3099.
  s.lists_.configure(s.cutoff_, std::min(8.0 * s.fastest_step_, s.cutoff_));
  std::vector<std::pair<int, std::string>> warnings;
  for (std::size_t i = 0; i < n; ++i) {
    auto& r = s.robots_[i];
    for (auto& task : r.tasks) {
      if (auto* a = dynamic_cast<AvoidRobotsTask*>(task.get())) {
        a->set_neighbors(n > kBruteForceRobots ? &s.lists_ : nullptr);
        if (r.tasks.size() == 1) r.avoids_only = true;
        const double reach = r.model().max_speed() * period;
        a->bind(reach + 1e-9 * std::max(1.0, reach));
        const double needed = 2 * a->radius() + (r.model().max_speed() + fastest) * period;
        if (a->range() < needed) {
          warnings.emplace_back(static_cast<int>(i),
                                "avoid_robots range " + format_value(a->range()) +
                                    " m is below 2·radius + (v_max + fastest v_max)·supervisor period = " +
                                    format_value(needed) + " m: a robot beyond range may come too close");
        }
      }
    }
  }

  // Intruders and the robots that intercept them.
  RunStats stats;
  std::vector<std::vector<int>> interceptors(s.world_.intruders.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& task : s.robots_[i].tasks) {
      if (const auto* it = dynamic_cast<const InterceptTask*>(task.get())) {
        interceptors[static_cast<std::size_t>(it->intruder())].push_back(static_cast<int>(i));
      }
    }
  }
  for (std::size_t j = 0; j < s.world_.intruders.size(); ++j) {
    IntruderStats is;
    is.name = s.world_.intruders[j].name;
    for (int i : interceptors[j]) is.interceptors.emplace_back(s.name(static_cast<std::size_t>(i)));
    stats.intruders.push_back(std::move(is));
  }
  std::vector<double> time_after_reached(s.world_.intruders.size(), 0.0);
  // The interceptors' positions and their hull at a sample, in buffers kept
  // for the run.
  std::vector<Vector2> corners;
  Polytope hull(2);

  // Fewer threads than asked for a small fleet
  // (ExecutionOptions::min_robots_per_thread); the output is the same.
  const int threads = static_cast<int>(std::clamp<std::size_t>(
      n / static_cast<std::size_t>(s.execution_.min_robots_per_thread), 1,
      static_cast<std::size_t>(s.execution_.threads)));
  // The pool, and one sink and view per block of robots. One thread: one
  // block, reported straight to the observer. More: blocks of about
  // kBlockRobots (at least one per thread, none empty), which the threads
  // share out (WorkerPool::run_blocks); what a block reports is buffered and
  // handed over block after block, in robot order, whoever ran it.
  const int blocks =
      threads == 1 ? 1
                   : static_cast<int>(std::min(std::max((n + kBlockRobots - 1) / kBlockRobots,
                                                        static_cast<std::size_t>(threads)),
                                               n));
  WorkerPool pool(threads);
  s.sinks_.assign(static_cast<std::size_t>(blocks), Sink{});
  if (blocks == 1) s.sinks_[0].set_direct(&observer);
  s.views_.assign(static_cast<std::size_t>(blocks), Impl::BlockView{});
  for (int c = 0; c < blocks; ++c) {
    s.views_[static_cast<std::size_t>(c)].impl = &s;
    s.views_[static_cast<std::size_t>(c)].sink = &s.sinks_[static_cast<std::size_t>(c)];
  }
  s.block_min_.assign(static_cast<std::size_t>(blocks), std::numeric_limits<double>::infinity());
  s.block_kept_.assign(static_cast<std::size_t>(blocks), 0);
  s.positions_.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.positions_[i] = RobotModel::position(s.snapshots_[i].q);
  s.paths_.resize(n * kPathPoints);
  // With several threads, what the blocks kept is handed over block after
  // block; an observer that prepares its records (RunObserver::prepares())
  // has them prepared first, every block at once.
  const bool prepare_records = blocks > 1 && observer.prepares();
  const std::function<void(int)> prepare_job = [&](int c) {
    s.sinks_[static_cast<std::size_t>(c)].prepare(observer);
  };
  auto flush = [&] {
    if (blocks == 1) return;
    if (prepare_records &&
        std::any_of(s.sinks_.begin(), s.sinks_.end(), [](const Sink& k) { return k.has_records_to_prepare(); })) {
      pool.run_blocks(blocks, prepare_job);
    }
    for (auto& sink : s.sinks_) sink.flush(observer);
  };
  for (const auto& [i, text] : warnings) observer.on_event(0.0, i, "warning", text);

  double t = 0.0;
  bool interval = false, record_now = false, supervise_now = false;
  // A step has two phases, so two barriers: the first measures the previous
  // interval's separation, fills the lists of this instant and supervises;
  // the second steps. Each part of the first reads only what the previous
  // second phase wrote (the paths, the positions, the snapshots) and writes
  // only its own robots' lists, records and tasks, so no part waits for
  // another. Measuring the separation in a phase of its own cost a third
  // barrier per step.
  // The neighbour lists of a step are filled in its first phase, which runs
  // whenever they are in use, each block its own robots' (every reader reads
  // only its own robot's); the separation reads them before, so they are
  // still those of the previous instant.
  bool fill_lists = false, separation_pending = false;
  const bool uses_lists = n > kBruteForceRobots;
  const std::function<void(int)> supervise_job = [&](int c) {
    const std::size_t begin = s.block_begin(c), end = s.block_begin(c + 1);
    if (separation_pending) s.block_min_[static_cast<std::size_t>(c)] = s.block_separation(begin, end);
    if (fill_lists) s.lists_.fill(begin, end, c);
    if (!supervise_now) return;
    Impl::BlockView& view = s.views_[static_cast<std::size_t>(c)];
    std::size_t i = begin;
    try {
      for (; i < end; ++i) {
        if (i + 2 < end) s.prefetch_automaton_and_task(i + 2);
        s.supervise_robot(i, t, record_now, view, *view.sink);
      }
    } catch (const Error&) {
      rethrow_for_robot(s.name(i), t, "supervisor");
    }
  };
  const std::function<void(int)> step_job = [&](int c) {
    Sink& sink = s.sinks_[static_cast<std::size_t>(c)];
    bool kept = uses_lists;
    std::size_t i = s.block_begin(c);
    try {
      for (const std::size_t end = s.block_begin(c + 1); i < end; ++i) {
        if (i + 2 < end) s.prefetch_automaton(i + 2);
        if (i + 1 < end) s.prefetch_profile(i + 1);
        s.step_robot(i, t, interval, record_now, sink);
        kept = kept && s.lists_.keeps(i, s.positions_[i]);
      }
    } catch (const Error&) {
      rethrow_for_robot(s.name(i), t, "step");
    }
    s.block_kept_[static_cast<std::size_t>(c)] = kept;
  };
  const std::function<void(int)> separation_job = [&](int c) {
    s.block_min_[static_cast<std::size_t>(c)] = s.block_separation(s.block_begin(c), s.block_begin(c + 1));
  };
  // The separation over the interval that the last step phase moved the
  // robots through (the lists are still those of its start).
  auto take_separation = [&] {
    for (double m : s.block_min_) stats.min_robot_separation = std::min(stats.min_robot_separation, m);
    separation_pending = false;
  };

  bool stopped = false;
  std::int64_t k = 0;
  for (; k <= steps; ++k) {
    t = static_cast<double>(k) * dt;
    interval = k < steps;
    record_now = k % record_every == 0 || k == steps;
    supervise_now = k % every == 0;
    if (supervise_now) {
      s.now_ = t;
      if (s.max_delay_ > 0) s.remember_snapshots(t);
    }
    fill_lists = uses_lists;
    if (fill_lists) {
      // Whether the candidates still serve was asked where each robot moved,
      // in parallel; the first instant has none yet.
      bool every_point_kept = k > 0;
      for (const char kept : s.block_kept_) every_point_kept = every_point_kept && kept != 0;
      s.lists_.start_instant(s.positions_, blocks, every_point_kept);
    }
    if (supervise_now || separation_pending || fill_lists) {
      pool.run_blocks(blocks, supervise_job);
      flush();
      if (separation_pending) take_separation();
    }
    if (k == 0) {
      for (std::size_t i = 0; i < n; ++i) {
        auto& r = s.robots_[i];
        r.automaton.reset(0.0, s.snapshots_[i].q);
        if (r.automaton.mode() == Mode::kViable) r.stats.time_to_enter = 0.0;
      }
    }
    s.now_ = t;
    pool.run_blocks(blocks, step_job);
    flush();
    // Without a trajectory the sets of t = 0 are the last sets written, and
    // the blocks' buffers that held them on their way (two records per
    // robot, 0.3 KiB per robot) are given back; what the blocks report
    // later is a few events.
    if (k == 0 && !s.record_trajectory_) {
      for (auto& sink : s.sinks_) sink.release();
    }
    // Separation between robots over [t_k, t_k+1], measured in the next
    // step's first phase (the lists are still those of t_k there).
    separation_pending = n > 1;
    // Interception metrics, on the samples.
    for (std::size_t j = 0; j < interceptors.size(); ++j) {
      if (interceptors[j].empty() || k == steps) continue;
      IntruderStats& is = stats.intruders[j];
      bool all_in = true;
      corners.clear();
      for (int i : interceptors[j]) {
        all_in = all_in && s.snapshots_[static_cast<std::size_t>(i)].mode == Mode::kViable;
        corners.push_back(RobotModel::position(s.snapshots_[static_cast<std::size_t>(i)].q));
      }
      if (all_in && !is.time_reached) is.time_reached = t;
      if (inside_hull(corners, s.world_.intruders[j].path.position(t + dt), hull)) {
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
  if (separation_pending) {
    pool.run_blocks(blocks, separation_job);
    take_separation();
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
  stats.robots.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& r = s.robots_[i];
    if (r.stats.has_goal) {
      ++stats.robots_with_goal;
      if (Impl::Counters::reached(r.stats.time_to_goal)) {
        ++stats.robots_at_goal;
      } else {
        observer.on_event(stats.simulated_time, static_cast<int>(i), "goal_not_reached",
                          "robot '" + std::string(s.name(i)) + "' is " +
                              format_value((RobotModel::position(s.snapshots_[i].q) - r.goal()).norm()) +
                              " m from its goal at the end of the run");
      }
    }
    stats.robots.push_back(s.stats_of(i, stats.steps));
  }
  return stats;
}

}  // namespace viabot
