#pragma once
// A car-like robot: forward only, turning no tighter than radius r_min,
//
//     q̇ = (v cos θ, v sin θ, ω),   U = { (v, ω) : 0 ≤ v ≤ v_max, |ω| ≤ v / r_min },
//
// the triangle with vertices (0, 0), (v_max, −v_max/r_min), (v_max, v_max/r_min)
// in the (v, ω) plane (not a box: turning needs speed). The stop input (0, 0)
// is its apex. Held inputs, the projection onto F(q, U) and the sampled-data
// command are ArcModel's (exact arcs; for fixed ω the admissible speeds are
// [r_min|ω|, min(v_max, V(ω))]).
//
// Behavior-inactive controller: the car cannot turn in place, so it pursues
// the target along circular arcs. With ρ = target − pos, d the desired
// velocity (ArcModel::desired_velocity: target velocity c plus the approach
// speed s = v_max·tanh(‖ρ‖) toward the target), α the bearing of the target
// from the heading, and the minimum turning circle on the target's side (the
// circle of radius r_min tangent to the heading at pos):
//   - target outside that circle and ahead (|α| ≤ π/2): pure pursuit, the arc
//     tangent to the heading through the target, curvature κ = 2 sin α / ‖ρ‖
//     (|κ| ≤ 1/r_min exactly because the target is outside the circle);
//     v = min(v_max, ‖d‖), ω = v·κ. Holding it keeps the car on the same
//     circle, so sampling does not disturb it.
//   - target outside that circle and behind (|α| > π/2): turn at the minimum
//     radius toward it, v = v_max, ω = ±v_max/r_min.
//   - target inside that circle: no arc of U reaches it; drive straight,
//     v = v_max, ω = 0, until it is outside.
// A static target is reached (pursuit arcs end on it); a target moving at
// ‖c‖ < v_max is usually caught from behind along the pursuit arcs, but not
// always: the car can close in with a small lateral offset, find the target
// inside its turning circle, overtake it and loop at r_min, and repeat (in
// the tests 3 of 200 random runs with ‖c‖ ≤ 0.8 v_max cycle like this; a
// lateral-offset-aware law is future work).
//
// min_reachable_radius(dt) = 2·v_max·dt + scaled_tolerance(1) as for the
// unicycle: the pursuit ends on the target itself, the last held step
// can overshoot it by at most v_max·dt, and r_min does not enter because the
// straight and minimum-radius phases only bring the target outside the
// turning circles, after which pursuit takes over.
#include "viabot/models/arc_model.hpp"

namespace viabot {

class CarLike final : public ArcModel {
 public:
  struct Parameters {
    double v_max = 0.1;   // [m/s], > 0
    double r_min = 0.1;   // [m], > 0
  };

  /// Throws ModelError "car: parameter <name> = <value> is not allowed; it must be ...".
  explicit CarLike(const Parameters& params);
  CarLike(double v_max, double r_min);

  std::string_view type_name() const override { return "car"; }

  using ArcModel::stabilizing_input;
  InputVector stabilizing_input(const StateVector& q, const Vector2& target,
                                const Vector2& target_velocity, double dt,
                                StabilizerMemory& memory) const override;
  double min_reachable_radius(double dt) const override;

  const Parameters& parameters() const { return params_; }

 private:
  Parameters params_;
};

}  // namespace viabot
