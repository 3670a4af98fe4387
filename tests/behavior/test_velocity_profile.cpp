#include "viabot/behavior/velocity_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "support/random.hpp"
#include "viabot/core/error.hpp"

namespace viabot {
namespace {

StateVector pose(double x, double y, double theta) {
  StateVector q(3);
  q << x, y, theta;
  return q;
}

TEST(VelocityProfile, ForwardIsRotatedUnitX) {  // Eq. (17), p1
  const auto p = VelocityProfile::forward().evaluate(0.0, pose(1, 2, 0.3));
  EXPECT_DOUBLE_EQ(p[0], std::cos(0.3));
  EXPECT_DOUBLE_EQ(p[1], std::sin(0.3));
  EXPECT_EQ(p[2], 0.0);
}

TEST(VelocityProfile, TurnLeftIsUnitThetaDot) {  // Eq. (17), p2
  const auto p = VelocityProfile::turn_left().evaluate(5.0, pose(1, 2, -2.0));
  EXPECT_EQ(p[0], 0.0);
  EXPECT_EQ(p[1], 0.0);
  EXPECT_EQ(p[2], 1.0);
}

TEST(VelocityProfile, ZeroIsEmptySum) {
  EXPECT_TRUE(VelocityProfile::zero().is_zero());
  EXPECT_EQ(VelocityProfile::zero().evaluate(0, pose(1, 1, 1)).norm(), 0.0);
  EXPECT_EQ(VelocityProfile::zero().to_string(), "zero");
}

TEST(VelocityProfile, GoToSteersTowardsTheGoal) {  // DESIGN point 11
  const auto profile = VelocityProfile::go_to({3, 4}, 0.5, 2.0, 0.0);
  const auto p = profile.evaluate(0.0, pose(0, 0, 0));
  EXPECT_NEAR(p[0], 0.5 * 0.6, 1e-15);
  EXPECT_NEAR(p[1], 0.5 * 0.8, 1e-15);
  EXPECT_NEAR(p[2], 2.0 * std::atan2(4.0, 3.0), 1e-15);
}

TEST(VelocityProfile, GoToSlowsNearArrivalAndIsZeroAtTheGoal) {
  const auto profile = VelocityProfile::go_to({1, 0}, 1.0, 1.0, 0.5);
  const auto near = profile.evaluate(0.0, pose(0.75, 0, 0));
  EXPECT_NEAR(near[0], 0.5, 1e-15);  // 0.25 / 0.5 of full speed
  EXPECT_EQ(profile.evaluate(0.0, pose(1, 0, 2.0)).norm(), 0.0);
}

TEST(VelocityProfile, GoToWrapsTheHeadingError) {
  const auto profile = VelocityProfile::go_to({-1, 0.001}, 1.0, 1.0);
  const auto p = profile.evaluate(0.0, pose(0, 0, -3.1));
  EXPECT_GT(p[2], -std::numbers::pi);
  EXPECT_LE(p[2], std::numbers::pi);
  EXPECT_LT(std::abs(p[2]), 0.1);
}

TEST(VelocityProfile, SumAndScale) {
  const auto elliptic = VelocityProfile::sum({VelocityProfile::forward(), VelocityProfile::turn_left()});
  const auto p = elliptic.scaled(2.0).evaluate(0.0, pose(0, 0, 0));
  EXPECT_DOUBLE_EQ(p[0], 2.0);
  EXPECT_DOUBLE_EQ(p[1], 0.0);
  EXPECT_DOUBLE_EQ(p[2], 2.0);
  EXPECT_EQ(elliptic.to_string(), "forward + turn_left");
}

TEST(VelocityProfile, CallableReceivesTimeAndState) {
  const auto profile = VelocityProfile::callable("spin", [](double t, const StateVector& q) {
    StateVector v = StateVector::Zero(q.size());
    v[2] = t + q[0];
    return v;
  });
  EXPECT_EQ(profile.evaluate(2.0, pose(0.5, 0, 0))[2], 2.5);
}

TEST(VelocityProfile, SumIsBitIdenticalInAnyOrder) {
  testing::Random rng(20261213);
  for (int trial = 0; trial < 2000; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    std::vector<VelocityProfile> parts;
    const int k = rng.integer(1, 6);
    for (int i = 0; i < k; ++i) {
      switch (rng.integer(0, 3)) {
        case 0: parts.push_back(VelocityProfile::forward().scaled(rng.uniform(-2, 2))); break;
        case 1: parts.push_back(VelocityProfile::turn_left().scaled(rng.uniform(-2, 2))); break;
        case 2: {
          StateVector c(3);
          c << rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1);
          parts.push_back(VelocityProfile::constant(c));
          break;
        }
        default: parts.push_back(VelocityProfile::go_to(rng.point(3), rng.uniform(0.1, 1))); break;
      }
    }
    const auto q = pose(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, 3));
    const auto reference = VelocityProfile::sum(parts).evaluate(0.0, q);
    // Reversed, and nested the other way round.
    std::vector<VelocityProfile> reversed(parts.rbegin(), parts.rend());
    const auto r = VelocityProfile::sum(reversed).evaluate(0.0, q);
    VelocityProfile nested;
    for (const auto& p : reversed) nested = VelocityProfile::sum({p, nested});
    const auto n = nested.evaluate(0.0, q);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(r[i], reference[i]);
      EXPECT_EQ(n[i], reference[i]);
    }
  }
}

