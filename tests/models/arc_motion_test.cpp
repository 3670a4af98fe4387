// Closed forms of the held-input arc (arc_motion.hpp) and its support.
#include "viabot/models/arc_motion.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "models/model_test_util.hpp"

namespace viabot {
namespace {

using test::Rng;

// n·(pos(s) − pos(0)) by the chord form at s, unit speed.
double normal_offset(double theta, double omega, double s, const Vector2& n) {
  return n.dot(arc::displacement(theta, 1.0, arc::make_step(omega, s)));
}

TEST(ArcMotion, SincSeriesMatchesDefinition) {
  for (double a : {1e-9, 1e-6, 1e-5, 9e-5, 1e-4, 2e-4, 0.1, 1.0, 3.0}) {
    EXPECT_NEAR(arc::sinc(a), std::sin(a) / a, 2e-16) << a;
    EXPECT_EQ(arc::sinc(-a), arc::sinc(a));
  }
  EXPECT_EQ(arc::sinc(0.0), 1.0);
}

TEST(ArcMotion, SmallAngleSincosWithinAnUlpOfLibm) {
  // 300,000 angles over the series' range, denser near 0 and around the
  // tiny-angle bound, and the edges:
  // within one ulp of libm's (correctly rounded in practice) values.
  Rng rng(10);
  auto check = [](double a) {
    const SinCos sc = arc::small_angle_sincos(a);
    const double s = std::sin(a), c = std::cos(a);
    ASSERT_LE(std::abs(sc.sin - s), std::abs(std::nextafter(s, 2.0) - s)) << "a = " << a;
    ASSERT_LE(std::abs(sc.cos - c), std::abs(std::nextafter(c, 0.0) - c)) << "a = " << a;
    ASSERT_EQ(arc::small_angle_sincos(-a).sin, -sc.sin) << "a = " << a;  // odd
    ASSERT_EQ(arc::small_angle_sincos(-a).cos, sc.cos) << "a = " << a;   // even
  };
  for (int i = 0; i < 100000; ++i) check(rng.uniform(-arc::kSmallAngle, arc::kSmallAngle));
  for (int i = 0; i < 100000; ++i) {
    const double mantissa = rng.uniform(0.5, 1.0);
    check(std::ldexp(mantissa, -rng.below(60)));
  }
  for (int i = 0; i < 100000; ++i) check(rng.uniform(-2.0 * arc::kTinyAngle, 2.0 * arc::kTinyAngle));
  for (double a : {0.0, 5e-324, 1e-300, 1e-8, arc::kSmallAngle, std::nextafter(arc::kSmallAngle, 0.0),
                   arc::kTinyAngle, std::nextafter(arc::kTinyAngle, 0.0), std::nextafter(arc::kTinyAngle, 1.0)})
    check(a);
  // Beyond the range: libm's own values.
  for (double a : {std::nextafter(arc::kSmallAngle, 1.0), 1.0, -3.0, 100.0}) {
    EXPECT_EQ(arc::small_angle_sincos(a).sin, std::sin(a));
    EXPECT_EQ(arc::small_angle_sincos(a).cos, std::cos(a));
  }
}

// small_angle_sincos() as it was written before its two series were run
// side by side in the lanes of a pair: one scalar loop each, sine first
// (for |a| ≤ kSmallAngle; beyond, both are libm's).
SinCos two_scalar_series(double a) {
  const double a2 = a * a;
  const bool tiny = std::abs(a) <= arc::kTinyAngle;
  double s = 1.0, c = 1.0;
  for (int j = tiny ? 3 : 0; j <= 6; ++j) s = 1.0 - a2 * (1.0 / ((2.0 * (7 - j)) * (2.0 * (7 - j) + 1.0))) * s;
  for (int j = tiny ? 4 : 0; j <= 7; ++j) c = 1.0 - a2 * (1.0 / ((2.0 * (8 - j) - 1.0) * (2.0 * (8 - j)))) * c;
  return {a * s, c};
}

TEST(ArcMotion, SmallAngleSincosIsTheTwoScalarSeriesBitForBit) {
  // The factors 1/((2k)(2k+1)) and 1/((2k−1)(2k)), innermost first, as the
  // header's tables hold them; then 600,000 angles of both series.
  Rng rng(11);
  auto check = [](double a) {
    const SinCos paired = arc::small_angle_sincos(a), scalar = two_scalar_series(a);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(paired.sin), std::bit_cast<std::uint64_t>(scalar.sin)) << "a = " << a;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(paired.cos), std::bit_cast<std::uint64_t>(scalar.cos)) << "a = " << a;
  };
  for (int i = 0; i < 200000; ++i) check(rng.uniform(-arc::kSmallAngle, arc::kSmallAngle));
  for (int i = 0; i < 200000; ++i) check(rng.uniform(-2.0 * arc::kTinyAngle, 2.0 * arc::kTinyAngle));
  for (int i = 0; i < 200000; ++i) check(std::ldexp(rng.uniform(-arc::kSmallAngle, arc::kSmallAngle), -rng.below(60)));
  for (double a : {0.0, -0.0, 5e-324, 1e-300, arc::kTinyAngle, std::nextafter(arc::kTinyAngle, 1.0), arc::kSmallAngle,
                   -arc::kSmallAngle})
    check(a);
}

