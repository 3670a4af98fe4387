#pragma once
// Held-input motion of a planar robot with inputs (v, ω): forward speed v
// along the heading, turn rate ω. Holding (v, ω) for s seconds from the pose
// (x, y, θ) traces a segment (ω = 0) or a circular arc of radius v/|ω|:
//
//     pos(s) − pos(0) = v·s·sinc(ωs/2)·(cos(θ + ωs/2), sin(θ + ωs/2)),
//     θ(s)            = θ + ωs,                       sinc(a) = sin(a)/a.
//
// This chord form has no cancellation as ω → 0 (the textbook form
// v(sin(θ+ωs) − sin θ)/ω loses every digit there); it is exact for ω = 0.
//
// Support of the held path along a unit normal n. With ψ the angle from n to
// the heading (cos ψ = n·h, sin ψ = n × h), the normal component
//
//     g(s) = n·(pos(s) − pos(0)) = v·s·sinc(ωs/2)·cos(ψ + ωs/2),
//     g′(s) = v·cos(ψ + ωs),
//
// is largest over [0, dt] either at an end (s = 0 gives 0, s = dt gives g(dt))
// or at the interior point where the heading passes the direction
// perpendicular to n while turning back inwards (g′ changes from + to −):
// for ω > 0 that is ψ + ωs ≡ π/2, reached after turning δ₊ = (π/2 − ψ) mod 2π,
// and there g = v·(1 − cos δ₊)/ω = v·2 sin²(δ₊/2)/ω, the global maximum of g.
// For ω < 0 mirror: δ₋ = (π/2 + ψ) mod 2π. Both δ's depend on the facet and
// the heading only, so they are computed once per facet (FacetFrame) and the
// per-ω work is one sincos shared by all facets (ArcStep).
//
// For v ≥ 0 the path scales linearly with v at fixed ω, so
//     max_s g(s) = v·M(ω),  M(ω) = unit_arc_support(...) ∈ [0, dt];
// this is what makes the sampled-data search one-dimensional.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "viabot/core/numeric.hpp"

namespace viabot::arc {

/// sin(a)/a, with its Taylor series near 0 (relative error < 1e-30 there).
inline double sinc(double a) {
  const double a2 = a * a;
  if (a2 < 1e-8) return 1.0 - a2 / 6.0 * (1.0 - a2 / 20.0);
  return std::sin(a) / a;
}

/// The trigonometry of one held (ω, dt), shared by every facet.
struct ArcStep {
  double dt = 0.0;
  double omega = 0.0;
  double sin_half = 0.0;  // sin(ω dt / 2)
  double cos_half = 1.0;  // cos(ω dt / 2)
  double chord = 0.0;     // dt·sinc(ω dt / 2): chord length per unit speed
};

inline ArcStep make_step(double omega, double dt) {
  ArcStep st;
  st.dt = dt;
  st.omega = omega;
  const double a = 0.5 * omega * dt;
  st.sin_half = std::sin(a);
  st.cos_half = std::cos(a);
  const double a2 = a * a;
  st.chord = a2 < 1e-8 ? dt * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0)) : st.sin_half / (0.5 * omega);
  return st;
}

/// A facet normal seen from the current heading, for unit forward speed.
struct FacetFrame {
  double cos_psi = 0.0;   // n·h
  double sin_psi = 0.0;   // n × h
  double delta_pos = 0.0; // turn (rad) to the interior maximum when ω > 0, in [0, 2π)
  double delta_neg = 0.0; // the same when ω < 0
  double lift_pos = 0.0;  // 2 sin²(δ₊/2) = 1 − cos δ₊
  double lift_neg = 0.0;  // 2 sin²(δ₋/2)
};

inline double turn_to(double a) {  // a mod 2π in [0, 2π)
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double r = std::fmod(a, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  if (r >= kTwoPi) r = 0.0;
  return r;
}

/// `normal` must be a unit vector; `heading_cos/sin` the heading direction,
/// reversed for backward motion (v < 0).
inline FacetFrame make_frame(double heading_cos, double heading_sin, const Vector2& normal) {
  FacetFrame f;
  f.cos_psi = normal.x() * heading_cos + normal.y() * heading_sin;
  f.sin_psi = normal.x() * heading_sin - normal.y() * heading_cos;
  const double psi = std::atan2(f.sin_psi, f.cos_psi);
  constexpr double kHalfPi = 0.5 * std::numbers::pi;
  f.delta_pos = turn_to(kHalfPi - psi);
  f.delta_neg = turn_to(kHalfPi + psi);
  const double sp = std::sin(0.5 * f.delta_pos);
  const double sn = std::sin(0.5 * f.delta_neg);
  f.lift_pos = 2.0 * sp * sp;
  f.lift_neg = 2.0 * sn * sn;
  return f;
}

/// M(ω) = max_{s∈[0,dt]} n·(pos(s) − pos(0)) for unit forward speed, in [0, dt].
inline double unit_arc_support(const ArcStep& st, const FacetFrame& f) {
  // g(dt) = dt·sinc(a)·cos(ψ + a), a = ω dt / 2.
  double m = st.chord * (f.cos_psi * st.cos_half - f.sin_psi * st.sin_half);
  if (m < 0.0) m = 0.0;
  if (st.omega != 0.0) {
    const double w = std::abs(st.omega);
    const double delta = st.omega > 0.0 ? f.delta_pos : f.delta_neg;
    if (delta <= w * st.dt) {
      const double interior = (st.omega > 0.0 ? f.lift_pos : f.lift_neg) / w;
      if (interior > m) m = interior;
    }
  }
  // The path is no longer than dt per unit speed; clamping keeps rounding
  // from claiming otherwise, which makes the reach prefilter exact.
  return std::min(m, st.dt);
}

/// Displacement of the held input (v, ω) over the step: v·chord·(cos, sin)(θ + a).
inline Vector2 displacement(double theta, double v, const ArcStep& st) {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  // (cos, sin)(θ + a) by the angle-sum formula, reusing the step's sincos.
  const double ca = c * st.cos_half - s * st.sin_half;
  const double sa = s * st.cos_half + c * st.sin_half;
  return {v * st.chord * ca, v * st.chord * sa};
}

}  // namespace viabot::arc
