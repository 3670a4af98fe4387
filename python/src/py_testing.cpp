// viabot._testing: C++ reference computations for the Python property
// tests. Each helper draws seeded random cases with std::mt19937_64 (raw
// engine output converted to double by hand, as the C++ tests do) and
// computes results in C++ only, without the bindings' conversions; the
// Python tests regenerate the same cases from the same seed with their own
// port of the engine, compute through the Python API, and compare.
#include <cmath>
#include <numbers>
#include <random>

#include "common.hpp"
#include "viabot/behavior/behavior_automaton.hpp"
#include "viabot/models/unicycle.hpp"

namespace viabot::python {
namespace {

// u in [0, 1): the top 53 bits of one raw draw.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * unit(rng); }

// The random hull of case i: 3 + raw % 6 points in [-1, 1]^2 (redrawn until
// not collinear is unnecessary: a draw of collinear doubles has probability 0,
// and the test would report it).
std::vector<Vector2> hull_points(std::mt19937_64& rng) {
  const int k = 3 + static_cast<int>(rng() % 6);
  std::vector<Vector2> pts;
  for (int j = 0; j < k; ++j) {
    const double x = uniform(rng, -1.0, 1.0);
    const double y = uniform(rng, -1.0, 1.0);
    pts.emplace_back(x, y);
  }
  return pts;
}

}  // namespace

void bind_testing(py::module_& parent) {
  py::module_ m = parent.def_submodule("_testing", "C++ reference computations for the Python tests.");

  m.def(
      "mt19937_64",
      [](std::uint64_t seed, int n) {
        std::mt19937_64 rng(seed);
        py::array_t<std::uint64_t> out(n);
        for (int i = 0; i < n; ++i) out.mutable_at(i) = rng();
        return out;
      },
      py::arg("seed"), py::arg("n"), "The first n raw outputs of std::mt19937_64(seed).");

  m.def(
      "projection_cases",
      [](std::uint64_t seed, int count) {
        std::mt19937_64 rng(seed);
        py::array_t<double> points({count, 2}), projections({count, 2}), violations(count);
        py::list sets;
        for (int i = 0; i < count; ++i) {
          const Polytope p = Polytope::convex_hull(hull_points(rng));
          const double yx = uniform(rng, -3.0, 3.0);
          const double yy = uniform(rng, -3.0, 3.0);
          const Vector2 y(yx, yy);
          const Vector x = p.project(y);
          points.mutable_at(i, 0) = y.x();
          points.mutable_at(i, 1) = y.y();
          projections.mutable_at(i, 0) = x[0];
          projections.mutable_at(i, 1) = x[1];
          violations.mutable_at(i) = p.max_violation(x);
          sets.append(p);
        }
        py::dict d;
        d["points"] = points;
        d["projections"] = projections;
        d["violations"] = violations;
        d["sets"] = sets;
        return d;
      },
      py::arg("seed"), py::arg("count"),
      "Case i: the convex hull of 3 + raw % 6 points drawn in [-1, 1]^2 (x then y), then a point y in [-3, 3]^2; "
      "returns the sets, the points, their projections and the projections' max_violation.");

  m.def(
      "automaton_cases",
      [](std::uint64_t seed, int count, int steps) {
        std::mt19937_64 rng(seed);
        py::array_t<double> starts({count, 3}), finals({count, 3}), inputs({count, steps, 2});
        py::array_t<std::int8_t> modes({count, steps});
        py::array_t<std::uint32_t> status({count, steps});
        auto in = inputs.mutable_unchecked<3>();
        auto md = modes.mutable_unchecked<2>();
        auto st = status.mutable_unchecked<2>();
        for (int i = 0; i < count; ++i) {
          const double v_max = uniform(rng, 0.1, 0.3);
          const double w_max = uniform(rng, 0.5, 2.0);
          const int facets = 3 + static_cast<int>(rng() % 10);
          const double radius = uniform(rng, 0.2, 0.5);
          const double cx = uniform(rng, -0.3, 0.3);
          const double cy = uniform(rng, -0.3, 0.3);
          const double rotation = uniform(rng, 0.0, 2.0 * std::numbers::pi);
          const double a = uniform(rng, 0.0, 1.0);
          const double b = uniform(rng, -1.0, 1.0);
          StateVector q(3);
          q[0] = uniform(rng, -1.0, 1.0);
          q[1] = uniform(rng, -1.0, 1.0);
          q[2] = uniform(rng, -std::numbers::pi, std::numbers::pi);
          const Unicycle model(v_max, w_max);
          Behavior beh;
          beh.name = "case";
          beh.soft_set = Polytope::regular_polygon(facets, radius, Vector2(cx, cy), rotation);
          beh.profile = VelocityProfile::sum({VelocityProfile::forward().scaled(a), VelocityProfile::turn_left().scaled(b)});
          const double dt = 0.05;
          BehaviorAutomaton automaton(model, beh, dt);
          for (int j = 0; j < 3; ++j) starts.mutable_at(i, j) = q[j];
          automaton.reset(0.0, q);
          for (int k = 0; k < steps; ++k) {
            const StepResult r = automaton.step(static_cast<double>(k) * dt, q);
            in(i, k, 0) = r.u[0];
            in(i, k, 1) = r.u[1];
            md(i, k) = static_cast<std::int8_t>(r.mode);
            st(i, k) = r.status;
            q = model.advance(q, r.u, dt);
          }
          for (int j = 0; j < 3; ++j) finals.mutable_at(i, j) = q[j];
        }
        py::dict d;
        d["starts"] = starts;
        d["finals"] = finals;
        d["inputs"] = inputs;
        d["modes"] = modes;
        d["status"] = status;
        return d;
      },
      py::arg("seed"), py::arg("count"), py::arg("steps"),
      "Case i draws, in this order: v_max in [0.1, 0.3], w_max in [0.5, 2], facets = 3 + raw % 10, radius in "
      "[0.2, 0.5], center in [-0.3, 0.3]^2, rotation in [0, 2 pi), a in [0, 1), b in [-1, 1), start x, y in "
      "[-1, 1], theta in [-pi, pi]. It runs Unicycle(v_max, w_max) with the behavior (regular polygon, profile "
      "a*forward + b*turn_left) at dt = 0.05 from t = 0 for `steps` steps: step(k*dt, q), then advance.");
}

}  // namespace viabot::python
