#pragma once
// ArcModel: the common part of planar robots driven by a forward speed v and
// a turn rate ω, with state q = (x, y, θ) and
//
//     f(q, u) = (v cos θ, v sin θ, ω),
//     U = { (v, ω) : r·|ω| ≤ v ≤ v_max,  |ω| ≤ W },
//
// a compact convex polygon in the (v, ω) plane: for r = 0 the box
// [0, v_max] × [−W, W] (the unicycle, Eq. (12)); for r > 0 and W = v_max/r the
// triangle with vertices (0, 0), (v_max, ±v_max/r) (a car that turns no
// tighter than radius r). Held inputs trace segments and circular arcs
// (arc_motion.hpp), so advance() and path_support() are exact closed forms.
//
// Velocity-space distance. With v* = p_x cos θ + p_y sin θ, ω* = p_θ and
// p⊥ = −p_x sin θ + p_y cos θ,
//     ‖f(q, u) − p‖² = (v − v*)² + (ω − ω*)² + p⊥²,
// so π(p, F(q, U)) (Eq. (5)) is the Euclidean projection of (v*, ω*) onto the
// polygon U. project_velocity() computes exactly that, for any convex
// polygon (edges that are axis-parallel are handled by exact clamping, so the
// box case returns clamp(v*), clamp(ω*) to the bit).
//
// Sampled-data viability (DESIGN point 3). For fixed ω the held path scales
// linearly with v ≥ 0, so a PathConstraint (n_i, g_i) reads v·M_i(ω) ≤ g_i with
// M_i = unit_arc_support ≥ 0, and the admissible speeds at ω form the interval
//     [r|ω|, V(ω)],   V(ω) = min(v_max, min_i g_i / M_i(ω)),
// (empty when r|ω| > V(ω); (0, 0) is always admissible). The command minimizes
//     h(ω) = (v(ω) − v*)² + (ω − ω*)²,  v(ω) = clamp(v*, r|ω|, V(ω))
// over ω ∈ [−W, W]. nearest_admissible_input():
//  1. Fast path: the projection π itself, returned with is_projection = true
//     when its held motion satisfies every constraint (one sincos).
//  2. Constraints with g_i ≥ v_max·dt cannot be reached in dt and are dropped
//     (exact: M_i ≤ dt is enforced in floating point).
//  3. Otherwise a deterministic 1-D search. Any ω that beats the best known
//     value h_best lies within R = sqrt(h_best − (clamp(v*,0,v_max) − v*)²) of
//     ω*, so the search runs on the bracket [ω* − R, ω* + R] ∩ [−W, W].
//  3a. Certified candidates: h is evaluated at the bracket's ends, ω*
//     (clamped), the projection's ω, 0 (for the car) and the tangency turn
//     rates, and bounded from below on each interval [a, b] between
//     neighbouring nodes by
//         dist(ω*, [a, b])² + dist(v*, [r·min_{[a,b]}|ω|, V̄])²,
//     V̄ = min(v_max, min_i g_i / min(E_i(a), E_i(b))) over the constraints
//     whose end value E_i(ω) = g(dt)/v ≤ M_i(ω) is provably monotone on
//     [a, b] (the sine of the swept heading angle keeps its sign). An
//     interval whose bound is below h_best − kCostTolerance·(1 + h_best) is
//     bisected, up to kMaxCertifyNodes nodes. When every interval is
//     proven, the best node is returned: its cost is within
//     kCostTolerance·(1 + h) of the global minimum (exactly: the bound is
//     rigorous up to rounding, far below that slack). This answers the
//     common border cases (a facet the heading points out of, ω* beyond W)
//     in 2–6 evaluations. AdmissibleSearchStats::certified tells.
//  3b. If that fails, the robust search: a grid of
//     kGridIntervals + 1 uniform nodes plus ω* (clamped), the projection's ω,
//     0 (for the car) and each constraint's tangency turn rates (where its
//     M_i(ω) leaves 0). The best node is refined by Brent's method (parabolic
//     steps with golden-section safeguard) between the nearest nodes on
//     either side of it (nodes that coincide with it, as ω* and the grid's
//     middle node often do, are passed over) down to
//     |Δω| ≤ kOmegaTolerance·W. The result is the global minimizer up to
//     that tolerance whenever h has a single local minimum between
//     neighbouring nodes; narrower dips than the grid spacing may be missed
//     (the tests compare with a dense brute-force search).
//  Ties: smaller h; then smaller |ω − ω*|; then smaller ω.
//  Admissibility of the result is exact: it is re-checked with the same
//  floating-point expression as path_support(), and v is lowered by ulps if
//  rounding put it over. If the car's v would then drop below r|ω|, the
//  result falls back to the stop input (0, 0) (never observed in tests).
//
// Capacity: up to kMaxNearConstraints constraints within reach are
// preprocessed once per call; any beyond are handled too, at extra cost.
// Negative allowed_growth is treated as 0.
#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "viabot/geometry/polytope.hpp"
#include "viabot/models/arc_motion.hpp"
#include "viabot/models/robot_model.hpp"

