// Fuzz target: steps of the behavior automaton (Eq. (8), Fig. 2) for a
// unicycle, fed raw numbers for the model, the sets, the profile, the window,
// the time and the state (issue 4 §3).
//
// Properties, checked at every step (a few steps from the fuzzed state, each
// from the state the previous input reached with the model's exact advance):
//  - construction refuses only with InputError (ModelError, GeometryError,
//    BehaviorError: an empty or too thin set, a bad parameter);
//  - step() never throws and never aborts;
//  - u is finite (no NaN) and u ∈ U (within rounding);
//  - in z0 with the position in C = C_s ∩ C_h, the held motion never leaves
//    C between samples: for every facet aᵢ·x ≤ bᵢ of C_s and C_h,
//        aᵢ·pos(s) ≤ max(bᵢ, aᵢ·pos(0)) + tol_in   for s ∈ [0, dt],
//    checked both with the model's path_support (the exact supremum) and on
//    16 sub-sampled advance() points; tol_in = scaled_tolerance of the set's
//    and the position's magnitude (the automaton's own entry tolerance);
//  - in either mode, a hard set the position is in is never left either;
//  - update_sets() with the position as its witness (what the simulator
//    passes) reports the same status bits as without one.
// Any violation aborts (a finding).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <vector>

#include "fuzz_raw.hpp"
#include "viabot/behavior/behavior_automaton.hpp"
#include "viabot/core/error.hpp"
#include "viabot/models/unicycle.hpp"

