#include "viabot/behavior/velocity_profile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "support/random.hpp"
#include "support/test_seed.hpp"
#include "viabot/core/error.hpp"

namespace viabot {
namespace {

StateVector pose(double x, double y, double theta) {
  StateVector q(3);
  q << x, y, theta;
  return q;
}

// A random one-term profile of one of the first `kinds` kinds (forward,
// turn left, constant, go to, track); ties (equal weights, equal constant
// components) are common, so that the order among equal keys is exercised.
VelocityProfile random_part(testing::Random& rng, int kinds) {
  switch (rng.integer(0, kinds - 1)) {
    case 0: return VelocityProfile::forward().scaled(rng.uniform(-2, 2));
    case 1: return VelocityProfile::turn_left().scaled(rng.integer(0, 1) ? 1.0 : rng.uniform(-2, 2));
    case 2: {
      StateVector c(3);
      c << rng.uniform(-1, 1), rng.integer(0, 1) ? 0.5 : rng.uniform(-1, 1), rng.uniform(-1, 1);
      return VelocityProfile::constant(c);
    }
    case 3: {
      const Vector2 goal = rng.point(3);
      return VelocityProfile::go_to(goal, rng.uniform(0.1, 1));
    }
    default: {
      const Vector2 velocity = rng.point(2);
      const double turn_rate = rng.uniform(-1, 1);
      return VelocityProfile::track(velocity, turn_rate, rng.uniform(0, 2));
    }
  }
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

// A callable term's function is shared, not copied, by every copy of the
// term, on any thread (the count is atomic), and goes with the last copy:
// the function's own captures tell when it is destroyed.
TEST(VelocityProfile, CopiesOfACallableShareItsFunctionOnAnyThreadUntilTheLast) {
  auto capture = std::make_shared<int>(7);
  const std::weak_ptr<int> watch = capture;
  {
    const auto profile = VelocityProfile::callable("held", [capture](double, const StateVector& q) {
      StateVector v = StateVector::Zero(q.size());
      v[0] = *capture;
      return v;
    });
    capture.reset();
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; ++k) {
      threads.emplace_back([&profile] {
        for (int i = 0; i < 20000; ++i) {
          VelocityProfile copy = profile;
          VelocityProfile moved = std::move(copy);
          copy = moved;
        }
      });
    }
    for (auto& thread : threads) thread.join();
    ASSERT_FALSE(watch.expired());
    const VelocityProfile copy = profile;
    EXPECT_EQ(&*copy.terms()[0].callable, &*profile.terms()[0].callable);
    EXPECT_EQ(copy.evaluate(0.0, pose(0, 0, 0))[0], 7.0);
  }
  EXPECT_TRUE(watch.expired());
}

TEST(VelocityProfile, SumIsBitIdenticalInAnyOrder) {
  testing::Random rng(20261213);
  for (int trial = 0; trial < 2000; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    std::vector<VelocityProfile> parts;
    const int k = rng.integer(1, 6);
    for (int i = 0; i < k; ++i) parts.push_back(random_part(rng, 4));
    const double qx = rng.uniform(-1, 1), qy = rng.uniform(-1, 1), qtheta = rng.uniform(-3, 3);
    const auto q = pose(qx, qy, qtheta);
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

// assign_sum() against sum(): the same terms in the same order, whatever
// order the parts come in (a shuffled list of pointers), into one profile
// reused throughout, for sums of 1 to 45 terms (below and above the size
// where canonicalize() changes from its insertion sort to std::stable_sort).
TEST(VelocityProfile, AssignSumIsTheSumInAnyOrder) {
  testing::Random rng(20261218);
  std::mt19937 shuffle(viabot::test_support::test_seed(7));
  VelocityProfile reused;
  for (int trial = 0; trial < 600; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    std::vector<VelocityProfile> parts;
    const int k = rng.integer(1, 45);
    for (int i = 0; i < k; ++i) parts.push_back(random_part(rng, 5));
    const VelocityProfile expected = VelocityProfile::sum(parts);
    std::vector<const VelocityProfile*> order;
    for (const auto& p : parts) order.push_back(&p);
    std::shuffle(order.begin(), order.end(), shuffle);
    reused.assign_sum(order);
    ASSERT_EQ(reused.terms().size(), expected.terms().size());
    for (std::size_t i = 0; i < expected.terms().size(); ++i) {
      const auto &a = reused.terms()[i], &b = expected.terms()[i];
      EXPECT_EQ(a.kind, b.kind) << i;
      EXPECT_EQ(a.weight, b.weight) << i;
      EXPECT_EQ(a.constant, b.constant) << i;
      EXPECT_EQ(a.goal, b.goal) << i;
      EXPECT_EQ(a.speed, b.speed) << i;
      EXPECT_EQ(a.heading_gain, b.heading_gain) << i;
      if (i > 0) {
        EXPECT_LE(static_cast<int>(reused.terms()[i - 1].kind), static_cast<int>(a.kind)) << "sorted by kind";
      }
    }
    const double qx = rng.uniform(-1, 1), qy = rng.uniform(-1, 1), qtheta = rng.uniform(-3, 3);
    const auto q = pose(qx, qy, qtheta);
    const StateVector x = reused.evaluate(0.5, q), y = expected.evaluate(0.5, q);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(x[i], y[i]);
  }
}

// The in-place single-term assignments are their static counterparts, and
// a refused argument leaves the profile as it was.
TEST(VelocityProfile, InPlaceAssignmentsMatchTheConstructors) {
  StateVector c(3);
  c << 0.25, -0.5, 0.125;
  VelocityProfile p = VelocityProfile::sum({VelocityProfile::forward(), VelocityProfile::turn_left()});
  p.assign_constant(c);
  EXPECT_EQ(p.to_string(), VelocityProfile::constant(c).to_string());
  EXPECT_EQ(p.terms().size(), 1u);
  EXPECT_EQ(p.terms()[0].constant, c);
  p.assign_go_to(Vector2(1, 2), 0.5, 2.0, 0.25);
  const VelocityProfile g = VelocityProfile::go_to(Vector2(1, 2), 0.5, 2.0, 0.25);
  const auto q = pose(0.3, -0.2, 0.7);
  EXPECT_EQ(p.evaluate(0.0, q), g.evaluate(0.0, q));
  EXPECT_EQ(p.terms()[0].slow_radius, 0.25);
  p.assign_track(Vector2(0.3, -0.1), 0.2, 1.5);
  EXPECT_EQ(p.evaluate(0.0, q), VelocityProfile::track(Vector2(0.3, -0.1), 0.2, 1.5).evaluate(0.0, q));
  EXPECT_EQ(p.terms()[0].slow_radius, 0.0) << "no parameter of the previous term is left";
  const std::string before = p.to_string();
  EXPECT_THROW(p.assign_go_to(Vector2(1, 2), -1.0), BehaviorError);
  StateVector bad(3);
  bad << 0.0, std::numeric_limits<double>::infinity(), 0.0;
  EXPECT_THROW(p.assign_constant(bad), BehaviorError);
  EXPECT_THROW(p.assign_track(Vector2(std::nan(""), 0), 0.0), BehaviorError);
  EXPECT_EQ(p.to_string(), before);
  EXPECT_EQ(p.evaluate(0.0, q), VelocityProfile::track(Vector2(0.3, -0.1), 0.2, 1.5).evaluate(0.0, q));
  auto f = [](double, const StateVector& x) { return x; };
  const VelocityProfile a = VelocityProfile::callable("a", f), a2 = VelocityProfile::callable("a", f);
  const std::vector<const VelocityProfile*> twice{&a, &a2};
  EXPECT_THROW(p.assign_sum(twice), BehaviorError);
  EXPECT_TRUE(p.is_zero()) << "a refused sum leaves the zero profile";
  p.assign_constant(c);
  p.clear();
  EXPECT_TRUE(p.is_zero());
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
  // Finite factors whose product is not (the weight became inf, and the
  // command NaN).
  try {
    (void)VelocityProfile::forward().scaled(1e308).scaled(10.0);
    FAIL();
  } catch (const BehaviorError& e) {
    EXPECT_STREQ(e.what(),
                 "velocity profile '1e+308*forward': scaled by 10, a term's weight overflows (1e+308 * 10); "
                 "allowed: weights whose products are finite");
  }
  EXPECT_NO_THROW((void)VelocityProfile::forward().scaled(1e308).scaled(1.5));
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
  std::mt19937_64 rng(viabot::test_support::test_seed(20261217));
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

// Whether a and b have the same terms, field for field.
void expect_same_terms(const VelocityProfile& a, const VelocityProfile& b) {
  ASSERT_EQ(a.terms().size(), b.terms().size());
  for (std::size_t i = 0; i < a.terms().size(); ++i) {
    const VelocityProfile::Term &x = a.terms()[i], &y = b.terms()[i];
    ASSERT_EQ(x.kind, y.kind);
    ASSERT_EQ(x.weight, y.weight);
    ASSERT_EQ(x.constant, y.constant);
    ASSERT_EQ(x.goal, y.goal);
    ASSERT_EQ(x.speed, y.speed);
    ASSERT_EQ(x.heading_gain, y.heading_gain);
    ASSERT_EQ(x.slow_radius, y.slow_radius);
  }
}

// add_constant is the sum with constant(c), and assign_sum_with_constant on
// a copy of itself (the same index), and remove_term of that index gives
// the profile back, term for term: over random bases of one to five terms of every kind (constants
// among them, with ties), and constants of 3 components, some of them
// equal to one of the base's. A supervisor keeps a robot's base profile in
// the buffer that holds base + c on the strength of this.
TEST(VelocityProfile, AddConstantAndRemoveTermAreTheFullCallInPlace) {
  testing::Random rng(20261218);
  StateVector q(3);
  q << 0.5, 1.5, 0.3;
  int among_constants = 0;
  for (int k = 0; k < 3000; ++k) {
    std::vector<VelocityProfile> parts;
    const int n = rng.integer(1, 5);
    for (int i = 0; i < n; ++i) parts.push_back(random_part(rng, 5));
    const VelocityProfile base = VelocityProfile::sum(parts);
    StateVector c(3);
    c << rng.uniform(-1, 1), rng.coin() ? 0.5 : rng.uniform(-1, 1), rng.uniform(-1, 1);
    for (const auto& t : base.terms()) {
      if (t.kind == VelocityProfile::Kind::kConstant && rng.coin(0.3)) c = t.constant;  // a tie
    }
    const VelocityProfile sum = VelocityProfile::sum({base, VelocityProfile::constant(c)});
    VelocityProfile full;
    const std::size_t full_at = full.assign_sum_with_constant(base, c);
    VelocityProfile in_place = base;
    const std::size_t at = in_place.add_constant(c);
    ASSERT_EQ(at, full_at);
    expect_same_terms(in_place, sum);  // the sum's own sort, not add_constant's
    ASSERT_EQ(in_place.terms()[at].kind, VelocityProfile::Kind::kConstant);
    ASSERT_EQ(in_place.terms()[at].constant, c);
    const StateVector a = in_place.evaluate(1.0, q), b = full.evaluate(1.0, q);
    for (int i = 0; i < 3; ++i) ASSERT_EQ(a[i], b[i]);
    among_constants += at > 0 && in_place.terms()[at - 1].kind == VelocityProfile::Kind::kConstant;
    in_place.remove_term(at);
    expect_same_terms(in_place, base);
  }
  EXPECT_GT(among_constants, 300);  // c sorted after one of the base's constants
  VelocityProfile p = VelocityProfile::forward();
  StateVector bad(3);
  bad << 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0;
  EXPECT_THROW(p.add_constant(bad), BehaviorError);
  expect_same_terms(p, VelocityProfile::forward());  // unchanged
}

}  // namespace
}  // namespace viabot
