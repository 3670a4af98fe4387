// Property harness run over every ArcModel (the unicycle and the car): the
// projection onto F(q, U) and the sampled-data command of arc_model.hpp.
#include "viabot/models/arc_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "models/model_test_util.hpp"
#include "viabot/models/car_like.hpp"
#include "viabot/models/unicycle.hpp"

namespace viabot {
namespace {

using test::input;
using test::pose;
using test::Rng;

std::unique_ptr<ArcModel> random_model(Rng& rng, bool car) {
  if (car) {
    const double v_max = rng.uniform(0.05, 2.0), r_min = rng.uniform(0.05, 1.0);
    return std::make_unique<CarLike>(v_max, r_min);
  }
  const double w_scale = rng.below(2) == 0 ? 0.5 : rng.uniform(0.1, 1.0);
  const double v_max = rng.uniform(0.05, 2.0), w_max = rng.uniform(0.2, 10.0);
  return std::make_unique<Unicycle>(v_max, w_max, w_scale);
}

struct Case {
  StateVector q;
  StateVector p;
  double dt;
  std::vector<PathConstraint> constraints;
};

Case random_case(Rng& rng, const ArcModel& m) {
  Case c;
  const double theta = rng.angle();
  const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1);
  c.q = pose(x, y, theta);
  c.dt = std::exp(rng.uniform(std::log(1e-3), std::log(0.2)));
  const double reach = m.v_max() * c.dt;
  const int k = 1 + rng.below(4);
  for (int i = 0; i < k; ++i) {
    PathConstraint pc;
    // Half of the normals near the heading, where constraints bind.
    const double a = rng.below(2) == 0 ? theta + rng.uniform(-2.0, 2.0) : rng.angle();
    pc.normal = Vector2(std::cos(a), std::sin(a));
    switch (rng.below(5)) {
      case 0: pc.allowed_growth = 0.0; break;
      case 1: pc.allowed_growth = rng.uniform(0, 0.01) * reach; break;
      case 2: pc.allowed_growth = rng.uniform(0, 0.3) * reach; break;
      case 3: pc.allowed_growth = rng.uniform(0, 1.0) * reach; break;
      default: pc.allowed_growth = rng.uniform(0.5, 1.5) * reach; break;
    }
    c.constraints.push_back(pc);
  }
  const double speed = rng.uniform(0, 1.5) * m.v_max();
  const Vector2 pv = speed * rng.unit_vector();
  c.p = pose(pv.x(), pv.y(), rng.uniform(-1.5, 1.5) * m.omega_bound());
  if (rng.below(4) == 0) c.p[2] = rng.uniform(-1e-8, 1e-8);
  return c;
}

std::string describe(const Case& c) {
  std::ostringstream os;
  os.precision(17);
  os << "q=(" << c.q.transpose() << ") p=(" << c.p.transpose() << ") dt=" << c.dt;
  for (const PathConstraint& pc : c.constraints) os << " [n=(" << pc.normal.transpose() << ") g=" << pc.allowed_growth << "]";
  return os.str();
}

double cost_of(const StateVector& q, const StateVector& p, double v, double w) {
  const double dx = v * std::cos(q[2]) - p[0], dy = v * std::sin(q[2]) - p[1], dw = w - p[2];
  return dx * dx + dy * dy + dw * dw;
}

bool admissible(const ArcModel& m, const Case& c, double v, double w) {
  for (const PathConstraint& pc : c.constraints)
    if (m.path_support(c.q, input(v, w), c.dt, pc.normal) > pc.allowed_growth) return false;
  return true;
}

class ArcModelProperties : public testing::TestWithParam<bool> {};

TEST_P(ArcModelProperties, ProjectionIsNearestPointOfU) {
  Rng rng(GetParam() ? 21 : 22);
  for (int i = 0; i < 2000; ++i) {
    SCOPED_TRACE(i);
    const auto m = random_model(rng, GetParam());
    const double v = rng.uniform(-1, 2) * m->v_max(), w = rng.uniform(-2, 2) * m->omega_bound();
    const Vector2 x = m->project_input(v, w);
    ASSERT_TRUE(m->contains_input(input(x.x(), x.y())));
    ASSERT_TRUE(m->input_set().contains(Vector2(x.x(), x.y()), 1e-12));
    const double d = (x - Vector2(v, w)).squaredNorm();
    // No point of a dense sample of U is nearer.
    for (int k = 0; k < 200; ++k) {
      const double vs = rng.uniform(0, 1) * m->v_max();
      const double ws = rng.uniform(-1, 1) * std::min(m->omega_bound(), m->turn_radius() > 0 ? vs / m->turn_radius() : m->omega_bound());
      ASSERT_GE((Vector2(vs, ws) - Vector2(v, w)).squaredNorm(), d - 1e-12);
    }
    // Idempotent.
    const Vector2 y = m->project_input(x.x(), x.y());
    ASSERT_EQ(x, y);
  }
}

// The automaton calls project_velocity() instead of nearest_admissible_input()
// when no facet is within reach (robot_model.hpp): the two must agree to the
// bit there, and so must speed() with the norm of velocity() to rounding.
TEST_P(ArcModelProperties, WithoutConstraintsTheCommandIsTheProjection) {
  Rng rng(GetParam() ? 23 : 24);
  for (int i = 0; i < 20000; ++i) {
    const auto m = random_model(rng, GetParam());
    const Case c = random_case(rng, *m);
    const AdmissibleInput a = m->nearest_admissible_input(c.q, c.p, c.dt, {});
    const InputVector u = m->project_velocity(c.q, c.p);
    ASSERT_EQ(a.u, u) << describe(c);
    ASSERT_TRUE(a.is_projection) << describe(c);
    const double norm = m->velocity(c.q, u).norm();
    ASSERT_NEAR(m->speed(c.q, u), norm, 4.0 * kEps * norm) << describe(c);
  }
}

// A held input for the motion tests: v in [0, v_max], and ω = 0 (a straight
// segment) in a quarter of the cases, else anywhere in [−ω_max, ω_max].
InputVector random_held_input(Rng& rng, const ArcModel& m) {
  const double v = rng.uniform(0, 1) * m.v_max();
  const double w = rng.below(4) == 0 ? 0.0 : rng.uniform(-1, 1) * m.omega_bound();
  return input(v, w);
}

// The simulator's interval counters read sample_positions(), which shares
// the heading's trigonometry: it must give advance()'s positions to the bit,
// and so must the generic version every other model inherits.
TEST_P(ArcModelProperties, SamplePositionsAreAdvancesPositions) {
  Rng rng(GetParam() ? 25 : 26);
  for (int i = 0; i < 5000; ++i) {
    const auto m = random_model(rng, GetParam());
    const Case c = random_case(rng, *m);
    const InputVector u = random_held_input(rng, *m);
    const std::size_t n = 1 + static_cast<std::size_t>(rng.below(8));
    std::vector<Vector2> fast(n), generic(n);
    m->sample_positions(c.q, u, c.dt, fast);
    m->RobotModel::sample_positions(c.q, u, c.dt, generic);
    for (std::size_t k = 0; k < n; ++k) {
      const Vector2 want = RobotModel::position(m->advance(c.q, u, c.dt * static_cast<double>(k + 1) / static_cast<double>(n)));
      ASSERT_EQ(fast[k], want) << describe(c) << " u=(" << u[0] << ", " << u[1] << ") k=" << k << "/" << n;
      ASSERT_EQ(generic[k], want) << describe(c) << " k=" << k << "/" << n;
    }
  }
}

// The simulator moves each robot with advance_sampled(), which reuses the
// last sub-sampled position: the state must be advance()'s to the bit (also
// for counts n whose dt·n/n is not dt), and the positions sample_positions()'.
TEST_P(ArcModelProperties, AdvanceSampledIsAdvance) {
  Rng rng(GetParam() ? 27 : 28);
  for (int i = 0; i < 5000; ++i) {
    const auto m = random_model(rng, GetParam());
    const Case c = random_case(rng, *m);
    const InputVector u = random_held_input(rng, *m);
    const std::size_t n = rng.below(3) == 0 ? 4 : static_cast<std::size_t>(rng.below(8));
    std::vector<Vector2> fast(n), generic(n), want(n);
    const StateVector q_fast = m->advance_sampled(c.q, u, c.dt, fast);
    const StateVector q_generic = m->RobotModel::advance_sampled(c.q, u, c.dt, generic);
    m->sample_positions(c.q, u, c.dt, want);
    const StateVector q_want = m->advance(c.q, u, c.dt);
    ASSERT_EQ(q_fast, q_want) << describe(c) << " u=(" << u[0] << ", " << u[1] << ") n=" << n;
    ASSERT_EQ(q_generic, q_want) << describe(c) << " n=" << n;
    ASSERT_EQ(fast, want) << describe(c) << " n=" << n;
    ASSERT_EQ(generic, want) << describe(c) << " n=" << n;
  }
}

TEST_P(ArcModelProperties, NearestAdmissibleInput) {
  // (a) admissible, analytically and on a sub-grid of advance() positions;
  // (b) the projection when that is admissible; (d) bit-identical on repeat;
  // and the command lies in U. 20,000 cases per model.
  Rng rng(GetParam() ? 31 : 32);
  long evaluations = 0, searched = 0, fast = 0;
  int max_evaluations = 0;
  for (int i = 0; i < 20000; ++i) {
    const auto m = random_model(rng, GetParam());
    const Case c = random_case(rng, *m);
    SCOPED_TRACE(testing::Message() << "case " << i << " " << describe(c));
    AdmissibleSearchStats stats;
    const AdmissibleInput r = m->nearest_admissible_input(c.q, c.p, c.dt, c.constraints, &stats);
    const double v = r.u[0], w = r.u[1];
    ASSERT_TRUE(m->contains_input(r.u)) << v << " " << w;
    ASSERT_TRUE(admissible(*m, c, v, w)) << v << " " << w;
    for (int k = 1; k <= 200; ++k) {
      const StateVector x = m->advance(c.q, r.u, c.dt * k / 200);
      for (const PathConstraint& pc : c.constraints) {
        ASSERT_LE(pc.normal.dot(Vector2(x[0] - c.q[0], x[1] - c.q[1])), pc.allowed_growth + 1e-12);
      }
    }
    const InputVector proj = m->project_velocity(c.q, c.p);
    if (admissible(*m, c, proj[0], proj[1])) {
      ASSERT_TRUE(r.is_projection);
      ASSERT_EQ(r.u, proj);
    }
    if (r.is_projection) {
      ASSERT_EQ(r.u, proj);
    }
    ASSERT_NEAR(r.cost, cost_of(c.q, c.p, v, w), 1e-12 * (1.0 + r.cost));
    const AdmissibleInput again = m->nearest_admissible_input(c.q, c.p, c.dt, c.constraints);
    ASSERT_EQ(again.u, r.u);
    ASSERT_EQ(again.cost, r.cost);
    if (stats.fast_path) {
      ++fast;
    } else {
      ++searched;
      evaluations += stats.evaluations;
      max_evaluations = std::max(max_evaluations, stats.evaluations);
    }
  }
  RecordProperty("searched", static_cast<int>(searched));
  RecordProperty("mean_evaluations", static_cast<int>(evaluations / std::max(1L, searched)));
  RecordProperty("max_evaluations", max_evaluations);
  std::printf("[ stats    ] fast %ld, searched %ld, mean evaluations %.1f, max %d\n", fast, searched,
              static_cast<double>(evaluations) / static_cast<double>(std::max(1L, searched)), max_evaluations);
  EXPECT_GT(searched, 2000);  // the harness does exercise the search
}

TEST_P(ArcModelProperties, NearestAdmissibleInputIsOptimalAgainstBruteForce) {
  // (c) a dense grid over U (400 turn rates × 200 speeds, plus v = 0): its
  // best admissible cost may not beat ours by more than kSlack.
  constexpr double kSlack = 1e-9;
  Rng rng(GetParam() ? 41 : 42);
  double worst = 0.0;
  for (int i = 0; i < 300; ++i) {
    const auto m = random_model(rng, GetParam());
    const Case c = random_case(rng, *m);
    SCOPED_TRACE(testing::Message() << "case " << i << " " << describe(c));
    const AdmissibleInput r = m->nearest_admissible_input(c.q, c.p, c.dt, c.constraints);
    double brute = cost_of(c.q, c.p, 0.0, 0.0);
    const double W = m->omega_bound();
    for (int a = 0; a <= 400; ++a) {
      const double w = -W + 2.0 * W * a / 400;
      const double lo = m->turn_radius() * std::abs(w);
      for (int b = 0; b <= 200; ++b) {
        const double v = lo + (m->v_max() - lo) * b / 200;
        if (!m->contains_input(input(v, w))) continue;
        const double cost = cost_of(c.q, c.p, v, w);
        if (cost < brute && admissible(*m, c, v, w)) brute = cost;
      }
    }
    worst = std::max(worst, r.cost - brute);
    ASSERT_LE(r.cost, brute + kSlack * (1.0 + brute));
  }
  std::printf("[ stats    ] largest (ours - brute force) %.3g\n", worst);
}

// Found by the seed-offset soak (offset 39, case 29 of the test above): the
// robust search's bracket [ω* − R, ω* + R] is centred on ω*, so its middle
// grid node, ω* clamped and the projection's ω were one node three times,
// and Brent ran between the best node and its own duplicate: the side where
// the minimum lay was never searched, and the answer cost 6.4e-7 more than
// the minimum (0.026891555 against 0.026890695, exact h on 2·10⁶ turn rates).
TEST(ArcModel, TheRobustSearchLooksOnBothSidesOfACoincidentBestNode) {
  const CarLike car(0.19756243818031166, 0.44188147469257699);
  const StateVector q = pose(0.9833928786778241, -0.24093649249425164, 0.337210152928062);
  const StateVector p = pose(0.13038828526470142, 0.15738778169406989, -0.10449059985612655);
  const double dt = 0.060030535101246001;
  const std::vector<PathConstraint> constraints = {
      {Vector2(0.18150271153682146, -0.98339044418012389), 0.00025924448473546422},
      {Vector2(0.35938040929626691, -0.93319114945119774), 9.9326445281550324e-05}};
  AdmissibleSearchStats stats;
  const AdmissibleInput r = car.nearest_admissible_input(q, p, dt, constraints, &stats);
  ASSERT_FALSE(stats.certified);  // the robust search answered
  const Case c{q, p, dt, constraints};
  ASSERT_TRUE(admissible(car, c, r.u[0], r.u[1]));
  // h(ω) in closed form: the speed is v* clamped to [r|ω|, V(ω)], V from the
  // support of the unit-speed arc, which scales with v.
  const double vstar = p[0] * std::cos(q[2]) + p[1] * std::sin(q[2]);
  double best = std::numeric_limits<double>::infinity();
  const double W = car.omega_bound();
  for (int k = 0; k <= 200000; ++k) {
    const double w = -W + 2.0 * W * k / 200000;
    double V = car.v_max();
    for (const PathConstraint& pc : constraints) {
      const double support = car.path_support(q, input(1.0, w), dt, pc.normal);
      if (support > 0.0) V = std::min(V, pc.allowed_growth / support);
    }
    if (V < car.turn_radius() * std::abs(w)) continue;
    best = std::min(best, cost_of(q, p, std::clamp(vstar, car.turn_radius() * std::abs(w), V), w));
  }
  EXPECT_NEAR(best, 0.0268906947, 1e-10);
  EXPECT_LE(r.cost, best + 1e-13);
}

INSTANTIATE_TEST_SUITE_P(Models, ArcModelProperties, testing::Values(false, true),
                         [](const testing::TestParamInfo<bool>& param_info) { return param_info.param ? "Car" : "Unicycle"; });

}  // namespace
}  // namespace viabot

