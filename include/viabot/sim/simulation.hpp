#pragma once
// The simulator: Fig. 1's architecture — supervisor → behavior automaton →
// robot — for many robots, with sampled-data semantics.
//
// Time runs on the grid t_k = k·dt, k = 0 … N, N = duration/dt. At each t_k:
//   1. if t_k is a supervisor instant (every supervisor_period, a multiple
//      of dt), the supervisor recomputes every robot's sets and profile from
//      the snapshot of all robots at t_k (the state, and the velocity each
//      held over the previous interval) and hands them to the automata; a
//      set that changed is a jump at t_k;
//   2. each robot's automaton computes the input to hold over [t_k, t_k+1];
//   3. each robot moves by its model's exact held-input motion.
// Robots are stepped independently within a sample (each reads only its own
// state and the snapshot), so the result does not depend on their order.
//
// The run keeps the counters a careful test bench keeps (RunStats), checked
// independently of the controller, on the samples and at the kSubSamples = 4
// instants inside every interval:
//   - viability violations: intervals that begin in z0 and during which the
//     position leaves C_s ∩ C_h by more than viability_tolerance beyond
//     max(bᵢ, aᵢ·x(t_k)) for some facet (the automaton's own promise);
//   - hard-set violations, in either mode, the same way for C_h;
//   - the minimum clearance to each obstacle (distance − safety distance,
//     exact along arcs for point obstacles) and to each other robot;
//   - input-bound violations (u ∉ U);
//   - the time of the first entry into the soft set (the located crossing
//     time), and every entry and exit as events;
//   - for a robot whose fixed profile has a goto term: the time it first
//     comes within DeadlockOptions::goal_tolerance of that goal, and a
//     "deadlock" event when it has not reached it and has not come closer
//     to it by v_max·dt for DeadlockOptions::time seconds (being stuck,
//     kStuck, is one way of not coming closer); robots still short of their
//     goal when the run ends get a "goal_not_reached" event.
//
// Separation between robots (RobotStats::min_robot_distance and
// RunStats::min_robot_separation) is measured at every sample and at the
// kSubSamples = 4 instants inside every interval, on both robots' held motions
// at the same instants: the relative motion of the pair, sub-sampled. With
// more than kBruteForceRobots = 64 robots it is measured for the pairs closer
// than separation_cutoff() at the sample, from neighbour lists found once
// per step through a NeighborGrid and shared with robot avoidance (O(N) per
// step); a robot with no other robot that close has no distance recorded
// for that interval. The guarantee between sub-samples is the hard sets'
// (avoid_robots_task.hpp), not this counter.
//
// Fleets. Per step the robots are stepped on ExecutionOptions::threads
// threads of a pool that lives for the run, in fixed contiguous blocks of
// 16 robots that the threads share out (each takes its own share first,
// then helps the others). Every phase reads only the snapshot of the
// previous phase and writes only its own robots, and what a block reports
// to the observer is buffered and handed over block after block, so the
// observer sees the same calls in the same order, and every number is
// bit-identical, for any thread count.
//
// Allocation. A step allocates nothing once its buffers (each robot's
// sets and profile terms, each block's rows and tasks' outputs, the
// neighbour lists, and each thread's linear-program, facet and sorting
// buffers) have grown to their
// largest size, supervisor instants included: every built-in task writes in
// place, the parts of a set are met in the block's polytopes, and the
// automaton finds a moving bounded set's Chebyshev centre (its z1 target)
// in kept buffers. What does allocate: events and recorded output, as they
// are written; a user's task that does not override
// SupervisorTask::update_into; and the projection onto a sliver (in the z1
// target of a robot outside an unbounded set: Polytope::project_2d). Tests:
// FleetAllocations.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "viabot/behavior/behavior_automaton.hpp"
#include "viabot/sim/supervisor_task.hpp"
#include "viabot/sim/world.hpp"

