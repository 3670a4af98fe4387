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
#include <array>
#include <cmath>
#include <numbers>

#include "viabot/core/heading_trig.hpp"
#include "viabot/core/numeric.hpp"

namespace viabot::arc {

/// sin(a)/a, with its Taylor series near 0 (relative error < 1e-30 there).
inline double sinc(double a) {
  const double a2 = a * a;
  if (a2 < 1e-8) return 1.0 - a2 / 6.0 * (1.0 - a2 / 20.0);
  return std::sin(a) / a;
}

/// sin a and cos a. For |a| ≤ kSmallAngle, the half turn of one control
/// period in practice (|ω|·dt/2), by their Taylor series in nested form, at
/// a fifth of libm's cost or less: to a¹⁵ and a¹⁶ for |a| ≤ 1/2, and to a⁹
/// and a⁸ for |a| ≤ kTinyAngle = 1/32 (a typical turn: 0.25 rad/s over
/// 10 ms is 1/800). In both, the first term left out is below 1e-18 of the
/// result, far under half an ulp; the nesting keeps every factor near 1, so
/// both are within about an ulp of the exact values (the tests compare with
/// std::sin and std::cos on both sides of each bound). Beyond, libm.
inline constexpr double kSmallAngle = 0.5;
inline constexpr double kTinyAngle = 1.0 / 32.0;
inline SinCos small_angle_sincos(double a) {
  const double abs_a = std::abs(a);
  if (!(abs_a <= kSmallAngle)) return {std::sin(a), std::cos(a)};
  const double a2 = a * a;
  // Innermost factor first: 1/((2k)(2k+1)) for the sine, 1/((2k−1)(2k)) for
  // the cosine. The tiny-angle tables are the tails of the full ones.
  constexpr std::array kSine{1.0 / 210.0, 1.0 / 156.0, 1.0 / 110.0, 1.0 / 72.0, 1.0 / 42.0, 1.0 / 20.0, 1.0 / 6.0};
  constexpr std::array kCosine{1.0 / 240.0, 1.0 / 182.0, 1.0 / 132.0, 1.0 / 90.0,
                               1.0 / 56.0,  1.0 / 30.0,  1.0 / 12.0,  0.5};
  // Tiny angles: the tails from 1/72 (sine, to a⁹; left out a¹¹/11! ≤
  // 2e-23·|a|) and from 1/56 (cosine, to a⁸; left out a¹⁰/10! ≤ 3e-22).
  constexpr std::size_t kTinyFrom = 3;
  static_assert(kSine[kTinyFrom] == 1.0 / 72.0 && kCosine[kTinyFrom + 1] == 1.0 / 56.0);
  // The two series run side by side, the sine in the first lane of a pair
  // and the cosine in the second: each lane's operations are its own
  // series' (x = 1 − (a²·k)·x, innermost factor first), separately rounded
  // as in scalar code (the vector operations are IEEE's, and nothing is
  // contracted), so the bits are those of the two loops one after the
  // other, in half the instructions. The cosine has one factor more, taken
  // alone first. (Test: SmallAngleSincosIsTheTwoScalarSeriesBitForBit.)
  using Pair = double __attribute__((vector_size(16)));
  static constexpr Pair kFactors[] = {{kSine[0], kCosine[1]}, {kSine[1], kCosine[2]}, {kSine[2], kCosine[3]},
                                      {kSine[3], kCosine[4]}, {kSine[4], kCosine[5]}, {kSine[5], kCosine[6]},
                                      {kSine[6], kCosine[7]}};
  static_assert(std::size(kFactors) == kSine.size() && kSine.size() + 1 == kCosine.size());
  constexpr Pair kOne = {1.0, 1.0};
  const Pair a2_pair = {a2, a2};
  auto series_from = [&](std::size_t first, Pair sc) {
    for (std::size_t k = first; k < std::size(kFactors); ++k) sc = kOne - a2_pair * kFactors[k] * sc;
    return sc;
  };
  const Pair sc = abs_a <= kTinyAngle ? series_from(kTinyFrom, kOne)
                                      : series_from(0, Pair{1.0, 1.0 - a2 * kCosine[0] * 1.0});
  return {a * sc[0], sc[1]};
}

/// The trigonometry of one held (ω, dt), shared by every facet. Built by
/// make_step(), which sets every field (the type is left trivial so that
/// buffers of it cost nothing to declare).
struct ArcStep {
  double dt;
  double omega;
  double sin_half;  // sin(ω dt / 2)
  double cos_half;  // cos(ω dt / 2)
  double chord;     // dt·sinc(ω dt / 2): chord length per unit speed
};

/// Below this a² (2⁻⁵⁵, |a| ≤ 5.3e-9 rad), every term of the half turn's
/// series after the first rounds away (make_step()).
inline constexpr double kNegligibleHalfTurn2 = 0x1p-55;

inline ArcStep make_step(double omega, double dt) {
  const double a = 0.5 * omega * dt;
  const double a2 = a * a;
  // A turn so slight that the series' bits are known: each of their steps
  // x = 1 − (a²·k)·x subtracts at most a²/2 ≤ 2⁻⁵⁶ from x = 1, and 1 − y
  // rounds to 1 for y ≤ 2⁻⁵⁴, so sin = a·1, cos = 1, and the chord's
  // dt·(1 − a²/6·(1 − a²/20)) is dt·1. A robot driving straight at its goal
  // turns this little at most steps. (Test:
  // StepsOfNegligibleTurnsAreTheSeriesBitForBit.)
  if (a2 <= kNegligibleHalfTurn2) return {dt, omega, a, 1.0, dt};
  const SinCos half = small_angle_sincos(a);
  const double chord = a2 < 1e-8 ? dt * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0)) : half.sin / (0.5 * omega);
  return {dt, omega, half.sin, half.cos, chord};
}

