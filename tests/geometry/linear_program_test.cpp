// maximize_linear: closed forms, random planar and 3-D LPs against brute-force
// vertex enumeration, unboundedness, degenerate starts and row masks.
#include "viabot/geometry/linear_program.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <vector>
#include <string>

#include "random_sets.hpp"

namespace viabot {
namespace {

using test::Rng;
using test::uniform;

// max c·v over all feasible intersections of n rows (the LP optimum, when
// the feasible set is bounded and has a vertex).
double brute_max(const LpMatrix& A, const Vector& b, const Vector& c) {
  const int m = static_cast<int>(A.rows()), n = static_cast<int>(A.cols());
  double best = -INFINITY;
  std::vector<int> idx(n);
  auto rec = [&](auto&& self, int depth, int start) -> void {
    if (depth == n) {
      Eigen::MatrixXd M(n, n);
      Eigen::VectorXd r(n);
      for (int k = 0; k < n; ++k) {
        M.row(k) = A.row(idx[k]);
        r[k] = b[idx[k]];
      }
      Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
      if (lu.rank() < n) return;
      const Eigen::VectorXd x = lu.solve(r);
      if (((A * x - b).array() <= 1e-9).all()) best = std::max(best, c.dot(x));
      return;
    }
    for (int i = start; i < m; ++i) {
      idx[depth] = i;
      self(self, depth + 1, i + 1);
    }
  };
  rec(rec, 0, 0);
  return best;
}

// A bounded random LP around `center`: a random set of m rows containing
// the center plus a bounding box of half-width 3, so that the optimum exists.
void random_bounded_lp(Rng& g, const Vector& center, int m, LpMatrix& A, Vector& b) {
  const int n = static_cast<int>(center.size());
  A.resize(m + 2 * n, n);
  b.resize(m + 2 * n);
  for (int i = 0; i < m; ++i) {
    const Vector direction = test::unit_vector(g, n);
    const Vector a = direction * uniform(g, 0.5, 2.0);  // unnormalized rows
    A.row(i) = a.transpose();
    b[i] = a.dot(center) + uniform(g, 0.1, 1.0);
  }
  for (int k = 0; k < n; ++k) {
    A.row(m + 2 * k).setZero();
    A(m + 2 * k, k) = 1.0;
    b[m + 2 * k] = center[k] + 3.0;
    A.row(m + 2 * k + 1).setZero();
    A(m + 2 * k + 1, k) = -1.0;
    b[m + 2 * k + 1] = -center[k] + 3.0;
  }
}

TEST(LinearProgram, SquareClosedForm) {
  LpMatrix A(4, 2);
  A << 1, 0, -1, 0, 0, 1, 0, -1;
  Vector b(4);
  b << 1, 1, 2, 2;
  const LpSolution s = maximize_linear(A, b, Vector2(1, 1), Vector2(0, 0));
  ASSERT_EQ(s.status, LpSolution::Status::kOptimal);
  EXPECT_NEAR(s.value, 3.0, 1e-15);
  EXPECT_NEAR(s.x[0], 1.0, 1e-15);
  EXPECT_NEAR(s.x[1], 2.0, 1e-15);
  // The multipliers certify optimality: c = Σ λ a.
  Vector2 comb = Vector2::Zero();
  for (std::size_t k = 0; k < s.working.size(); ++k) {
    EXPECT_GE(s.multipliers[k], 0.0);
    comb += s.multipliers[k] * A.row(s.working[k]).transpose();
  }
  EXPECT_LE((comb - Vector2(1, 1)).norm(), 1e-15);
}

TEST(LinearProgram, ZeroObjectiveReturnsTheStart) {
  LpMatrix A(1, 2);
  A << 1, 0;
  const LpSolution s = maximize_linear(A, Vector::Ones(1), Vector2(0, 0), Vector2(-3, 4));
  EXPECT_EQ(s.status, LpSolution::Status::kOptimal);
  EXPECT_EQ(s.x, Vector(Vector2(-3, 4)));
}

TEST(LinearProgram, UnboundedReportsARay) {
  LpMatrix A(2, 2);
  A << 1, 1, -1, 1;  // a downward wedge y ≤ 1 − |x|
  Vector b = Vector::Ones(2);
  const LpSolution down = maximize_linear(A, b, Vector2(0, -1), Vector2(0, 0));
  ASSERT_EQ(down.status, LpSolution::Status::kUnbounded);
  EXPECT_GT(down.ray.dot(Vector2(0, -1)), 0.0);
  EXPECT_LE((A * down.ray).maxCoeff(), 1e-15);
  const LpSolution up = maximize_linear(A, b, Vector2(0, 1), Vector2(0, -5));
  ASSERT_EQ(up.status, LpSolution::Status::kOptimal);
  EXPECT_NEAR(up.value, 1.0, 1e-15);
  // An optimum on a line (no vertex): max y over the half-plane y ≤ 2.
  LpMatrix H(1, 2);
  H << 0, 1;
  const LpSolution line = maximize_linear(H, Vector::Constant(1, 2.0), Vector2(0, 1), Vector2(5, 0));
  ASSERT_EQ(line.status, LpSolution::Status::kOptimal);
  EXPECT_NEAR(line.value, 2.0, 1e-15);
  EXPECT_EQ(line.x[0], 5.0);
}

TEST(LinearProgram, RowMaskIgnoresRows) {
  LpMatrix A(3, 1);
  A << 1, 1, -1;
  Vector b(3);
  b << 1, 5, 0;
  EXPECT_NEAR(maximize_linear(A, b, Vector::Ones(1), Vector::Zero(1)).value, 1.0, 1e-15);
  EXPECT_NEAR(maximize_linear(A, b, Vector::Ones(1), Vector::Zero(1), {0, 1, 1}).value, 5.0, 1e-15);
  EXPECT_EQ(maximize_linear(A, b, Vector::Ones(1), Vector::Zero(1), {0, 0, 1}).status,
            LpSolution::Status::kUnbounded);
}

TEST(LinearProgram, DegenerateVertexStart) {
  // Eight lines through (1, 1), starting there: the degenerate vertex must
  // not cycle, and the optimum of several objectives is found.
  std::vector<Eigen::Vector3d> rows = {{1, 0, 1}, {-1, 0, 0}, {0, 1, 1}, {0, -1, 0}};
  for (double s : {0.2, 0.5, 2.0, 5.0}) rows.push_back({1.0, s, 1.0 + s});
  LpMatrix A(static_cast<int>(rows.size()), 2);
  Vector b(static_cast<int>(rows.size()));
  for (int i = 0; i < A.rows(); ++i) {
    A.row(i) << rows[i][0], rows[i][1];
    b[i] = rows[i][2];
  }
  Rng g(31);
  for (int k = 0; k < 500; ++k) {
    SCOPED_TRACE("seed 31, case " + std::to_string(k));
    const Vector c = test::unit_vector(g, 2);
    const LpSolution s = maximize_linear(A, b, c, Vector2(1, 1));
    ASSERT_EQ(s.status, LpSolution::Status::kOptimal);
    EXPECT_NEAR(s.value, brute_max(A, b, c), 1e-12);
  }
}

TEST(LinearProgram, RandomPlanarAndSpatialAgainstVertexEnumeration) {
  Rng g(37);
  int cases = 0;
  for (int n : {2, 3}) {
    for (const double offset : {0.0, 1e4}) {
      for (int k = 0; k < 3000; ++k, ++cases) {
        SCOPED_TRACE("seed 37, dim " + std::to_string(n) + ", offset " + std::to_string(offset) +
                     ", case " + std::to_string(k));
        const Vector center = Vector::Constant(n, offset) + test::random_point(g, Vector::Zero(n), 1.0);
        LpMatrix A;
        Vector b;
        random_bounded_lp(g, center, test::uniform_int(g, 1, n == 2 ? 12 : 8), A, b);
        const Vector direction = test::unit_vector(g, n);
        const Vector c = direction * uniform(g, 0.1, 10.0);
        const LpSolution s = maximize_linear(A, b, c, center);
        ASSERT_EQ(s.status, LpSolution::Status::kOptimal);
        const double scale = std::max(1.0, offset) * c.norm();
        EXPECT_NEAR(s.value, brute_max(A, b, c), 1e-11 * scale);
        EXPECT_LE((A * s.x - b).maxCoeff(), 1e-11 * std::max(1.0, offset));
      }
    }
  }
  EXPECT_EQ(cases, 12000);
}

// The overload that fills a caller's LpSolution with a caller's workspace
// (the per-step path) against the one that returns a fresh solution: the
// same status, point, value, working set, multipliers and iteration count,
// bit for bit, over 1500 random LPs whose sizes (1 to 30 rows), dimensions
// (2 to 4) and masks change from one to the next, some unbounded, all
// through one workspace and one solution.
TEST(LinearProgram, ReusedWorkspaceGivesTheFreshResult) {
  Rng rng(20261221);
  LpWorkspace workspace;
  LpSolution reused;
  int unbounded = 0;
  for (int c = 0; c < 1500; ++c) {
    const int n = 2 + c % 3;
    const int m = test::uniform_int(rng, 1, 30);
    LpMatrix A(m, n);
    Vector b(m);
    for (int i = 0; i < m; ++i) {
      const Vector direction = test::unit_vector(rng, n);
      A.row(i) = direction.transpose() * uniform(rng, 0.5, 3.0);
      b[i] = uniform(rng, 0.1, 2.0);  // x0 = 0 is feasible
    }
    std::vector<char> enabled;
    if (c % 5 == 0) {
      enabled.assign(static_cast<std::size_t>(m), 1);
      for (auto& e : enabled) e = test::uniform_int(rng, 0, 3) != 0 ? 1 : 0;
    }
    const Vector objective = test::unit_vector(rng, n);
    const Vector x0 = Vector::Zero(n);
    const LpSolution fresh = maximize_linear(A, b, objective, x0, enabled);
    maximize_linear(A, b, objective, x0, enabled, workspace, reused);
    ASSERT_EQ(reused.status, fresh.status) << c;
    ASSERT_EQ(reused.x.size(), fresh.x.size()) << c;
    EXPECT_EQ(std::memcmp(reused.x.data(), fresh.x.data(), sizeof(double) * static_cast<std::size_t>(n)), 0) << c;
    EXPECT_EQ(std::memcmp(&reused.value, &fresh.value, sizeof(double)), 0) << c;
    EXPECT_EQ(reused.working, fresh.working) << c;
    EXPECT_EQ(reused.multipliers, fresh.multipliers) << c;
    EXPECT_EQ(reused.iterations, fresh.iterations) << c;
    if (fresh.status == LpSolution::Status::kUnbounded) {
      ++unbounded;
      ASSERT_EQ(reused.ray.size(), fresh.ray.size()) << c;
      EXPECT_EQ(std::memcmp(reused.ray.data(), fresh.ray.data(), sizeof(double) * static_cast<std::size_t>(n)), 0)
          << c;
    }
  }
  EXPECT_GT(unbounded, 100);
  EXPECT_LT(unbounded, 1400);
}

}  // namespace
}  // namespace viabot