TEST(ArcMotion, StepsOfNegligibleTurnsAreTheSeriesBitForBit) {
  // make_step() skips the half turn's series for a² ≤ kNegligibleHalfTurn2;
  // what the series and the chord's formula give there, bit for bit, over
  // 400,000 turns on both sides of the bound (and at it), and the zeros.
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  auto check = [&](double omega, double dt) {
    const arc::ArcStep st = arc::make_step(omega, dt);
    const double a = 0.5 * omega * dt, a2 = a * a;
    const SinCos half = arc::small_angle_sincos(a);
    const double chord = a2 < 1e-8 ? dt * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0)) : half.sin / (0.5 * omega);
    ASSERT_EQ(bits(st.sin_half), bits(half.sin)) << omega << " " << dt;
    ASSERT_EQ(bits(st.cos_half), bits(half.cos)) << omega << " " << dt;
    ASSERT_EQ(bits(st.chord), bits(chord)) << omega << " " << dt;
    ASSERT_EQ(bits(st.omega), bits(omega));
    ASSERT_EQ(bits(st.dt), bits(dt));
  };
  Rng rng(13);
  const double bound = std::sqrt(arc::kNegligibleHalfTurn2);  // |a| at the bound
  for (int i = 0; i < 400000; ++i) {
    const double dt = rng.uniform(1e-3, 1.0);
    const double a = bound * std::ldexp(rng.uniform(0.5, 2.0), -rng.below(4)) * (rng.below(2) ? 1.0 : -1.0);
    check(2.0 * a / dt, dt);
  }
  for (double dt : {0.25, 0.1, 1e-3}) {
    for (double omega : {0.0, -0.0, 2.0 * bound / dt, std::nextafter(2.0 * bound / dt, 1.0), -2.0 * bound / dt, 5e-324})
      check(omega, dt);
  }
}

TEST(ArcMotion, FrameLiftsMatchTheirDefinition) {
  // lift± = 2 sin²(δ±/2), computed without the half-angle sines.
  Rng rng(9);
  for (int i = 0; i < 20000; ++i) {
    const double theta = rng.angle();
    const Vector2 n = rng.unit_vector();
    const arc::FacetFrame f = arc::make_frame(std::cos(theta), std::sin(theta), n);
    const double sp = std::sin(0.5 * f.delta_pos), sn = std::sin(0.5 * f.delta_neg);
    ASSERT_NEAR(f.lift_pos, 2.0 * sp * sp, 1e-15 * (1.0 + 2.0 * sp * sp)) << i;
    ASSERT_NEAR(f.lift_neg, 2.0 * sn * sn, 1e-15 * (1.0 + 2.0 * sn * sn)) << i;
    // Relative accuracy where the lift is tiny (δ near 0): no cancellation.
    // (δ itself, from atan2, carries an absolute error of about 2e-16.)
    if (f.delta_pos < 1e-3) {
      ASSERT_NEAR(f.lift_pos / (2.0 * sp * sp), 1.0, 1e-14 + 1e-15 / f.delta_pos) << i;
    }
    if (f.delta_neg < 1e-3) {
      ASSERT_NEAR(f.lift_neg / (2.0 * sn * sn), 1.0, 1e-14 + 1e-15 / f.delta_neg) << i;
    }
  }
  // A heading a hair from the facet's tangent, turning in: δ₋ ≈ 1e-9, so the
  // lift is about 5e-19, which 1 + sin ψ would have lost entirely.
  const Vector2 n(0.0, 1.0);
  const double eps = 1e-9;
  const arc::FacetFrame f = arc::make_frame(std::cos(eps), std::sin(eps), n);
  EXPECT_NEAR(f.lift_neg / (0.5 * eps * eps), 1.0, 1e-12);
}

TEST(ArcMotion, ChordMatchesTextbookArc) {
  Rng rng(11);
  for (int i = 0; i < 2000; ++i) {
    SCOPED_TRACE(i);
    const double theta = rng.angle(), w = rng.uniform(-5, 5), dt = rng.uniform(0.01, 2.0);
    const Vector2 d = arc::displacement(theta, 1.0, arc::make_step(w, dt));
    // The textbook form cancels: its own error is ~ε/|ω|.
    const double tol = 1e-15 * (1.0 + 1.0 / std::abs(w)) * 8.0;
    EXPECT_NEAR(d.x(), (std::sin(theta + w * dt) - std::sin(theta)) / w, tol);
    EXPECT_NEAR(d.y(), (std::cos(theta) - std::cos(theta + w * dt)) / w, tol);
  }
}