namespace {

using namespace viabot;
using fuzz::RawInput;

[[noreturn]] void finding(const char* what, double a = 0.0, double b = 0.0) {
  std::fprintf(stderr, "fuzz_automaton_step: %s (%.17g, %.17g)\n", what, a, b);
  std::abort();
}

// A raw double, or (when the choice byte says so) one mapped into [lo, hi]:
// raw values test the refusals, mapped ones reach the stepping code often.
double number(RawInput& in, bool raw, double lo, double hi) { return raw ? in.real() : in.in_range(lo, hi); }

Polytope make_set(RawInput& in, bool raw) {
  switch (in.integer(0, 3)) {
    case 0: {
      const int facets = in.integer(3, 40);
      const double r = number(in, raw, 1e-3, 50.0);
      const Vector2 c{number(in, raw, -50, 50), number(in, raw, -50, 50)};
      return Polytope::regular_polygon(facets, r, c, number(in, raw, -4, 4));
    }
    case 1: {
      const Vector2 lo{number(in, raw, -50, 50), number(in, raw, -50, 50)};
      const Vector2 size{number(in, raw, 1e-3, 50), number(in, raw, 1e-3, 50)};
      return Polytope::box(lo, raw ? Vector2{in.real(), in.real()} : Vector2(lo + size));
    }
    case 2: {
      const int rows = in.integer(0, 6);
      std::vector<Eigen::Vector3d> r(rows);
      for (auto& row : r) row = {number(in, raw, -1, 1), number(in, raw, -1, 1), number(in, raw, -20, 20)};
      return Polytope::from_halfplanes(r);
    }
    default: {
      const int n = in.integer(3, 10);
      std::vector<Vector2> p(n);
      for (auto& q : p) q = {number(in, raw, -50, 50), number(in, raw, -50, 50)};
      return Polytope::convex_hull(p);
    }
  }
}

VelocityProfile make_profile(RawInput& in, bool raw) {
  switch (in.integer(0, 6)) {
    case 0: return VelocityProfile::zero();
    case 1: return VelocityProfile::forward();
    case 2: return VelocityProfile::turn_left();
    case 3: return VelocityProfile::sum({VelocityProfile::forward(), VelocityProfile::turn_left()})
                 .scaled(number(in, raw, -5, 5));
    case 4: {
      StateVector c(3);
      c << number(in, raw, -5, 5), number(in, raw, -5, 5), number(in, raw, -5, 5);
      return VelocityProfile::constant(c);
    }
    case 5: {
      const Vector2 goal{number(in, raw, -60, 60), number(in, raw, -60, 60)};
      const double speed = number(in, raw, 1e-3, 5), heading_gain = number(in, raw, 1e-3, 10);
      return VelocityProfile::go_to(goal, speed, heading_gain, number(in, raw, 0, 1));
    }
    default: {
      const Vector2 w{number(in, raw, -2, 2), number(in, raw, -2, 2)};
      const double turn_rate = number(in, raw, -2, 2);
      return VelocityProfile::track(w, turn_rate, number(in, raw, 0, 10));
    }
  }
}

// max over rows of (a·x − max(b, a·x0)): how far x went past where the
// facet allowed it, starting from x0.
double growth_past(const Polytope& P, const Vector2& x0, const Vector2& x) {
  double worst = -1.0;
  for (int i = 0; i < P.num_facets(); ++i) {
    const Vector2 a(P.A()(i, 0), P.A()(i, 1));
    worst = std::max(worst, a.dot(x) - std::max(P.b()[i], a.dot(x0)));
  }
  return worst;
}

double support_past(const Polytope& P, const RobotModel& model, const StateVector& q, const InputVector& u,
                    double dt) {
  const Vector2 x0(q[0], q[1]);
  double worst = -1.0;
  for (int i = 0; i < P.num_facets(); ++i) {
    const Vector2 a(P.A()(i, 0), P.A()(i, 1));
    const double reach = a.dot(x0) + model.path_support(q, u, dt, a);
    worst = std::max(worst, reach - std::max(P.b()[i], a.dot(x0)));
  }
  return worst;
}

// The held motion from q under u over [0, dt] stays within P's facets
// (growth ≤ tol) by the exact support and on sub-sampled points.
void check_stays(const char* what, const Polytope& P, const RobotModel& model, const StateVector& q,
                 const InputVector& u, double dt, double tol) {
  if (P.is_whole_space()) return;
  const double s = support_past(P, model, q, u, dt);
  if (!(s <= tol)) finding(what, s, tol);
  const Vector2 x0(q[0], q[1]);
  for (int k = 1; k <= 16; ++k) {
    const StateVector qk = model.advance(q, u, dt * k / 16.0);
    const double g = growth_past(P, x0, Vector2(qk[0], qk[1]));
    if (!(g <= tol)) finding(what, g, tol);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  RawInput in(data, size);
  const int choices = in.byte();
  const bool raw_model = (choices & 1) != 0, raw_sets = (choices & 2) != 0;
  const bool raw_profile = (choices & 4) != 0, raw_state = (choices & 8) != 0;
  const bool has_hard = (choices & 16) != 0, has_window = (choices & 32) != 0;
  std::optional<Unicycle> unicycle;
  std::optional<BehaviorAutomaton> automaton;
  Behavior behavior;
  double dt = 0.0, t = 0.0;
  StateVector q(3);
  try {
    const double v_max = number(in, raw_model, 1e-3, 10), w_max = number(in, raw_model, 1e-3, 10);
    unicycle.emplace(v_max, w_max, number(in, raw_model, 1e-3, 1));
    dt = number(in, raw_model, 1e-4, 1.0);
    behavior.name = "fuzz";
    behavior.soft_set = make_set(in, raw_sets);
    if (has_hard) behavior.hard_set = make_set(in, raw_sets);
    behavior.profile = make_profile(in, raw_profile);
    if (has_window) {
      const double t0 = in.in_range(0, 50);
      behavior.window = {t0, t0 + in.in_range(0, 50)};
    }
    t = raw_state ? in.real() : in.in_range(0, 100);
    q << number(in, raw_state, -60, 60), number(in, raw_state, -60, 60), number(in, raw_state, -10, 10);
    // Preconditions of step(): a finite time and a finite state within the
    // coordinate range every loaded scenario is held to.
    if (!std::isfinite(t) || std::abs(t) > 1e9 || !q.allFinite() ||
        std::max(std::abs(q[0]), std::abs(q[1])) > kMaxCoordinate || std::abs(q[2]) > 1e6)
      return 0;

    automaton.emplace(*unicycle, behavior, dt);
  } catch (const InputError&) {
    return 0;  // a clean refusal of the model, the sets, the profile or the behavior
  }
  // From here on nothing may throw: step() promises it, and an exception
  // escaping LLVMFuzzerTestOneInput is a finding.
  {
    const Unicycle& model = *unicycle;
    const Polytope C = behavior.viable_set();
    const double set_scale = std::max(behavior.soft_set.scale(), behavior.hard_set.scale());
    automaton->reset(t, q);
    const int steps = in.integer(1, 4);
    for (int k = 0; k < steps; ++k) {
      const StepResult r = automaton->step(t, q);
      if (r.u.size() != 2 || !r.u.allFinite()) finding("u is not finite", r.u.size() > 0 ? r.u[0] : 0.0);
      const double u_tol = scaled_tolerance(model.input_set().scale());
      if (!model.input_set().contains(r.u, u_tol)) finding("u is not in U", r.u[0], r.u[1]);
      const Vector2 x(q[0], q[1]);
      const double tol = scaled_tolerance(std::max(set_scale, x.cwiseAbs().maxCoeff()));
      const bool usable = !r.has(StepStatus::kEmptySet) && !r.has(StepStatus::kOutsideWindow);
      if (r.mode == Mode::kViable && usable && C.max_violation(x) <= 0.0)
        check_stays("z0 motion leaves C between samples", C, model, q, r.u, dt, tol);
      if (usable && behavior.hard_set.max_violation(x) <= 0.0)
        check_stays("motion leaves the hard set between samples", behavior.hard_set, model, q, r.u, dt, tol);
      q = model.advance(q, r.u, dt);
      t += dt;
      if (!q.allFinite()) finding("state after advance is not finite", q[0], q[1]);
    }
  }
  if ((choices & 64) != 0) {
    // The same update with and without a witness; the sets are the
    // behavior's own, which construction accepted.
    const Vector2 x(q[0], q[1]);
    BehaviorAutomaton plain(*unicycle, behavior, dt), witnessed(*unicycle, behavior, dt);
    const std::uint32_t want = plain.update_sets(behavior.soft_set, behavior.hard_set, t);
    const std::uint32_t got = witnessed.update_sets(behavior.soft_set, behavior.hard_set, t, Vector2::Zero(), &x);
    if (got != want) finding("a witness changes update_sets' status", static_cast<double>(got), static_cast<double>(want));
  }
  return 0;
}
