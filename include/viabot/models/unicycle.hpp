#pragma once
// The paper's unicycle, Eqs. (11)–(12):
//
//     q̇ = (v cos θ, v sin θ, ω),   U = [0, v_max] × w_scale·[−w_max, w_max],
//
// w_scale = ½ by default, the paper's ½ in Eq. (12) (DESIGN point 1). Held
// inputs, projection and the sampled-data command are ArcModel's (exact
// segments and arcs; see arc_model.hpp).
//
// Behavior-inactive controller (Sec. 4.2, Eqs. (13)–(15)), with the
// alignment hysteresis of DESIGN point 2 and a feed-forward for moving
// targets. With ρ = target − pos and the target moving at c:
//
//     s = v_max·tanh(‖ρ‖)                      approach speed, Eq. (14)
//         (and s ≤ ‖ρ‖/dt when the period is known: one step cannot overshoot)
//     d = c + s·ρ/‖ρ‖                          desired planar velocity
//     α = wrap(atan2(d) − θ)                   for c = 0, α = β − θ as in the paper
//     ω = w_max·tanh(α)                         (and |ω| ≤ |α|/dt when dt is known)
//         + φ̇ for a moving target (c ≠ 0, dt known): φ̇ the turn rate of
//         d's direction, from the previous sample; all clamped to U
//     v = driving ? clamp(d·(cos θ, sin θ), 0, v_max) : 0
//
// `driving` (StabilizerMemory) turns on when |α| < align_on and off when
// |α| > align_off: rotate in place first, then drive while still correcting
// the heading. The band is wide on purpose (0.3 / 0.9 rad): the direction of
// d turns with a moving set (a formation slot turns with its leader at ω_L),
// and a robot rotating in place lags it by the α at which w_max·tanh(α) =
// ω_L; a band narrower than that lag would never let it start driving. At
// |α| = 0.3 it still drives at cos 0.3 = 96% of d's speed. For c = 0 this is Eq. (14) with the band instead of |α| ≠ 0,
// and L of Eq. (13) decreases along it. For a target moving at ‖c‖ < v_max
// the error obeys ρ̇ = c − v·h ≈ −s·ρ/‖ρ‖ once aligned with d, so ρ → 0 instead
// of lagging at a constant distance (the tests check this on simulated runs).
//
// min_reachable_radius(dt) = 2·v_max·dt + scaled_tolerance(1): the samples of
// a held-input run come to within one step v_max·dt of any target the robot
// can catch (a step that cannot be cut shorter than a period), and the
// factor 2 leaves a full step of margin for a moving target.
#include "viabot/models/arc_model.hpp"

namespace viabot {

class Unicycle final : public ArcModel {
 public:
  struct Parameters {
    double v_max = 0.1;       // [m/s], > 0
    double w_max = 1.0;       // [rad/s], > 0
    double w_scale = 0.5;     // in (0, 1]; |ω| ≤ w_scale·w_max (Eq. (12))
    double align_on = 0.3;    // [rad], start driving when |α| < align_on; in (0, align_off)
    double align_off = 0.9;   // [rad], stop driving when |α| > align_off; in (align_on, π)
  };

  /// Throws ModelError "unicycle: parameter <name> = <value> is not allowed; it must be ...".
  explicit Unicycle(const Parameters& params);
  Unicycle(double v_max, double w_max, double w_scale = 0.5);

  std::string_view type_name() const override { return "unicycle"; }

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