/// A facet normal seen from the current heading, for unit forward speed.
/// Built by make_frame(), which sets every field (trivial, as ArcStep).
struct FacetFrame {
  double cos_psi;    // n·h
  double sin_psi;    // n × h
  double delta_pos;  // turn (rad) to the interior maximum when ω > 0, in [0, 2π)
  double delta_neg;  // the same when ω < 0
  double lift_pos;   // 2 sin²(δ₊/2) = 1 − cos δ₊
  double lift_neg;   // 2 sin²(δ₋/2)
};

inline double turn_to(double a) {  // a mod 2π in [0, 2π)
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // fmod is the identity on (−2π, 2π), where make_frame's angles lie.
  double r = (a > -kTwoPi && a < kTwoPi) ? a : std::fmod(a, kTwoPi);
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
  // Both vectors are unit only to rounding (about ε each), so a |n·h| that
  // small cannot tell outward from inward: the heading is tangent. (For θ =
  // π/2, cos θ = 6e-17; without this the lift below would charge such a
  // heading a 1e-25 m excursion and freeze a robot sliding along the border.)
  constexpr double kTangentTolerance = 4.0 * kEps;
  if (std::abs(f.cos_psi) <= kTangentTolerance) f.cos_psi = 0.0;
  const double psi = std::atan2(f.sin_psi, f.cos_psi);
  constexpr double kHalfPi = 0.5 * std::numbers::pi;
  f.delta_pos = turn_to(kHalfPi - psi);
  f.delta_neg = turn_to(kHalfPi + psi);
  // δ± ≡ π/2 ∓ ψ, so cos δ± = ±sin ψ and 1 − cos δ± = 1 ∓ sin ψ. Where that
  // difference would cancel (sin ψ near ±1), 1 − s² = c² gives the
  // equivalent c²/(1 ± s), which does not.
  const double s = f.sin_psi;
  const double c2 = f.cos_psi * f.cos_psi;
  f.lift_pos = s >= 0.0 ? c2 / (1.0 + s) : 1.0 - s;
  f.lift_neg = s <= 0.0 ? c2 / (1.0 - s) : 1.0 + s;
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

/// Displacement of the held input (v, ω) over the step: v·chord·(cos, sin)(θ + a),
/// given the heading's sin and cos (shared by several steps from one pose).
inline Vector2 displacement(const SinCos& heading, double v, const ArcStep& st) {
  const double c = heading.cos;
  const double s = heading.sin;
  // (cos, sin)(θ + a) by the angle-sum formula, reusing the step's sincos.
  const double ca = c * st.cos_half - s * st.sin_half;
  const double sa = s * st.cos_half + c * st.sin_half;
  return {v * st.chord * ca, v * st.chord * sa};
}

inline Vector2 displacement(double theta, double v, const ArcStep& st) {
  return displacement(heading_sincos(theta), v, st);
}

}  // namespace viabot::arc
