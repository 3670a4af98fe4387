// Robot model bindings (include/viabot/models/*.hpp).
#include <cmath>
#include <memory>
#include <vector>

#include "common.hpp"
#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"
#include "viabot/models/car_like.hpp"
#include "viabot/models/unicycle.hpp"

namespace viabot::python {
namespace {

// The models' C++ members take finite states, inputs and times as given
// (their callers in the library never pass others); from Python, anything
// else is refused here with its name rather than turned into NaNs.
template <class V>
V finite(V v, const char* what) {
  if (!v.allFinite()) throw InputError(std::string(what) + " must be finite (no NaN or infinity)");
  return v;
}
StateVector state(const RobotModel& m, const Array& q, const char* what) {
  return finite(to_state(q, what, m.state_size()), what);
}
InputVector input(const RobotModel& m, const Array& u, const char* what) {
  return finite(to_input(u, what, m.input_size()), what);
}
double held_time(double dt, const char* what) {
  if (!(dt >= 0) || !std::isfinite(dt)) {
    throw InputError(std::string(what) + " must be a finite number >= 0 s (got " + format_value(dt) + ")");
  }
  return dt;
}

double control_period(double dt, const char* what) {
  if (!(dt > 0) || !std::isfinite(dt)) {
    throw InputError(std::string(what) + " must be a finite number > 0 s (got " + format_value(dt) + ")");
  }
  return dt;
}
double finite_number(double x, const char* what) {
  if (!std::isfinite(x)) throw InputError(std::string(what) + " must be finite (no NaN or infinity)");
  return x;
}

// path_support()'s closed forms take the normal as a unit vector: a zero one
// gives a support of 0 for any motion and a NaN one NaN, a longer one a
// support scaled by its length. The tolerance admits a normal normalized in
// floating point (0.6, 0.8 has length 1 + 1.1e-16).
constexpr double kUnitNormalTolerance = 1e-9;
Vector2 unit_normal(const Array& normal, const char* what) {
  const Vector2 n = to_vector2(normal, what);
  if (!n.allFinite() || !(std::abs(n.norm() - 1.0) <= kUnitNormalTolerance)) {
    throw InputError(std::string(what) + " must be a unit vector (finite, with |normal| = 1 within " +
                     format_value(kUnitNormalTolerance) + "), got (" + format_exact(n.x()) + ", " +
                     format_exact(n.y()) + ") of length " + format_value(n.norm()));
  }
  return n;
}

std::vector<PathConstraint> constraints_of(const Array& rows) {
  const auto r = to_matrix(rows, "nearest_admissible_input: constraints", 3);
  std::vector<PathConstraint> out(static_cast<std::size_t>(r.rows()));
  for (Eigen::Index i = 0; i < r.rows(); ++i) {
    const Vector2 n(r(i, 0), r(i, 1));
    const double norm = n.norm();
    if (!(norm > 0.0) || !std::isfinite(norm) || !std::isfinite(r(i, 2))) {
      throw InputError("nearest_admissible_input: constraint row " + std::to_string(i) +
                       " must have a finite non-zero normal and a finite allowed growth");
    }
    out[i] = {n / norm, r(i, 2)};
  }
  return out;
}

}  // namespace

void bind_models(py::module_& m) {
  py::class_<AdmissibleInput>(m, "AdmissibleInput",
                              "The active controller's command: the input nearest to the profile among those whose "
                              "held motion satisfies every path constraint.")
      .def_property_readonly("u", [](const AdmissibleInput& a) { return to_array(a.u); }, "The input.")
      .def_readonly("cost", &AdmissibleInput::cost, "||f(q, u) - p||^2, the squared distance in velocity space.")
      .def_readonly("is_projection", &AdmissibleInput::is_projection,
                    "True when u is the paper's projection pi(p, F(q, U)) itself (Eq. (5)): no constraint changed "
                    "it.")
      .def("__repr__", [](const AdmissibleInput& a) {
        return "AdmissibleInput(u=[" + std::to_string(a.u[0]) + ", " + std::to_string(a.u[1]) +
               "], cost=" + std::to_string(a.cost) + ", is_projection=" + (a.is_projection ? "True" : "False") + ")";
      });

  py::class_<RobotModel, std::shared_ptr<RobotModel>>(m, "RobotModel", R"doc(
A robot model is the differential inclusion of Eqs. (1)-(3):

    qdot = f(q, u),  u in U,        qdot in F(q, U) = { f(q, u) : u in U },

with U a compact convex polygon (a box for the unicycle, a triangle for the
car) and a stop input u* with f(q, u*) = 0 (Eq. (2)). States begin with the
planar pose q = (x, y, theta) in the world frame (SI units, theta counter-
clockwise from the world x axis, wrapped to (-pi, pi]). Viable sets constrain
the position (x, y); the heading is free.

Sampled-data semantics: a controller holds u over [t, t + dt]. advance() is
the exact motion under the held input, and path_support() the largest value
a linear functional of the position takes along it.
)doc")
      .def_property_readonly("type_name", [](const RobotModel& r) { return std::string(r.type_name()); },
                             "'unicycle', 'car', ... as written in scenario files.")
      .def_property_readonly("state_size", &RobotModel::state_size, "n, the size of q (>= 3: x, y, theta first).")
      .def_property_readonly("input_size", &RobotModel::input_size, "m, the size of u.")
      .def_property_readonly("input_set", &RobotModel::input_set, "U, a compact convex Polytope in R^m.")
      .def(
          "velocity",
          [](const RobotModel& r, const Array& q, const Array& u) {
            return to_array(r.velocity(state(r, q, "velocity: q"), input(r, u, "velocity: u")));
          },
          py::arg("q"), py::arg("u"), "f(q, u) of Eq. (1), an n-vector.")
      .def(
          "stop_input", [](const RobotModel& r, const Array& q) { return to_array(r.stop_input(state(r, q, "stop_input: q"))); },
          py::arg("q"), "u* of Eq. (2): f(q, u*) = 0, u* in U.")
      .def(
          "advance",
          [](const RobotModel& r, const Array& q, const Array& u, double dt) {
            return to_array(
                r.advance(state(r, q, "advance: q"), input(r, u, "advance: u"), held_time(dt, "advance: dt")));
          },
          py::arg("q"), py::arg("u"), py::arg("dt"),
          "The state after holding u for dt >= 0 from q (exact for the unicycle and the car; theta wrapped to "
          "(-pi, pi]).")
      .def(
          "rollout",
          [](const RobotModel& r, const Array& q0, const Array& inputs, double dt) {
            StateVector q = state(r, q0, "rollout: q0");
            held_time(dt, "rollout: dt");
            const auto u = finite(to_matrix(inputs, "rollout: inputs", r.input_size()), "rollout: inputs");
            Polytope::Matrix out(u.rows() + 1, r.state_size());
            out.row(0) = q.transpose();
            for (Eigen::Index k = 0; k < u.rows(); ++k) {
              q = r.advance(q, u.row(k).transpose(), dt);
              out.row(k + 1) = q.transpose();
            }
            return to_array_2d(out);
          },
          py::arg("q0"), py::arg("inputs"), py::arg("dt"),
          "Holds each row of a (k, m) input array for dt in turn, from q0: the (k + 1, n) array of states, q0 "
          "first (advance() looped in C++).")
      .def(
          "project_velocity",
          [](const RobotModel& r, const Array& q, const Array& p) {
            return to_array(r.project_velocity(state(r, q, "project_velocity: q"), state(r, p, "project_velocity: p")));
          },
          py::arg("q"), py::arg("p"),
          "argmin_{u in U} ||f(q, u) - p||: the model's own projection onto F(q, U) (Eq. (5)), returned as the input "
          "that realizes it. p is an n-vector.")
      .def(
          "path_support",
          [](const RobotModel& r, const Array& q, const Array& u, double dt, const Array& normal) {
            return r.path_support(state(r, q, "path_support: q"), input(r, u, "path_support: u"),
                                  held_time(dt, "path_support: dt"), unit_normal(normal, "path_support: normal"));
          },
          py::arg("q"), py::arg("u"), py::arg("dt"), py::arg("normal"),
          "max over s in [0, dt] of normal.(pos(s) - pos(0)) along the held motion (>= 0, since s = 0 is included). "
          "normal must be a unit vector (|normal| = 1 within 1e-9; InputError otherwise). Closed form for arc "
          "motion.")
      .def(
          "nearest_admissible_input",
          [](const RobotModel& r, const Array& q, const Array& p, double dt, const Array& constraints) {
            const auto c = constraints_of(constraints);
            return r.nearest_admissible_input(state(r, q, "nearest_admissible_input: q"),
                                              state(r, p, "nearest_admissible_input: p"),
                                              held_time(dt, "nearest_admissible_input: dt"), c);
          },
          py::arg("q"), py::arg("p"), py::arg("dt"), py::arg("constraints") = py::array_t<double>(),
          "argmin ||f(q, u) - p|| over u in U such that, holding u for dt, every constraint holds (sampled-data "
          "viability, DESIGN point 3). constraints is a (k, 3) array of rows (n_x, n_y, allowed_growth): over the "
          "interval the position may advance along the unit normal n by at most allowed_growth >= 0 (normals are "
          "normalized here). The stop input is always admissible, so a result always exists.")
      .def(
          "stabilizing_input",
          [](const RobotModel& r, const Array& q, const Array& target, const Array& target_velocity, double dt,
             bool driving) {
            StabilizerMemory mem{driving};
            const char* target_name = "stabilizing_input: target";
            const char* velocity_name = "stabilizing_input: target_velocity";
            const InputVector u = r.stabilizing_input(
                state(r, q, "stabilizing_input: q"), finite(to_vector2(target, target_name), target_name),
                finite(to_vector2(target_velocity, velocity_name), velocity_name),
                held_time(dt, "stabilizing_input: dt"), mem);
            return py::make_tuple(to_array(u), mem.driving);
          },
          py::arg("q"), py::arg("target"), py::arg("target_velocity") = std::vector<double>{0.0, 0.0},
          py::arg("dt") = 0.0, py::arg("driving") = false,
          "The behavior-inactive controller (Sec. 4.2): an input in U that drives the position towards `target`, "
          "a point moving at `target_velocity` (feed-forward, DESIGN point 2). With dt > 0 the command is limited "
          "so that one held step does not overshoot. `driving` is the alignment-hysteresis memory; returns "
          "(u, driving) with the memory after the call.")
      .def(
          "min_reachable_radius",
          [](const RobotModel& r, double dt) {
            return r.min_reachable_radius(control_period(dt, "min_reachable_radius: dt"));
          },
          py::arg("dt"),
          "The smallest Chebyshev radius of a set the stabilizer is guaranteed to enter in finite time at control "
          "period dt (finite, > 0). Behaviors refuse thinner viable sets.")
      .def_property_readonly("max_speed", &RobotModel::max_speed,
                             "An upper bound on the speed ||d pos/dt|| over U.")
      .def("__repr__", [](const RobotModel& r) { return "<viabot model " + std::string(r.type_name()) + ">"; });

  py::class_<ArcModel, RobotModel, std::shared_ptr<ArcModel>>(m, "ArcModel", R"doc(
Planar robots driven by a forward speed v and a turn rate w, q = (x, y, theta):

    f(q, u) = (v cos theta, v sin theta, w),
    U = { (v, w) : r*|w| <= v <= v_max, |w| <= W },

a box for r = 0 (the unicycle, Eq. (12)) and a triangle for r > 0 (a car that
turns no tighter than radius r). Held inputs trace segments and circular arcs,
so advance() and path_support() are exact closed forms.
)doc")
      .def_property_readonly("v_max", &ArcModel::v_max, "[m/s]")
      .def_property_readonly("omega_bound", &ArcModel::omega_bound, "W, the bound on |w| [rad/s].")
      .def_property_readonly("turn_radius", &ArcModel::turn_radius, "r, the minimum turning radius (0 for the unicycle).")
      .def(
          "contains_input", [](const ArcModel& a, const Array& u) { return a.contains_input(input(a, u, "contains_input: u")); },
          py::arg("u"), "Exact membership in U, with the same expressions the model enforces.")
      .def(
          "project_input",
          [](const ArcModel& a, double v, double w) {
            return to_array(
                a.project_input(finite_number(v, "project_input: v"), finite_number(w, "project_input: w")));
          },
          py::arg("v"), py::arg("w"), "The point of U nearest to (v, w) (Euclidean in the (v, w) plane); v, w finite.");

  py::class_<Unicycle, ArcModel, std::shared_ptr<Unicycle>>(m, "Unicycle", R"doc(
The paper's unicycle, Eqs. (11)-(12):

    qdot = (v cos theta, v sin theta, w),   U = [0, v_max] x w_scale*[-w_max, w_max],

w_scale = 1/2 by default (the paper's 1/2 in Eq. (12)). The inactive
controller is Eq. (14) with an alignment band: start driving when
|alpha| < align_on, stop when |alpha| > align_off (DESIGN point 2).
Raises ModelError "unicycle: parameter <name> = <value> is not allowed; it must be ...".
)doc")
      .def(py::init([](double v_max, double w_max, double w_scale, double align_on, double align_off) {
             return std::make_shared<Unicycle>(Unicycle::Parameters{v_max, w_max, w_scale, align_on, align_off});
           }),
           // The defaults are the C++ ones (Unicycle::Parameters), read here so they cannot drift apart.
           py::arg("v_max") = Unicycle::Parameters{}.v_max, py::arg("w_max") = Unicycle::Parameters{}.w_max,
           py::arg("w_scale") = Unicycle::Parameters{}.w_scale, py::arg("align_on") = Unicycle::Parameters{}.align_on,
           py::arg("align_off") = Unicycle::Parameters{}.align_off,
           "v_max [m/s] > 0, w_max [rad/s] > 0, w_scale in (0, 1], 0 < align_on < align_off < pi [rad]; the "
           "defaults are Unicycle::Parameters'.")
      .def_property_readonly("w_max", [](const Unicycle& u) { return u.parameters().w_max; })
      .def_property_readonly("w_scale", [](const Unicycle& u) { return u.parameters().w_scale; })
      .def_property_readonly("align_on", [](const Unicycle& u) { return u.parameters().align_on; })
      .def_property_readonly("align_off", [](const Unicycle& u) { return u.parameters().align_off; });

  py::class_<CarLike, ArcModel, std::shared_ptr<CarLike>>(m, "CarLike", R"doc(
A car-like robot: forward only, turning no tighter than radius r_min,

    qdot = (v cos theta, v sin theta, w),   U = { (v, w) : 0 <= v <= v_max, |w| <= v / r_min },

the triangle with vertices (0, 0), (v_max, -v_max/r_min), (v_max, v_max/r_min).
Its inactive controller pursues the target along circular arcs.
Raises ModelError "car: parameter <name> = <value> is not allowed; it must be ...".
)doc")
      .def(py::init([](double v_max, double r_min) { return std::make_shared<CarLike>(v_max, r_min); }),
           py::arg("v_max") = CarLike::Parameters{}.v_max, py::arg("r_min") = CarLike::Parameters{}.r_min,
           "v_max [m/s] > 0, r_min [m] > 0.")
      .def_property_readonly("r_min", [](const CarLike& c) { return c.parameters().r_min; });
}

}  // namespace viabot::python
