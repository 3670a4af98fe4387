// Profiles, behaviors, composition and the automaton
// (include/viabot/behavior/*.hpp).
#include <cxxabi.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "common.hpp"
#include "py_callable.hpp"
#include "viabot/behavior/behavior_automaton.hpp"
#include "viabot/core/error.hpp"

namespace viabot::python {
namespace {

// Checks a callback's result: a 1-D array of n finite numbers.
StateVector callback_result(const py::object& r, int n, const std::string& who) {
  Array a = Array::ensure(r);
  if (!a || a.ndim() != 1 || a.shape(0) != n) {
    std::ostringstream msg;
    msg << who << " returned " << (a ? "shape " + shape_of(a) : std::string(py::str(py::type::of(r).attr("__name__"))))
        << "; it must return a 1-D array of " << n << " numbers (the state size)";
    throw InputError(msg.str());
  }
  StateVector v(n);
  for (int i = 0; i < n; ++i) {
    v[i] = a.at(i);
    if (!std::isfinite(v[i])) {
      throw InputError(who + " returned a non-finite value at index " + std::to_string(i) +
                       "; profiles must be finite");
    }
  }
  return v;
}

// Runs call() (a call into Python, GIL held). Whatever it throws leaves as
// a CallbackError carrying it (common.hpp), but for the forced unwind of
// pthread_exit (CPython ending a daemon thread at exit), which must go on
// unwinding: swallowing it aborts the process.
template <class Call>
StateVector guarded(const std::string& who, Call&& call) {
  try {
    return call();
  } catch (abi::__forced_unwind&) {
    throw;
  } catch (...) {
    throw_callback_error(who);
  }
}

VelocityProfile::Function wrap_profile(const py::object& f, const std::string& name) {
  if (!PyCallable_Check(f.ptr())) throw InputError("velocity profile '" + name + "': the function is not callable");
  return [h = PyCallable(f), who = "velocity profile '" + name + "'"](double t, const StateVector& q) {
    py::gil_scoped_acquire gil;
    return guarded(who, [&] { return callback_result(h.get()(t, to_array(q)), static_cast<int>(q.size()), who); });
  };
}

ProfileCombiner wrap_combiner(const py::object& g, const std::string& name) {
  if (!PyCallable_Check(g.ptr())) throw InputError("composition '" + name + "': g is not callable");
  return [h = PyCallable(g), who = "composition '" + name + "': g"](std::span<const StateVector> profiles) {
    const int n = profiles.empty() ? 3 : static_cast<int>(profiles[0].size());
    py::gil_scoped_acquire gil;
    return guarded(who, [&] {
      py::array_t<double> p({static_cast<py::ssize_t>(profiles.size()), static_cast<py::ssize_t>(n)});
      auto r = p.mutable_unchecked<2>();
      for (std::size_t k = 0; k < profiles.size(); ++k)
        for (int i = 0; i < n; ++i) r(k, i) = profiles[k][i];
      return callback_result(h.get()(p), n, who);
    });
  };
}

// A window argument `what`: None (always), a TimeWindow or a pair (t0, t1).
TimeWindow window_of(const py::object& w, const char* what) {
  if (w.is_none()) return {};
  if (py::isinstance<TimeWindow>(w)) return w.cast<TimeWindow>();
  const auto t =
      cast_argument<std::pair<double, double>>(w, what, "a TimeWindow, a pair (t0, t1) of numbers or None");
  return {t.first, t.second};
}

py::dict term_dict(const VelocityProfile::Term& t) {
  static const char* kinds[] = {"constant", "forward", "turn_left", "goto", "track", "callable"};
  py::dict d;
  d["kind"] = kinds[static_cast<int>(t.kind)];
  d["weight"] = t.weight;
  switch (t.kind) {
    case VelocityProfile::Kind::kConstant: d["constant"] = to_array(t.constant); break;
    case VelocityProfile::Kind::kGoTo:
      d["goal"] = to_array(t.goal);
      d["speed"] = t.speed;
      d["heading_gain"] = t.heading_gain;
      d["slow_radius"] = t.slow_radius;
      break;
    case VelocityProfile::Kind::kTrack:
      d["velocity"] = to_array(t.goal);
      d["turn_rate"] = t.speed;
      d["heading_gain"] = t.heading_gain;
      break;
    case VelocityProfile::Kind::kCallable: d["name"] = t.callable->name; break;
    default: break;
  }
  return d;
}

py::dict result_dict(const StepResult& r) {
  py::dict d;
  d["u"] = to_array(r.u);
  d["mode"] = r.mode;
  d["status"] = r.status;
  d["event_time"] = r.event_time;
  d["soft_violation"] = r.soft_violation;
  d["hard_violation"] = r.hard_violation;
  return d;
}

}  // namespace

void bind_behavior(py::module_& m) {
  // ------------------------------------------------------------ profiles --
  py::class_<VelocityProfile>(m, "VelocityProfile", R"doc(
A velocity profile p(t, q) of Eq. (5): the velocity the supervisor would like
the robot to have, in state-velocity space (xdot, ydot, thetadot, ...). The
active controller follows the admissible velocity nearest to p.

A profile is a weighted sum of terms, each one of
  constant   c                                   (a fixed vector),
  forward    R(q)[1 0 0]' = (cos theta, sin theta, 0)   Eq. (17), p1,
  turn_left  R(q)[0 0 1]' = (0, 0, 1)                   Eq. (17), p2,
  go_to      (s*e, k*wrap(beta - theta)) toward a goal, slower near arrival,
  track      (w, w_ff + k*wrap(atan2(w) - theta))  a moving point's velocity,
  callable   f(t, q), a user function with a unique name (here: any Python
             callable taking (t: float, q: ndarray) and returning an ndarray
             of len(q) finite numbers).
Sums flatten and keep their terms in a canonical order (kind, parameters,
name), so a composed profile is bit-identical however it was written. The
zero profile (no terms) is the identity of the sum. `p + q` is sum([p, q]),
`k * p` is p.scaled(k).

A Python callable runs with the GIL held; an exception it raises (or a bad
value it returns) stops the step or run in progress and reaches the caller as
it was raised. A BehaviorAutomaton.step() it stopped changed nothing, so the
step can be retried at the same t.
)doc")
      .def(py::init<>(), "The zero profile (the identity of the sum).")
      .def_static("zero", &VelocityProfile::zero, "The zero profile.")
      .def_static(
          "constant", [](const Array& c) { return VelocityProfile::constant(to_state(c, "VelocityProfile.constant: c")); },
          py::arg("c"), "p = c (world frame [xdot ydot thetadot]). All entries finite.")
      .def_static("forward", &VelocityProfile::forward, "p = R(q)[1 0 0]', Eq. (17).")
      .def_static("turn_left", &VelocityProfile::turn_left, "p = R(q)[0 0 1]', Eq. (17).")
      .def_static(
          "go_to",
          [](const Array& goal, double speed, double heading_gain, double slow_radius) {
            return VelocityProfile::go_to(to_vector2(goal, "VelocityProfile.go_to: goal"), speed, heading_gain,
                                          slow_radius);
          },
          py::arg("goal"), py::arg("speed"), py::arg("heading_gain") = 1.0, py::arg("slow_radius") = 0.0,
          "Towards `goal` at `speed` > 0 [m/s], heading gain k > 0 [1/s], slowing inside slow_radius >= 0 [m] (0: "
          "no slowing). DESIGN point 11: p = (s*e, k*wrap(beta - theta)), 0 at the goal.")
      .def_static(
          "track",
          [](const Array& velocity, double turn_rate, double heading_gain) {
            return VelocityProfile::track(to_vector2(velocity, "VelocityProfile.track: velocity"), turn_rate,
                                          heading_gain);
          },
          py::arg("velocity"), py::arg("turn_rate"), py::arg("heading_gain") = 1.0,
          "Follow a point moving at `velocity` [m/s] and turning at `turn_rate` [rad/s], steering the heading along "
          "the velocity with gain k >= 0.")
      .def_static(
          "callable",
          [](std::string name, const py::object& f) {
            auto fn = wrap_profile(f, name);
            return VelocityProfile::callable(std::move(name), std::move(fn));
          },
          py::arg("name"), py::arg("f"),
          "A user function f(t, q) -> p. `name` must be non-empty; it orders the term in sums, and two callables "
          "with the same name in one sum are refused (BehaviorError).")
      .def_static("sum", &VelocityProfile::sum, py::arg("profiles"), "Sum of profiles, flattened and canonically ordered.")
      .def("scaled", &VelocityProfile::scaled, py::arg("k"), "k*p, k finite.")
      .def("__add__", [](const VelocityProfile& a, const VelocityProfile& b) { return VelocityProfile::sum({a, b}); })
      .def("__mul__", &VelocityProfile::scaled)
      .def("__rmul__", &VelocityProfile::scaled)
      .def(
          "evaluate",
          [](const VelocityProfile& p, double t, const Array& q) {
            const StateVector s = to_state(q, "VelocityProfile.evaluate: q");
            if (s.size() < 3) throw InputError("VelocityProfile.evaluate: q must have at least 3 entries (x, y, theta)");
            return to_array(p.evaluate(t, s));
          },
          py::arg("t"), py::arg("q"), "p(t, q) as an n-vector, n = len(q) >= 3 (the pose comes first).")
      .def("__call__",
           [](const VelocityProfile& p, double t, const Array& q) {
             const StateVector s = to_state(q, "VelocityProfile: q");
             if (s.size() < 3) throw InputError("VelocityProfile: q must have at least 3 entries (x, y, theta)");
             return to_array(p.evaluate(t, s));
           },
           py::arg("t"), py::arg("q"))
      .def_property_readonly("is_zero", &VelocityProfile::is_zero)
      .def_property_readonly(
          "terms",
          [](const VelocityProfile& p) {
            py::list out;
            for (const auto& t : p.terms()) out.append(term_dict(t));
            return out;
          },
          "The terms in their canonical order, as dicts (kind, weight and the kind's parameters).")
      .def("to_string", &VelocityProfile::to_string, "e.g. 'forward + turn_left'.")
      .def("__repr__", [](const VelocityProfile& p) { return "VelocityProfile(" + p.to_string() + ")"; });

  // ------------------------------------------------------------ behaviors --
  py::class_<TimeWindow>(m, "TimeWindow", "tau = [t0, t1], closed; t0 may be -inf and t1 +inf. Empty when t0 > t1.")
      .def(py::init([](double t0, double t1) { return TimeWindow{t0, t1}; }),
           py::arg("t0") = -std::numeric_limits<double>::infinity(),
           py::arg("t1") = std::numeric_limits<double>::infinity())
      .def_readwrite("t0", &TimeWindow::t0)
      .def_readwrite("t1", &TimeWindow::t1)
      .def("contains", &TimeWindow::contains, py::arg("t"))
      .def("is_empty", &TimeWindow::is_empty)
      .def("is_unbounded", &TimeWindow::is_unbounded)
      .def("intersect", &TimeWindow::intersect, py::arg("other"))
      .def("__eq__", &equal_or_not_implemented<TimeWindow>, py::arg("other"),
           "Same bounds, for another TimeWindow; False for anything else (a pair included).")
      .def("__iter__", [](const TimeWindow& w) { return py::iter(py::make_tuple(w.t0, w.t1)); })
      .def("__repr__", [](const TimeWindow& w) {
        std::ostringstream o;
        o << "TimeWindow(" << w.t0 << ", " << w.t1 << ")";
        return o.str();
      });

  py::class_<Behavior>(m, "Behavior", R"doc(
A behavior <C_tau, p(t), Gamma> (Def. 3): a viable set valid during a time
window tau = [t0, t1], and a velocity profile p. Beyond the paper (DESIGN
point 10) the set has two parts:
  soft_set  C_s, the task (a region, a slot, a corridor); the automaton's mode
            z0/z1 refers to it;
  hard_set  C_h, safety (obstacles, walls); enforced in both modes.
The paper's C is C_s and C_h (viable_set()). Both are 2-D Polytopes; each
defaults to the whole plane, the profile to zero, the window to always.
`window` accepts a TimeWindow or a pair (t0, t1).
)doc")
      .def(py::init([](std::string name, std::optional<Polytope> soft, std::optional<Polytope> hard,
                       std::optional<VelocityProfile> profile, const py::object& window) {
             Behavior b;
             b.name = std::move(name);
             if (soft) b.soft_set = *soft;
             if (hard) b.hard_set = *hard;
             if (profile) b.profile = *profile;
             b.window = window_of(window, "Behavior: window");
             b.validate();
             return b;
           }),
           py::arg("name") = "", py::arg("soft_set") = py::none(), py::arg("hard_set") = py::none(),
           py::arg("profile") = py::none(), py::arg("window") = py::none(),
           "Validates (Behavior.validate()): 2-D sets, t0 <= t1; BehaviorError names the behavior.")
      .def_readwrite("name", &Behavior::name)
      .def_readwrite("soft_set", &Behavior::soft_set)
      .def_readwrite("hard_set", &Behavior::hard_set)
      .def_readwrite("profile", &Behavior::profile)
      .def_property(
          "window", [](const Behavior& b) { return b.window; },
          [](Behavior& b, const py::object& w) { b.window = window_of(w, "Behavior.window"); })
      .def("viable_set", &Behavior::viable_set, "The paper's C = C_s and C_h.")
      .def("validate", &Behavior::validate,
           "Validates: 2-D sets, finite window bounds or +-inf, t0 <= t1. Raises BehaviorError naming the behavior.")
      .def("__repr__", [](const Behavior& b) {
        return "Behavior('" + b.name + "', profile=" + b.profile.to_string() + ")";
      });

  m.def("identity_behavior", &identity_behavior, py::arg("name") = "identity",
        "The identity of composition: whole plane, zero profile, unbounded window.");
  m.def(
      "compose",
      [](const std::vector<Behavior>& behaviors, std::string name, const py::object& g) {
        if (g.is_none()) return compose(behaviors, std::move(name));
        auto combiner = wrap_combiner(g, name);
        return compose(behaviors, std::move(name), std::move(combiner));
      },
      py::arg("behaviors"), py::arg("name") = "composition", py::arg("g") = py::none(),
      R"doc(Composition Gamma1 (.)_g ... (.)_g Gammak (Def. 6):

    C_s = intersection of the C_s^i,  C_h = intersection of the C_h^i,
    p = g(p^1, ..., p^k),  tau = [max t0^i, min t1^i].

With g omitted, g = sum (Eq. (16)): nested compositions flatten and the sum
is canonically ordered, so the result is bit-identical in any order. A Python
g receives a (k, n) array whose row i is p^i(t, q) (operands in the order
given) and returns an n-vector; it must be Lipschitz; at most 16 operands.
Raises BehaviorError if the sets or the windows have an empty intersection,
naming a smallest infeasible subset ("... the sets of behaviors 'a' and 'b'
do not intersect ...").)doc");

  // ------------------------------------------------------------ automaton --
  py::enum_<Mode>(m, "Mode", "The automaton's discrete state: z0 VIABLE (in C_s), z1 NOT_VIABLE (outside).")
      .value("VIABLE", Mode::kViable)
      .value("NOT_VIABLE", Mode::kNotViable);

  py::module_ status = m.def_submodule("StepStatus", R"doc(Bits of StepResult.status a caller must look at:
  ENTERED_SET / LEFT_SET  mode switches, with event_time;
  STUCK                   in z0, at rest for stuck_time while ||p|| > rest_speed:
                          only the trivial trajectory is viable (DESIGN point 5);
  OUTSIDE_WINDOW          t not in tau: the robot is given the stop input;
  EMPTY_SET               C_s and C_h became empty at run time (fallback: follow p
                          subject to C_h alone if C_h is not empty, else stop);
  THIN_SET                a set update left C_s thinner than the model's
                          min_reachable_radius.)doc");
  status.attr("NONE") = StepStatus::kNone;
  status.attr("ENTERED_SET") = StepStatus::kEnteredSet;
  status.attr("LEFT_SET") = StepStatus::kLeftSet;
  status.attr("STUCK") = StepStatus::kStuck;
  status.attr("OUTSIDE_WINDOW") = StepStatus::kOutsideWindow;
  status.attr("EMPTY_SET") = StepStatus::kEmptySet;
  status.attr("THIN_SET") = StepStatus::kThinSet;

  py::class_<StepResult>(m, "StepResult", "One automaton step: the input to hold over [t, t + dt] and what happened.")
      .def_property_readonly("u", [](const StepResult& r) { return to_array(r.u); }, "The input to hold over [t, t + dt].")
      .def_readonly("mode", &StepResult::mode, "The mode in force over [t, t + dt].")
      .def_readonly("status", &StepResult::status, "StepStatus bits.")
      .def_readonly("event_time", &StepResult::event_time,
                    "For ENTERED_SET / LEFT_SET: the located crossing time (motion) or the time of the set jump.")
      .def_readonly("soft_violation", &StepResult::soft_violation, "max_violation(C_s, x) at the sample.")
      .def_readonly("hard_violation", &StepResult::hard_violation, "max_violation(C_h, x) at the sample.")
      .def("has", &StepResult::has, py::arg("bit"))
      .def_property_readonly("entered_set", [](const StepResult& r) { return r.has(StepStatus::kEnteredSet); })
      .def_property_readonly("left_set", [](const StepResult& r) { return r.has(StepStatus::kLeftSet); })
      .def_property_readonly("stuck", [](const StepResult& r) { return r.has(StepStatus::kStuck); })
      .def_property_readonly("outside_window", [](const StepResult& r) { return r.has(StepStatus::kOutsideWindow); })
      .def_property_readonly("empty_set", [](const StepResult& r) { return r.has(StepStatus::kEmptySet); })
      .def_property_readonly("thin_set", [](const StepResult& r) { return r.has(StepStatus::kThinSet); })
      .def("as_dict", &result_dict, "u, mode, status, event_time, soft_violation, hard_violation as a dict.")
      .def("__repr__", [](const StepResult& r) {
        std::ostringstream o;
        o << "StepResult(u=[" << r.u.transpose() << "], mode=" << to_string(r.mode) << ", status=" << r.status
          << ", event_time=" << r.event_time << ")";
        return o.str();
      });

  py::class_<BehaviorAutomaton>(m, "BehaviorAutomaton", R"doc(
The behavior automaton Gamma(C_tau, p) of Eq. (8) and Fig. 2, for one robot.

  z0 Mode.VIABLE      position in C_s: the behavior-active controller V0
                      (Eq. (9)) made sampled-data exact: u = argmin ||f(q,u) - p||
                      over inputs whose held motion over [t, t + dt] stays in
                      C_s and C_h at every instant (= pi(p, F(q, U)), Eq. (5),
                      whenever that is admissible);
  z1 Mode.NOT_VIABLE  outside C_s: the model's stabilizer (Eqs. (13)-(15))
                      toward the target point of C_s, made admissible for C_h.

Guards at each sample: z1 -> z0 when max_violation(C_s, x) <= tol_in, z0 -> z1
when > 8*tol_in (hysteresis), tol_in = 64*eps*scale. A switch is reported with
the located crossing time (motion) or the time of the set jump (update_sets).
The z1 target is the Chebyshev center of C (DESIGN point 4).

The model must be kept alive (this object keeps a reference). dt > 0 is the
control period. Raises InputError if model is None, BehaviorError if the
behavior is invalid, its set is empty, or its bounded soft set is thinner than
model.min_reachable_radius(dt).
)doc")
      .def(py::init([](std::shared_ptr<RobotModel> model, const Behavior& behavior, double dt, double stuck_time,
                       double rest_speed) {
             // pybind11 passes None as an empty holder; the automaton keeps a
             // reference to the model, so it is refused here.
             if (!model) {
               throw InputError("BehaviorAutomaton: behavior '" + behavior.name +
                                "' needs a model (a Unicycle, a CarLike, ...), got None");
             }
             AutomatonOptions o;
             o.stuck_time = stuck_time;
             o.rest_speed = rest_speed;
             return std::make_unique<BehaviorAutomaton>(*model, behavior, dt, o);
           }),
           py::arg("model"), py::arg("behavior"), py::arg("dt"), py::arg("stuck_time") = 1.0,
           py::arg("rest_speed") = 1e-9, py::keep_alive<1, 2>(),
           "stuck_time [s] > 0: at rest in z0 with p != 0 this long raises STUCK; rest_speed > 0: below it "
           "||f(q,u)|| counts as at rest, above it ||p|| counts as non-zero.")
      .def(
          "reset",
          [](BehaviorAutomaton& a, double t, const Array& q) {
            a.reset(t, to_state(q, "BehaviorAutomaton.reset: q", a.model().state_size()));
          },
          py::arg("t"), py::arg("q"),
          "Sets the initial mode from q at time t (no event) and clears the history. Call before the first step().")
      .def(
          "step",
          [](BehaviorAutomaton& a, double t, const Array& q) {
            return a.step(t, to_state(q, "BehaviorAutomaton.step: q", a.model().state_size()));
          },
          py::arg("t"), py::arg("q"),
          "One control step at sample time t with state q: guards, then the command to hold over [t, t + dt].\n"
          "Steps come every dt: a t that is not one period after the previous step's raises BehaviorError\n"
          "(after a gap, call reset(t, q) first). A step whose profile raised (a Python callable's exception\n"
          "or bad value, which reaches the caller) leaves the automaton as it was: retry it at the same t.")
      .def(
          "run",
          [](BehaviorAutomaton& a, const Array& q0, std::int64_t steps, double t0, bool reset) {
            if (steps < 0) throw InputError("BehaviorAutomaton.run: steps = " + std::to_string(steps) + " must be >= 0");
            const RobotModel& model = a.model();
            const int n = model.state_size(), mi = model.input_size();
            StateVector q = to_state(q0, "BehaviorAutomaton.run: q0", n);
            py::array_t<double> t_out(steps + 1), q_out({steps + 1, static_cast<std::int64_t>(n)}),
                u_out({steps, static_cast<std::int64_t>(mi)}), event_out(steps), soft_out(steps), hard_out(steps);
            py::array_t<std::int8_t> mode_out(steps);
            py::array_t<std::uint32_t> status_out(steps);
            double* tp = t_out.mutable_data();
            double* qp = q_out.mutable_data();
            double* up = u_out.mutable_data();
            double* ep = event_out.mutable_data();
            double* sp = soft_out.mutable_data();
            double* hp = hard_out.mutable_data();
            std::int8_t* mp = mode_out.mutable_data();
            std::uint32_t* stp = status_out.mutable_data();
            std::int64_t done = 0;
            {
              py::gil_scoped_release nogil;
              const double dt = a.dt();
              if (reset) a.reset(t0, q);
              for (std::int64_t k = 0; k < steps; ++k) {
                const double t = t0 + static_cast<double>(k) * dt;
                tp[k] = t;
                for (int i = 0; i < n; ++i) qp[k * n + i] = q[i];
                const StepResult r = a.step(t, q);
                for (int i = 0; i < mi; ++i) up[k * mi + i] = r.u[i];
                mp[k] = static_cast<std::int8_t>(r.mode);
                stp[k] = r.status;
                ep[k] = r.event_time;
                sp[k] = r.soft_violation;
                hp[k] = r.hard_violation;
                q = model.advance(q, r.u, dt);
                done = k + 1;
              }
              tp[done] = t0 + static_cast<double>(done) * dt;
              for (int i = 0; i < n; ++i) qp[done * n + i] = q[i];
            }
            py::dict out;
            out["t"] = t_out;
            out["q"] = q_out;
            out["u"] = u_out;
            out["mode"] = mode_out;
            out["status"] = status_out;
            out["event_time"] = event_out;
            out["soft_violation"] = soft_out;
            out["hard_violation"] = hard_out;
            return out;
          },
          py::arg("q0"), py::arg("steps"), py::arg("t0") = 0.0, py::arg("reset") = true,
          R"doc(Runs `steps` control steps in C++ (no Python per step): at t_k = t0 + k*dt,
r = step(t_k, q_k), then q_{k+1} = model.advance(q_k, r.u, dt). With reset
(default) reset(t0, q0) is called first; without it, t0 must be one period
after the automaton's last step (steps come every dt). Returns a dict of arrays:
t (steps+1,), q (steps+1, n), u (steps, m), mode (steps,) int8 (0 viable,
1 not viable), status (steps,) uint32 StepStatus bits, event_time,
soft_violation, hard_violation (steps,). Same numbers as the equivalent
Python loop over step() and advance().)doc")
      .def(
          "update_sets",
          [](BehaviorAutomaton& a, const Polytope& soft, const Polytope& hard, double t, const Array& v) {
            return a.update_sets(soft, hard, t, to_vector2(v, "BehaviorAutomaton.update_sets: set_velocity"));
          },
          py::arg("soft"), py::arg("hard"), py::arg("t"), py::arg("set_velocity") = std::vector<double>{0.0, 0.0},
          "The supervisor's update (Fig. 1): C jumps to (soft, hard) at time t, moving at set_velocity [m/s] (the "
          "z1 feed-forward). The mode is re-evaluated at the next step(). Returns the EMPTY_SET / THIN_SET bits that "
          "apply to the new sets.")
      .def("update_profile", py::overload_cast<const VelocityProfile&>(&BehaviorAutomaton::update_profile), py::arg("profile"),
           "Replaces the profile; takes effect at the next step().")
      .def(
          "update_window",
          [](BehaviorAutomaton& a, const py::object& w) {
            a.update_window(window_of(w, "BehaviorAutomaton.update_window: window"));
          },
          py::arg("window"), "Replaces the time window (a TimeWindow, a pair (t0, t1) or None).")
      .def_property_readonly("mode", &BehaviorAutomaton::mode)
      .def_property_readonly("is_stuck", &BehaviorAutomaton::is_stuck)
      .def_property_readonly("behavior", &BehaviorAutomaton::behavior)
      .def_property_readonly("dt", &BehaviorAutomaton::dt)
      .def_property_readonly("target", [](const BehaviorAutomaton& a) { return to_array(a.target()); },
                             "The z1 target (DESIGN point 4) currently in force.");
}

}  // namespace viabot::python