namespace viabot {

/// The paper's remedy for the trivial trajectory (Sec. 4): when a robot is
/// stuck (StepStatus::kStuck), the supervisor gives it for `duration` seconds
/// the soft set C′ = the regular octagon of circumradius `radius` about its
/// position. Then q ∈ int C′ and C ∩ C′ ∋ q ≠ ∅, so viable trajectories other
/// than the trivial one exist. After `duration` the task's set returns. The
/// hard sets stay in force throughout. Each application is a "remedy" event.
struct RemedyOptions {
  bool enabled = false;
  double radius = 0.0;    // [m] > 0; 0 means max(10·r_min, v_max·stuck_time)
  double duration = 0.0;  // [s] > 0; 0 means the automaton's stuck_time
};

/// When a robot that heads for a goal counts as deadlocked (see above).
struct DeadlockOptions {
  double time = 30.0;           // [s] > 0 without progress
  double goal_tolerance = 0.0;  // [m] ≥ 0; 0 means max(0.1 m, v_max·dt)
};

/// How a run is executed and recorded; none of it changes a counter of
/// RunStats or an event.
struct ExecutionOptions {
  int threads = 1;                 // ≥ 1, robots stepped in parallel
  std::int64_t record_every = 1;   // K ≥ 1: on_sample at every K-th sample and the last
  bool record_trajectory = true;   // false: no on_sample at all, on_set only at t = 0
  /// Threads beyond robots / this many are not started: below about 64
  /// robots per thread the threads cost more than they save (BM_FleetCircle:
  /// 100 robots ran 0.86× as fast on two threads as on one, 200 robots
  /// 1.15×, 400 robots 1.33×). ≥ 1; tests of the parallel path set 1.
  int min_robots_per_thread = 64;
  /// Throws InputError naming the bad option.
  void validate() const;
};

struct SimulationOptions {
  double dt = 0.01;                // [s] > 0
  double duration = 10.0;          // [s] > 0, a multiple of dt
  double supervisor_period = 0.0;  // [s], a multiple of dt; 0 means dt
  std::uint64_t seed = 1;
  AutomatonOptions automaton;
  RemedyOptions remedy;
  double viability_tolerance = 1e-9;  // [m] for the violation counters
  DeadlockOptions deadlock;
  /// Throws InputError naming the bad option.
  void validate() const;
  std::int64_t steps() const;             // N
  std::int64_t supervisor_every() const;  // supervisor_period / dt
};

struct RobotSetup {
  std::string name;
  std::shared_ptr<const RobotModel> model;
  StateVector start;
  /// The fixed part of the behavior: sets, profile and window written in
  /// the scenario; its name is the robot's behavior name.
  Behavior behavior;
  /// The supervisor's tasks, composed with the fixed part at every
  /// supervisor instant.
  std::vector<std::unique_ptr<SupervisorTask>> tasks;
};

/// Receives what a run produces, in time order. Every method has an empty
/// default.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_sample(double /*t*/, int /*robot*/, const StateVector& /*q*/, const InputVector& /*u*/,
                         Mode /*mode*/, const std::string& /*behavior*/) {}
  virtual void on_event(double /*t*/, int /*robot*/, std::string_view /*kind*/, const std::string& /*detail*/) {}
  /// A robot's soft or hard set ("soft" | "hard") changed at t.
  virtual void on_set(double /*t*/, int /*robot*/, const std::string& /*behavior*/, std::string_view /*role*/,
                      const Polytope& /*set*/) {}
  /// Called once per sample with the fraction done; return false to stop.
  virtual bool on_progress(double /*fraction*/) { return true; }

  /// Preparation on the worker threads (optional). With several threads the
  /// simulator keeps each block of robots' records and hands them over after
  /// each phase, block after block, in robot order, on the calling thread.
  /// An observer whose on_sample() and on_set() are mostly turning a record
  /// into bytes can have that done beforehand, by the threads: it returns
  /// true from prepares(), and the simulator then calls prepare_sample() and
  /// prepare_set() for the kept records on the worker threads, for several
  /// blocks at once. They must therefore only read the observer (and what
  /// the run does not change meanwhile) and write `text`, to which they
  /// append the record's bytes. A record whose call returned true is handed
  /// over as on_prepared_sample() / on_prepared_set() with exactly what it
  /// appended; one whose call returned false (it could not be prepared, a
  /// value the writer refuses, say) goes to on_sample() / on_set() as
  /// without preparation, and a call that returned false must have appended
  /// nothing. Every record is handed over once and in the same order as
  /// without preparation, so what the observer makes of them cannot depend
  /// on the number of threads. An exception from prepare_sample() or
  /// prepare_set() ends the run as one from on_sample() would. With one
  /// thread, records go straight to on_sample() and on_set().
  virtual bool prepares() const { return false; }
  virtual bool prepare_sample(double /*t*/, int /*robot*/, const StateVector& /*q*/, const InputVector& /*u*/,
                              Mode /*mode*/, const std::string& /*behavior*/, std::string& /*text*/) const {
    return false;
  }
  virtual bool prepare_set(double /*t*/, int /*robot*/, const std::string& /*behavior*/, std::string_view /*role*/,
                           const Polytope& /*set*/, std::string& /*text*/) const {
    return false;
  }
  virtual void on_prepared_sample(std::string_view /*text*/) {}
  virtual void on_prepared_set(std::string_view /*text*/) {}
};