TEST(VelocityProfile, RefusesBadArgumentsWithMessages) {
  StateVector nan3(3);
  nan3 << 0, std::nan(""), 0;
  EXPECT_THROW(
      {
        try {
          VelocityProfile::constant(nan3);
        } catch (const BehaviorError& e) {
          EXPECT_STREQ(e.what(), "velocity profile: constant component must be finite (got nan)");
          throw;
        }
      },
      BehaviorError);
  try {
    VelocityProfile::go_to({0, 0}, -1.0);
    FAIL();
  } catch (const BehaviorError& e) {
    EXPECT_NE(std::string(e.what()).find("goto speed must be > 0 m/s (got -1"), std::string::npos);
  }
  try {
    auto f = [](double, const StateVector& q) { return q; };
    VelocityProfile::sum({VelocityProfile::callable("a", f), VelocityProfile::callable("a", f)});
    FAIL();
  } catch (const BehaviorError& e) {
    EXPECT_NE(std::string(e.what()).find("both named 'a'"), std::string::npos);
  }
  EXPECT_THROW(VelocityProfile::callable("", [](double, const StateVector& q) { return q; }), BehaviorError);
  EXPECT_THROW(VelocityProfile::forward().scaled(INFINITY), BehaviorError);
}

TEST(VelocityProfile, AssignSumWithConstantMatchesTheSum) {
  StateVector c(3);
  c << 0.25, -0.5, 0.125;
  const std::vector<VelocityProfile> bases{
      VelocityProfile::go_to(Vector2(3.0, -2.0), 1.0, 1.0, 1.0),
      VelocityProfile::sum({VelocityProfile::forward(), VelocityProfile::constant(c * 2.0), VelocityProfile::turn_left()}),
      VelocityProfile::zero()};
  StateVector q(3);
  q << 0.5, 1.5, 0.3;
  VelocityProfile built;
  for (const auto& base : bases) {
    const VelocityProfile expected = VelocityProfile::sum({base, VelocityProfile::constant(c)});
    built.assign_sum_with_constant(base, c);
    ASSERT_EQ(built.terms().size(), expected.terms().size());
    EXPECT_EQ(built.to_string(), expected.to_string());
    for (std::size_t k = 0; k < built.terms().size(); ++k) {
      EXPECT_EQ(built.terms()[k].kind, expected.terms()[k].kind);
      EXPECT_EQ(built.terms()[k].constant, expected.terms()[k].constant);
    }
    const StateVector a = built.evaluate(1.0, q), b = expected.evaluate(1.0, q);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(a[i], b[i]);
  }
  StateVector bad(3);
  bad << 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0;
  EXPECT_THROW(built.assign_sum_with_constant(bases[0], bad), BehaviorError);
}

// replace_added_constant either gives what the full call gives, term for
// term, or refuses and changes nothing: over random constants, with bases
// that have constants of their own (so that the new one sorts elsewhere,
// and must be refused, about half of the time).
TEST(VelocityProfile, ReplaceAddedConstantIsTheFullCallOrNothing) {
  std::mt19937_64 rng(20261217);
  auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2.0 - 1.0; };
  auto random_constant = [&] {
    StateVector c(3);
    c << unit(), unit(), unit();
    if (rng() % 4 == 0) c[0] = 0.0;  // ties on the first coordinate
    return c;
  };
  StateVector c0 = random_constant(), c1 = random_constant();
  const std::vector<VelocityProfile> bases{
      VelocityProfile::go_to(Vector2(3.0, -2.0), 1.0, 1.0, 1.0),
      VelocityProfile::sum({VelocityProfile::forward(), VelocityProfile::constant(c0), VelocityProfile::turn_left()}),
      VelocityProfile::sum({VelocityProfile::constant(c0), VelocityProfile::constant(c1),
                            VelocityProfile::go_to(Vector2(1.0, 1.0), 0.5)}),
      VelocityProfile::zero()};
  StateVector q(3);
  q << 0.5, 1.5, 0.3;
  int replaced = 0, refused = 0;
  for (const auto& base : bases) {
    VelocityProfile built;
    std::size_t at = built.assign_sum_with_constant(base, random_constant());
    for (int k = 0; k < 2000; ++k) {
      const StateVector c = random_constant();
      VelocityProfile full;
      const std::size_t full_at = full.assign_sum_with_constant(base, c);
      const std::string before = built.to_string();
      if (built.replace_added_constant(at, c)) {
        ++replaced;
        ASSERT_EQ(at, full_at);
      } else {
        ++refused;
        ASSERT_EQ(built.to_string(), before);  // unchanged
        at = built.assign_sum_with_constant(base, c);
      }
      ASSERT_EQ(built.terms().size(), full.terms().size());
      for (std::size_t i = 0; i < full.terms().size(); ++i) {
        ASSERT_EQ(built.terms()[i].kind, full.terms()[i].kind);
        ASSERT_EQ(built.terms()[i].constant, full.terms()[i].constant);
        ASSERT_EQ(built.terms()[i].goal, full.terms()[i].goal);
      }
      const StateVector a = built.evaluate(1.0, q), b = full.evaluate(1.0, q);
      for (int i = 0; i < 3; ++i) ASSERT_EQ(a[i], b[i]);
    }
  }
  EXPECT_GT(replaced, 4000);
  EXPECT_GT(refused, 500);
  VelocityProfile built;
  const std::size_t at = built.assign_sum_with_constant(bases[0], c0);
  EXPECT_FALSE(built.replace_added_constant(at + 5, c1));  // no such term
  StateVector bad(3);
  bad << 0.0, std::numeric_limits<double>::infinity(), 0.0;
  EXPECT_THROW(built.replace_added_constant(at, bad), BehaviorError);
}

}  // namespace
}  // namespace viabot
