"""viabot: mobile-robot behaviors as hybrid automata.

A robot behavior is a viable set plus a velocity profile, executed by a
two-state behavior automaton (z0 viable, z1 not viable), combined with other
behaviors by a composition rule, and run on one robot or on many, with
sampled-data viability: a robot in its set and in z0 at a sample stays in the
set at every instant of the following interval.

The classes and functions are the C++ library's (include/viabot/...), with
numpy arrays for vectors and matrices, and dicts of arrays for per-robot
tables. C++ errors arrive as the exceptions below, with the same messages:

    Error(RuntimeError)
    +-- InputError(Error, ValueError)
    |   +-- GeometryError, ModelError, BehaviorError, ScenarioError, OutputError
    +-- IoFailure, NonFiniteValueError

Bulk methods (Polytope.project_many, RobotModel.rollout,
BehaviorAutomaton.run, run_scenario, Simulation.run) loop in C++ and keep
Python out of the per-step path.
"""
import math as _math

import numpy as _np

from ._viabot import (  # noqa: F401  (re-exported)
    AdmissibleInput,
    ArcModel,
    Ball,
    Behavior,
    BehaviorAutomaton,
    BehaviorError,
    CarLike,
    Error,
    GeometryError,
    InputError,
    IoFailure,
    Mode,
    ModelError,
    NonFiniteValueError,
    OutputError,
    Polytope,
    RobotModel,
    Scenario,
    ScenarioError,
    StepResult,
    StepStatus,
    TimeWindow,
    Unicycle,
    VelocityProfile,
    compose,
    identity_behavior,
    load_scenario,
    parse_scenario,
)
from . import _viabot

__all__ = [
    "AdmissibleInput", "ArcModel", "Ball", "Behavior", "BehaviorAutomaton", "BehaviorError", "CarLike",
    "Error", "GeometryError", "InputError", "IoFailure", "Mode", "ModelError", "NonFiniteValueError",
    "OutputError", "Polytope", "RobotModel", "RunResult", "Scenario", "ScenarioError", "Simulation",
    "StepResult", "StepStatus", "TimeWindow", "Unicycle", "VelocityProfile", "compose", "identity_behavior",
    "load_scenario", "parse_scenario", "run_scenario",
]


class RunResult:
    """What a run produced.

    robots   {robot name: {"t", "x", "y", "theta", "v", "w", "mode", "behavior"}}:
             one numpy array per column of trajectory.csv, one entry per sample;
             v, w are the inputs held from t until the next sample; mode is
             int8, 0 viable (z0) and 1 not viable (z1); behavior is an object
             array of the behavior labels.
    events   {"t", "robot", "kind", "detail"}: the rows of events.csv as
             columns (t a numpy array).
    sets     [{"t", "robot", "behavior", "role", "set"}]: every set each robot
             used ("soft" or "hard"), as a Polytope, with the time it was set.
    stats    the run's counters (RunStats): completed, steps,
             min_robot_separation, intruders, and robots {name: entry}, each
             entry with the fields of that robot's entry in summary.json
             (viability and hard-set violations, entries, time_to_enter,
             fraction_viable, ...; None for a distance never measured).
    summary  for scenario runs, the content of summary.json; else None.
    warnings the scenario's warnings.
    folder   the output folder, for runs written to one; else None.
    """

    def __init__(self, raw, folder=None):
        self.robots = {}
        for name, r in raw.get("robots", {}).items():
            table = {k: r[k] for k in ("t", "x", "y", "theta", "v", "w", "mode")}
            labels = _np.array(list(r["behavior_labels"]) or [""], dtype=object)
            table["behavior"] = labels[r["behavior_index"]] if len(r["behavior_index"]) else labels[:0]
            self.robots[name] = table
        self.events = raw.get("events", {"t": _np.zeros(0), "robot": [], "kind": [], "detail": []})
        self.sets = raw.get("sets", [])
        self.stats = raw["stats"]
        self.summary = raw.get("summary")
        self.warnings = list(raw.get("warnings", []))
        self.folder = folder

    @property
    def completed(self):
        return bool(self.stats["completed"])

    def __repr__(self):
        return "RunResult(robots=%r, steps=%d, completed=%s)" % (
            list(self.robots), self.stats["steps"], self.completed)