TEST(ArcMotion, SupportAgreesWithSubGridMaximum) {
  // 20,000 random arcs, each against the maximum over 10^4 sub-grid points;
  // the closed form must be at least the sampled maximum and exceed it by no
  // more than the sampling gap (the path moves ≤ dt/10^4 between points).
  Rng rng(12);
  constexpr int kCases = 20000;
  constexpr int kGrid = 10000;
  for (int i = 0; i < kCases; ++i) {
    SCOPED_TRACE(testing::Message() << "case " << i);
    const double theta = rng.angle();
    const double dt = rng.uniform(1e-3, 1.0);
    const double w = (rng.below(4) == 0) ? rng.uniform(-1e-6, 1e-6) : rng.uniform(-12.0, 12.0);
    const Vector2 n = rng.unit_vector();
    const arc::ArcStep st = arc::make_step(w, dt);
    const arc::FacetFrame f = arc::make_frame(std::cos(theta), std::sin(theta), n);
    const double m = arc::unit_arc_support(st, f);
    double sampled = 0.0;
    for (int k = 1; k <= kGrid; ++k) {
      const arc::ArcStep sk = arc::make_step(w, dt * k / kGrid);
      sampled = std::max(sampled, sk.chord * (f.cos_psi * sk.cos_half - f.sin_psi * sk.sin_half));
    }
    if (i % 1000 == 0) {  // the frame form equals the pose form of displacement()
      ASSERT_NEAR(normal_offset(theta, w, dt, n), st.chord * (f.cos_psi * st.cos_half - f.sin_psi * st.sin_half),
                  1e-15);
    }
    ASSERT_GE(m, sampled - 1e-15) << "theta " << theta << " w " << w << " dt " << dt;
    // Near a maximum the offset is flat: the gap is second order in the step.
    const double step = dt / kGrid;
    ASSERT_LE(m, sampled + step * step * std::abs(w) + 1e-15) << "theta " << theta << " w " << w;
    ASSERT_LE(m, dt);
  }
}

TEST(ArcMotion, SupportClosedFormsStraightAndFullCircle) {
  const Vector2 n(1.0, 0.0);
  // Straight, heading at 60° to the normal: dt·cos 60°.
  EXPECT_NEAR(arc::unit_arc_support(arc::make_step(0.0, 2.0), arc::make_frame(0.5, std::sqrt(3.0) / 2, n)), 1.0,
              1e-15);
  // Heading inward, straight: 0.
  EXPECT_EQ(arc::unit_arc_support(arc::make_step(0.0, 2.0), arc::make_frame(-1.0, 0.0, n)), 0.0);
  // A full circle of radius 1/ω from heading along −y: the circle spans 2/ω along x... from the
  // start (its leftmost point... ) the farthest point along +x is the diameter 2/ω.
  const double w = 2.0;
  EXPECT_NEAR(arc::unit_arc_support(arc::make_step(w, 2.0 * std::numbers::pi / w), arc::make_frame(0.0, -1.0, n)),
              2.0 / w, 1e-15);
  // Quarter turn from heading along +x (ψ = 0) with ω > 0: max at the tangent point, 1/ω.
  EXPECT_NEAR(arc::unit_arc_support(arc::make_step(w, 2.0), arc::make_frame(1.0, 0.0, n)), 1.0 / w, 1e-15);
}

TEST(ArcMotion, SupportTinyTurnRateMatchesStraightLimit) {
  // ω = 1e-8: relative accuracy 1e-15 against the straight segment plus the
  // first-order bend (exact to O(ω²dt³)).
  Rng rng(13);
  for (int i = 0; i < 1000; ++i) {
    SCOPED_TRACE(i);
    const double theta = rng.angle(), dt = rng.uniform(1e-3, 0.2);
    const Vector2 n = rng.unit_vector();
    const double w = 1e-8;
    const arc::FacetFrame f = arc::make_frame(std::cos(theta), std::sin(theta), n);
    const double m = arc::unit_arc_support(arc::make_step(w, dt), f);
    // g(dt) = dt cos ψ − (ω dt²/2) sin ψ + O(ω²dt³); interior max ≤ ω dt²/2 in size.
    const double straight = dt * f.cos_psi - 0.5 * w * dt * dt * f.sin_psi;
    if (straight > 1e-9 * dt) EXPECT_NEAR(m, straight, 1e-15 * dt);
    else EXPECT_LE(m, 1e-8 * dt * dt + 1e-15 * dt);
  }
}

}  // namespace
}  // namespace viabot
