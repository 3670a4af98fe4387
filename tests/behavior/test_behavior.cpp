#include "viabot/behavior/behavior.hpp"

#include <gtest/gtest.h>

#include <array>

#include "support/random.hpp"
#include "viabot/core/error.hpp"

namespace viabot {
namespace {

using testing::Random;

Behavior make(std::string name, Polytope set, VelocityProfile profile = {}, TimeWindow window = {}) {
  Behavior b;
  b.name = std::move(name);
  b.soft_set = std::move(set);
  b.profile = std::move(profile);
  b.window = window;
  return b;
}

Behavior random_behavior(Random& rng, const std::string& name) {
  Behavior b;
  b.name = name;
  // A random polygon around a point near the origin, so that a few of them
  // usually intersect.
  const int facets = rng.integer(3, 12);
  const double radius = rng.uniform(0.8, 2.0);
  const Vector2 center = rng.point(0.5);
  b.soft_set = Polytope::regular_polygon(facets, radius, center, rng.uniform(0, 6.28));
  if (rng.coin(0.3)) {
    const Eigen::Vector3d row{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.5, 1.0)};
    b.hard_set = Polytope::from_halfplanes(std::span<const Eigen::Vector3d>(&row, 1));
  }
  switch (rng.integer(0, 2)) {
    case 0: b.profile = VelocityProfile::forward().scaled(rng.uniform(0.1, 1)); break;
    case 1: b.profile = VelocityProfile::turn_left().scaled(rng.uniform(0.1, 1)); break;
    default: {
      const Vector2 goal = rng.point(2);
      b.profile = VelocityProfile::go_to(goal, rng.uniform(0.1, 1));
      break;
    }
  }
  if (rng.coin(0.5)) b.window = {rng.uniform(-10, 0), rng.uniform(10, 20)};
  return b;
}

bool same_set(const Polytope& a, const Polytope& b) {
  return a.contains(b, 1e-9) && b.contains(a, 1e-9);
}

void expect_bit_identical(const Behavior& x, const Behavior& y, Random& rng) {
  EXPECT_TRUE(x.soft_set == y.soft_set);
  EXPECT_TRUE(x.hard_set == y.hard_set);
  EXPECT_EQ(x.window, y.window);
  for (int k = 0; k < 4; ++k) {
    StateVector q(3);
    q << rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, 3);
    const auto px = x.profile.evaluate(0.0, q), py = y.profile.evaluate(0.0, q);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(px[i], py[i]);
  }
}

TEST(Compose, SetsIntersectProfilesAddWindowsIntersect) {  // Def. 6, Eq. (16)
  const auto a = make("a", Polytope::box(Vector2(0, 0), Vector2(2, 2)), VelocityProfile::forward(), {0, 10});
  const auto b = make("b", Polytope::box(Vector2(1, 1), Vector2(3, 3)), VelocityProfile::turn_left(), {5, 20});
  const std::array both{a, b};
  const Behavior c = compose(both, "c");
  EXPECT_TRUE(same_set(c.soft_set, Polytope::box(Vector2(1, 1), Vector2(2, 2))));
  EXPECT_EQ(c.window, (TimeWindow{5, 10}));
  StateVector q(3);
  q << 1.5, 1.5, 0.0;
  const auto p = c.profile.evaluate(0, q);
  EXPECT_EQ(p[0], 1.0);
  EXPECT_EQ(p[2], 1.0);
  EXPECT_EQ(c.name, "c");
}

TEST(Compose, CommutativeAssociativeWithIdentityAndBitIdentical) {
  Random rng(7);
  int checked = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    SCOPED_TRACE("seed 7 trial " + std::to_string(trial));
    const Behavior a = random_behavior(rng, "a"), b = random_behavior(rng, "b"), c = random_behavior(rng, "c");
    const std::array abc{a, b, c};
    Behavior flat;
    try {
      flat = compose(abc, "x");
    } catch (const BehaviorError&) {
      continue;  // an empty composition: covered by the tests below
    }
    ++checked;
    const std::array cba{c, b, a};
    const std::array ab{a, b};
    const std::array bc{b, c};
    const Behavior ab_c = [&] { const std::array v{compose(ab, "ab"), c}; return compose(v, "x"); }();
    const Behavior a_bc = [&] { const std::array v{a, compose(bc, "bc")}; return compose(v, "x"); }();
    const Behavior with_identity = [&] {
      const std::array v{identity_behavior(), a, b, identity_behavior(), c};
      return compose(v, "x");
    }();
    expect_bit_identical(flat, compose(cba, "x"), rng);
    expect_bit_identical(flat, ab_c, rng);
    expect_bit_identical(flat, a_bc, rng);
    expect_bit_identical(flat, with_identity, rng);
    // And the sets agree with the plain intersection by mutual containment.
    EXPECT_TRUE(same_set(flat.soft_set, a.soft_set.intersect(b.soft_set).intersect(c.soft_set)));
  }
  EXPECT_GT(checked, 500);
}