namespace viabot {
namespace {

TEST(ArcModelSearch, BorderCaseIsCertifiedInFewEvaluations) {
  // On a facet (normal +x) of the paper's unicycle, heading 0.2 rad out of
  // it, with the elliptic profile (ω* = 1 beyond W = 0.5): the answer is to
  // turn at W in place (v at rounding level), proven by the certificate.
  const Unicycle m(0.1, 1.0);
  const double theta = 0.5 * std::numbers::pi - 0.2;
  const StateVector q = test::pose(0.3, 0.0, -theta);  // heading (sin 0.2, −cos 0.2): outward
  const StateVector p = test::pose(std::cos(q[2]), std::sin(q[2]), 1.0);
  const PathConstraint border{Vector2(1.0, 0.0), 1.4e-14};
  AdmissibleSearchStats stats;
  const AdmissibleInput r = m.nearest_admissible_input(q, p, 0.01, {&border, 1}, &stats);
  EXPECT_TRUE(stats.certified);
  EXPECT_FALSE(stats.fast_path);
  EXPECT_LE(stats.evaluations, 6);
  EXPECT_EQ(r.u[1], 0.5);
  EXPECT_LT(r.u[0], 1e-9);
  EXPECT_LE(m.path_support(q, r.u, 0.01, border.normal), border.allowed_growth);
}

TEST(ArcModelSearch, CertifiedAnswersAreCommonInTheHarness) {
  // Over the random cases of the property harness (whose optimality is
  // checked against brute force above), the certificate answers a good
  // share of the searched unicycle cases.
  Rng rng(32);
  int searched = 0, certified = 0;
  for (int i = 0; i < 5000; ++i) {
    const auto m = random_model(rng, false);
    const Case c = random_case(rng, *m);
    AdmissibleSearchStats stats;
    m->nearest_admissible_input(c.q, c.p, c.dt, c.constraints, &stats);
    if (stats.fast_path) continue;
    ++searched;
    if (stats.certified) ++certified;
  }
  std::printf("[ stats    ] certified %d of %d searched\n", certified, searched);
  EXPECT_GT(certified, searched / 5);
}

}  // namespace
}  // namespace viabot