namespace viabot {

/// Work done by one nearest_admissible_input() call, for benchmarks and tests.
struct AdmissibleSearchStats {
  bool fast_path = false;     // the projection was admissible
  int near_constraints = 0;   // constraints within reach v_max·dt
  int evaluations = 0;        // evaluations of h(ω) (one sincos each)
  bool certified = false;     // answered by the certified candidates (step 3a)
};

class ArcModel : public RobotModel {
 public:
  static constexpr int kGridIntervals = 8;
  static constexpr double kOmegaTolerance = 1e-12;
  static constexpr int kMaxNearConstraints = 32;
  /// Nodes the certified-candidate step may evaluate before the robust search takes over.
  static constexpr int kMaxCertifyNodes = 12;
  /// Relative cost slack of the certificate: h ≤ min h + kCostTolerance·(1 + h).
  static constexpr double kCostTolerance = 1e-13;

  int state_size() const override { return 3; }
  int input_size() const override { return 2; }
  const Polytope& input_set() const override { return input_set_; }

  StateVector velocity(const StateVector& q, const InputVector& u) const override;
  /// √(v² + ω²): the norm of (v cos θ, v sin θ, ω) without the heading.
  double speed(const StateVector& /*q*/, const InputVector& u) const override {
    return std::sqrt(u[0] * u[0] + u[1] * u[1]);
  }
  InputVector stop_input(const StateVector& q) const override;
  StateVector advance(const StateVector& q, const InputVector& u, double dt) const override;
  /// The heading's trigonometry once for all instants; the same numbers.
  void sample_positions(const StateVector& q, const InputVector& u, double dt,
                        std::span<Vector2> out) const override;
  /// The last instant's position is advance()'s when dt·n/n is dt (n a
  /// power of two, as the simulator's 4): then only the heading is added.
  StateVector advance_sampled(const StateVector& q, const InputVector& u, double dt,
                              std::span<Vector2> out) const override;
  InputVector project_velocity(const StateVector& q, const StateVector& p) const override;
  double path_support(const StateVector& q, const InputVector& u, double dt,
                      const Vector2& normal) const override;
  AdmissibleInput nearest_admissible_input(const StateVector& q, const StateVector& p, double dt,
                                           std::span<const PathConstraint> constraints) const override;
  /// The same, reporting the work done in `stats` (may be null).
  AdmissibleInput nearest_admissible_input(const StateVector& q, const StateVector& p, double dt,
                                           std::span<const PathConstraint> constraints,
                                           AdmissibleSearchStats* stats) const;
  double max_speed() const override { return v_max_; }
  /// The stabilizer without a known period: the sampled form with dt = 0
  /// (no overshoot limits).
  using RobotModel::stabilizing_input;
  InputVector stabilizing_input(const StateVector& q, const Vector2& target, const Vector2& target_velocity,
                                StabilizerMemory& memory) const override {
    return stabilizing_input(q, target, target_velocity, 0.0, memory);
  }

  double v_max() const { return v_max_; }
  /// W, the bound on |ω|.
  double omega_bound() const { return omega_bound_; }
  /// r, the minimum turning radius (0 for the unicycle).
  double turn_radius() const { return turn_radius_; }
  /// Exact membership in U, with the same expressions the model enforces.
  bool contains_input(const InputVector& u) const;
  /// The point of U nearest to (v, ω) (Euclidean in the (v, ω) plane).
  /// Inline for the box (r = 0): there it is the coordinate-wise clamp, the
  /// whole command of an interior step.
  Vector2 project_input(double v, double omega) const {
    if (turn_radius_ == 0.0) return {std::clamp(v, 0.0, v_max_), std::clamp(omega, -omega_bound_, omega_bound_)};
    return project_input_sloped(v, omega);
  }

 protected:
  /// Parameters already validated by the concrete model: v_max > 0, W > 0, r ≥ 0,
  /// and r·W ≤ v_max (W is lowered by ulps if rounding breaks it).
  ArcModel(double v_max, double omega_bound, double turn_radius);
  /// (v, ω) moved into U by clamping ω, then v (a no-op on points of U).
  InputVector clamp_into_input_set(double v, double omega) const;
  /// The stabilizers' desired planar velocity toward a moving target:
  /// d = c + s·ρ/‖ρ‖, s = v_max·tanh(‖ρ‖) (Eq. (14)), and s ≤ ‖ρ‖/dt if dt > 0.
  Vector2 desired_velocity(const Vector2& rho, const Vector2& target_velocity, double dt) const;

 private:
  /// project_input() for r > 0, where U's lower edges are slanted.
  Vector2 project_input_sloped(double v, double omega) const;
  double v_max_;
  double omega_bound_;
  double turn_radius_;
  std::array<Vector2, 4> vertices_;  // U, counter-clockwise, in (v, ω)
  int num_vertices_;
  Polytope input_set_;
};

}  // namespace viabot