struct ObstacleClearance {
  std::string obstacle;  // "point 0 (x, y)" or "polygon 1"
  double min_clearance = std::numeric_limits<double>::infinity();  // [m], distance − safety
  double min_distance = std::numeric_limits<double>::infinity();   // [m]
};

struct RobotStats {
  std::string name;
  std::optional<double> time_to_enter;  // first entry into the soft set [s]; 0 if it started inside
  int entries = 0;
  int exits = 0;
  std::int64_t viability_violations = 0;
  double max_viability_exit = 0.0;  // [m]
  std::int64_t hard_violations = 0;
  double max_hard_exit = 0.0;       // [m]
  std::int64_t input_violations = 0;
  int stuck_events = 0;
  int remedies = 0;
  std::int64_t samples = 0;
  std::int64_t samples_viable = 0;
  std::vector<ObstacleClearance> clearances;
  double min_robot_distance = std::numeric_limits<double>::infinity();  // to any other robot [m]
  double path_length = 0.0;  // [m]
  std::optional<double> time_to_goal;   // first time within goal_tolerance of it [s]
  int deadlock_events = 0;
  bool has_goal = false;                // its fixed profile has a goto term
};

struct IntruderStats {
  std::string name;
  std::vector<std::string> interceptors;
  /// First time every interceptor was in its set (z0) at once.
  std::optional<double> time_reached;
  /// Time the true intruder spent inside the interceptors' convex hull,
  /// and its fraction of the time after time_reached.
  double time_surrounded = 0.0;
  double fraction_surrounded_after_reached = 0.0;
};

struct RunStats {
  bool completed = false;
  double simulated_time = 0.0;
  std::int64_t steps = 0;
  std::vector<RobotStats> robots;
  std::vector<IntruderStats> intruders;
  double min_robot_separation = std::numeric_limits<double>::infinity();  // [m]
  int robots_with_goal = 0;
  int robots_at_goal = 0;
};

class Simulation {
 public:
  /// Validates the options (InputError).
  Simulation(World world, SimulationOptions options);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  /// Adds a robot; its index is the number of robots added before it.
  /// Throws InputError / BehaviorError for an invalid setup (the message
  /// names the robot).
  int add_robot(RobotSetup setup);
  /// Room for this many robots in all, so that adding them grows no buffer
  /// past its need (a fleet's per-robot memory; without it the arrays
  /// double as they grow). Optional; changes no result.
  void reserve(std::size_t robots);
  int robot_count() const;
  /// -1 if there is no such robot.
  int robot_index(const std::string& name) const;
  /// Robot i's name, valid until the next add_robot(). Throws
  /// std::out_of_range for an index that is no robot's.
  std::string_view robot_name(int i) const;
  const RobotModel& robot_model(int i) const;
  const World& world() const;
  const SimulationOptions& options() const;
  /// Threads and recording; call before run(). Throws InputError.
  void set_execution(ExecutionOptions execution);
  const ExecutionOptions& execution() const;
  /// Pairs closer than this at a sample are checked for separation (see
  /// above): max(10 m, the largest avoid_robots range).
  double separation_cutoff() const;

  /// Runs from t = 0 to the duration (or until the observer stops it;
  /// RunStats::completed tells which). Call once.
  RunStats run(RunObserver& observer);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace viabot
