#pragma once
// Small numeric vocabulary shared by every layer: vector types with inline
// storage (no heap on the per-step path), tolerances that scale with the size
// of the coordinates, and the documented coordinate range.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <numbers>

namespace viabot {

using Vector2 = Eigen::Vector2d;
using Vector = Eigen::VectorXd;

/// Largest state and input sizes a robot model may have. States and inputs
/// use Eigen vectors with inline storage of this capacity, so that stepping
/// never allocates.
inline constexpr int kMaxStateSize = 6;
inline constexpr int kMaxInputSize = 4;
using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStateSize, 1>;
using InputVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxInputSize, 1>;

/// dst = src for a state or an input on the per-step path: the same entries,
/// copied one by one. Eigen's own copy of these vectors (a vectorised loop
/// and its remainder, or a memcpy call when src is a temporary) cost 20 to
/// 35 instructions for the three or two entries of a planar robot; the
/// switch, one jump and a load and store per entry.
template <int kMax>
inline void assign_small(Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMax, 1>& dst,
                         const Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMax, 1>& src) {
  static_assert(kMax <= 6, "the switch below copies at most six entries");
  const Eigen::Index n = src.size();
  dst.resize(n);
  double* out = dst.data();
  const double* in = src.data();
  switch (n) {
    case 6: out[5] = in[5]; [[fallthrough]];
    case 5: out[4] = in[4]; [[fallthrough]];
    case 4: out[3] = in[3]; [[fallthrough]];
    case 3: out[2] = in[2]; [[fallthrough]];
    case 2: out[1] = in[1]; [[fallthrough]];
    case 1: out[0] = in[0]; [[fallthrough]];
    default: break;
  }
}

inline constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Coordinates (positions, offsets of half-planes) must satisfy |c| <= this.
/// Beyond it the scaled tolerances below stop being meaningful (1e6 m gives a
/// tolerance of ~1.4e-8 m); scenarios and sets outside are refused.
inline constexpr double kMaxCoordinate = 1e6;
/// A robot's position may pass kMaxCoordinate by this much, the rounding of
/// a motion that ends on the range's edge (999999.5 m + 0.5 m/s · 1 s comes
/// to 1e6 + 5e-10 m); beyond it the automaton refuses the state.
inline constexpr double kPositionRounding = 1e-6;

/// Multiplier k of the scaled tolerance k·ε·scale.
inline constexpr double kToleranceFactor = 64.0;

/// The tolerance used to decide "on the border" and "inside" for numbers of
/// magnitude `scale` (metres): kToleranceFactor·ε·max(1, scale). At scale 1 it
/// is 1.4e-14; at 1e4 m it is 1.4e-10.
inline double scaled_tolerance(double scale) {
  return kToleranceFactor * kEps * std::max(1.0, std::abs(scale));
}

/// Wraps an angle to (−π, π]: a − 2πn, exactly (2π as the double kTwoPi).
inline double wrap_angle(double a) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (a > -kPi && a <= kPi) return a;
  // One turn out, the usual case (a sum or difference of two wrapped
  // angles): a ∓ 2π is exact for π ≤ |a| ≤ 4π (Sterbenz), so when it lands
  // in (−π, π] it is the value remainder() gives, without the library call
  // (which cost a blocked robot's escape search most of its time).
  if (a > kPi && a <= 4.0 * kPi) {
    const double r = a - kTwoPi;
    if (r <= kPi) return r;
  } else if (a < -kPi && a >= -4.0 * kPi) {
    const double r = -(-a - kTwoPi);  // not a + 2π: −2π must give −0, as remainder() does
    if (r > -kPi) return r;
  }
  double r = std::remainder(a, kTwoPi);  // in [−π, π]
  if (r <= -kPi) r += kTwoPi;
  return r;
}

inline bool all_finite(const Eigen::Ref<const Eigen::MatrixXd>& m) { return m.allFinite(); }

/// The state (x, y, θ) and the input (v, ω) of a planar arc robot, filled
/// element by element (the comma initializer checks sizes on the per-step
/// path).
inline StateVector planar_state(double x, double y, double theta) {
  StateVector q(3);
  q[0] = x;
  q[1] = y;
  q[2] = theta;
  return q;
}
inline InputVector arc_input(double v, double omega) {
  InputVector u(2);
  u[0] = v;
  u[1] = omega;
  return u;
}

}  // namespace viabot