def run_scenario(scenario, out=None, *, force=False, plot=False):
    """Runs a scenario: a Scenario, or the path of a scenario file.

    Without `out` the run stays in memory and returns a RunResult with the
    per-robot tables as numpy arrays (build_scenario + Simulation.run in C++).
    With `out` it writes the output folder exactly as `viabot run SCENARIO
    --out DIR [--plot]` does (trajectory.csv, events.csv, sets.json, then
    summary.json; C++ run_scenario) and returns a RunResult with stats,
    summary and folder (no tables: read the CSV). `force` writes into a
    foreign non-empty folder. Raises ScenarioError (OutputError for `out`) for a
    name with a NUL character, ScenarioError, OutputError, IoFailure.
    """
    spec = scenario if isinstance(scenario, Scenario) else load_scenario(str(scenario))
    if out is None:
        if plot or force:
            raise InputError("run_scenario: plot and force apply to an output folder; give out=DIR")
        return RunResult(_viabot._run_scenario_in_memory(spec))
    raw = _viabot._run_scenario_to_folder(spec, str(out), force, plot)
    return RunResult(raw, folder=str(out))


class Simulation:
    """A simulation built from objects (C++ viabot::Simulation).

    Time runs on the grid t_k = k*dt, k = 0..N, N = duration/dt. At each t_k
    the supervisor (every supervisor_period) recomputes each robot's sets from
    its tasks, each robot's automaton computes the input to hold over
    [t_k, t_k+1], and each robot moves by its model's exact held-input motion.

        sim = viabot.Simulation(dt=0.01, duration=20)
        sim.add_robot("r", viabot.Unicycle(0.1, 1.0), [0.6, 0.4, 0], behavior)
        result = sim.run()          # a RunResult; result.robots["r"]["x"] ...

    point_obstacles: [(x, y, safety_distance)]; polygon_obstacles:
    [(vertices (k, 2), safety_distance)]. stuck_time, rest_speed: the
    automaton's options; remedy: apply the paper's remedy to stuck robots.
    Raises InputError naming the bad option.
    """

    def __init__(self, dt=0.01, duration=10.0, *, supervisor_period=0.0, seed=1, stuck_time=1.0,
                 rest_speed=1e-9, remedy=False, viability_tolerance=1e-9, point_obstacles=(),
                 polygon_obstacles=()):
        self._sim = _viabot._Simulation(
            float(dt), float(duration), float(supervisor_period), int(seed), float(stuck_time),
            float(rest_speed), bool(remedy), float(viability_tolerance),
            [tuple(float(c) for c in p) for p in point_obstacles],
            [(_np.asarray(v, dtype=float), float(d)) for v, d in polygon_obstacles])
        self._names = []

    def add_robot(self, name, model, start, behavior, *, avoid_obstacles=None, avoid_robots=None, follow=None):
        """Adds a robot; returns its index.

        behavior: the fixed part of its behavior (a Behavior, e.g. from
        compose()); its name is the robot's behavior label. Supervisor tasks,
        composed with it at every supervisor instant (Def. 6):
          avoid_obstacles=width    obstacle avoidance (DESIGN point 7): a hard
                                   half-plane for each obstacle closer than its
                                   safety distance + width;
          avoid_robots=(radius, range) or {"radius": r, "range": R,
                                   "pass_gain": 4.0, "yield_gain": 0.3,
                                   "slide_speed": 1.5}  other robots' safety
                                   disks excluded (the gains: its liveness
                                   terms, optional, docs/fleet.md);
          follow={"leader": name, "offset": (x, y), "set": Polytope, "delay": 0}
                                   a formation slot in the leader's frame
                                   (DESIGN point 8); the leader is added first.
        Raises InputError / BehaviorError naming the robot.
        """
        index = self._sim.add_robot(str(name), model, _np.asarray(start, dtype=float), behavior,
                                    None if avoid_obstacles is None else float(avoid_obstacles),
                                    avoid_robots,
                                    follow)
        self._names.append(str(name))
        return index

    @property
    def robots(self):
        return list(self._names)

    def run(self):
        """Runs from t = 0 to the duration, in C++ (once); returns a RunResult."""
        return RunResult(self._sim.run())