TEST(Compose, IdentityLeavesABehaviorUnchanged) {
  Random rng(11);
  const Behavior a = random_behavior(rng, "a");
  const std::array v{a, identity_behavior()};
  const Behavior x = compose(v, "a");
  EXPECT_TRUE(same_set(x.soft_set, a.soft_set));
  EXPECT_EQ(x.window, a.window);
}

TEST(Compose, EmptyIntersectionNamesAPair) {
  const auto a = make("left", Polytope::box(Vector2(0, 0), Vector2(1, 1)));
  const auto b = make("middle", Polytope::box(Vector2(0.5, 0), Vector2(3, 1)));
  const auto c = make("right", Polytope::box(Vector2(2, 0), Vector2(3, 1)));
  const std::array v{a, b, c};
  try {
    compose(v, "all");
    FAIL();
  } catch (const BehaviorError& e) {
    EXPECT_STREQ(e.what(),
                 "composition 'all' has an empty viable set: the sets of behaviors 'left' and 'right' do not "
                 "intersect; the composition rule (Def. 6) needs a non-empty intersection");
  }
}

TEST(Compose, EmptyIntersectionOfThreeNamesAllThree) {
  // Three half-planes that meet pairwise but not all together (Helly: a
  // smallest infeasible subset in the plane has at most three members).
  auto half = [](double a0, double a1, double b) {
    const Eigen::Vector3d r(a0, a1, b);
    return Polytope::from_halfplanes(std::span<const Eigen::Vector3d>(&r, 1));
  };
  const std::array v{make("x", Polytope::box(Vector2(-5, -5), Vector2(5, 5))),
                     make("p", half(0, -1, 0)),                    // y >= 0
                     make("q", half(1, 1, -1)),                    // x + y <= -1
                     make("r", half(-1, 1, -1))};                  // y - x <= -1  (y <= x - 1)
  try {
    compose(v, "tri");
    FAIL();
  } catch (const BehaviorError& e) {
    EXPECT_NE(std::string(e.what()).find("the sets of behaviors 'p', 'q' and 'r' do not intersect"),
              std::string::npos)
        << e.what();
  }
}

TEST(Compose, EmptyWindowNamesTheTwoEnds) {
  const auto a = make("early", Polytope(2), {}, {0, 5});
  const auto b = make("late", Polytope(2), {}, {6, 9});
  const std::array v{a, b};
  try {
    compose(v, "never");
    FAIL();
  } catch (const BehaviorError& e) {
    EXPECT_STREQ(e.what(),
                 "composition 'never' has an empty time window: behavior 'late' starts at 6 s but 'early' ends "
                 "at 5 s; the windows must overlap");
  }
}

TEST(Compose, RefusesNoBehaviors) {
  EXPECT_THROW(compose(std::span<const Behavior>{}, "nothing"), BehaviorError);
}

TEST(Compose, GeneralCombiner) {
  const auto a = make("a", Polytope(2), VelocityProfile::forward());
  const auto b = make("b", Polytope(2), VelocityProfile::turn_left());
  const std::array v{a, b};
  const Behavior m = compose(v, "max", [](std::span<const StateVector> p) {
    StateVector out = p[0];
    for (const auto& x : p) out = out.cwiseMax(x);
    return out;
  });
  StateVector q(3);
  q << 0, 0, 0;
  const auto p = m.profile.evaluate(0, q);
  EXPECT_EQ(p[0], 1.0);
  EXPECT_EQ(p[2], 1.0);
}

TEST(Behavior, ValidateRefusesBadWindows) {
  auto b = make("w", Polytope(2), {}, {3, 1});
  try {
    b.validate();
    FAIL();
  } catch (const BehaviorError& e) {
    EXPECT_STREQ(e.what(), "behavior 'w': time window [3, 1] is empty; t0 <= t1 is required");
  }
  b.window = {std::nan(""), 1};
  EXPECT_THROW(b.validate(), BehaviorError);
  b.window = {};
  b.soft_set = Polytope(3);
  EXPECT_THROW(b.validate(), BehaviorError);
}

}  // namespace
}  // namespace viabot
