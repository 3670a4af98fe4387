// Polytope queries answered by linear programs (linear_program.hpp):
// Chebyshev ball, emptiness, containment of a polytope, redundancy,
// boundedness (in the plane mostly from the normals' directions instead).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "viabot/core/error.hpp"
#include "viabot/geometry/linear_program.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot {
namespace {

// The Chebyshev LP's buffers, kept per thread so that the per-step path
// (the automaton asks for the centre of a moving formation slot at every
// supervisor instant) allocates nothing once they have grown: the problem's
// matrix and offsets, the solver's workspace and its solution, and a ball
// for is_empty(). Nothing in them outlives a call's meaning: every entry a
// call reads, that call wrote (test: PolytopeQueries.ChebyshevBallIsTheSameOnAFreshThread).
struct ChebyshevScratch {
  std::vector<double> matrix, offsets, products;
  Vector c, x0;
  LpWorkspace workspace;
  LpSolution solution;
  Polytope::Ball ball;
};

ChebyshevScratch& chebyshev_scratch() {
  thread_local ChebyshevScratch scratch;
  return scratch;
}

// max r s.t. aᵢ·x + r ≤ bᵢ, r ≤ cap, over (x, r), into scratch.solution.
// Feasible at x = 0 with r = min(cap, min bᵢ), so no phase 1 is needed.
const LpSolution& chebyshev_lp(const Eigen::Ref<const Polytope::Matrix>& A, const Eigen::Ref<const Vector>& b,
                               double cap, ChebyshevScratch& scratch) {
  const int m = static_cast<int>(A.rows());
  const int n = static_cast<int>(A.cols());
  scratch.matrix.resize(static_cast<std::size_t>(m + 1) * static_cast<std::size_t>(n + 1));
  scratch.offsets.resize(static_cast<std::size_t>(m + 1));
  Eigen::Map<LpMatrix> M(scratch.matrix.data(), m + 1, n + 1);
  Eigen::Map<Vector> rhs(scratch.offsets.data(), m + 1);
  M.setZero();
  M.topLeftCorner(m, n) = A;
  M.col(n).setOnes();
  rhs.head(m) = b;
  rhs[m] = cap;
  scratch.c.setZero(n + 1);
  scratch.c[n] = 1.0;
  scratch.x0.setZero(n + 1);
  scratch.x0[n] = std::min(cap, b.minCoeff());
  maximize_linear(M, rhs, scratch.c, scratch.x0, {}, scratch.workspace, scratch.solution);
  return scratch.solution;
}

// Gaps between normal directions within this of π [rad] are left to the
// linear programs (see bounded_by_normal_gaps).
constexpr double kGapMargin = 1e-6;

// Boundedness of a planar set from the directions of its normals alone: P
// is bounded iff they leave no angular gap of π or more, since a gap of π
// or more holds a direction d with a·d ≤ 0 for every row a (a recession
// direction). Answers only where the widest gap is more than kGapMargin
// from π. There every unit d has a row with a·d ≥ sin(kGapMargin/2) ≈ 5e-7,
// or some d has a·d ≤ −5e-7 for every row: five orders of magnitude beyond
// the LP's own tolerances (1e-12), so the LP gives the same answer. Nearer
// to π, it leaves the answer to the LP (nullopt).
std::optional<bool> bounded_by_normal_gaps(const Eigen::Ref<const Polytope::Matrix>& A) {
  const auto m = static_cast<std::size_t>(A.rows());
  constexpr std::size_t kSmall = 32;  // the angles of up to this many rows stay on the stack
  std::array<double, kSmall> small{};
  std::vector<double> large;
  double* const angle = m <= kSmall ? small.data() : (large.resize(m), large.data());
  for (std::size_t i = 0; i < m; ++i) {
    angle[i] = std::atan2(A(static_cast<Eigen::Index>(i), 1), A(static_cast<Eigen::Index>(i), 0));
  }
  std::sort(angle, angle + m);
  double widest = angle[0] + 2.0 * std::numbers::pi - angle[m - 1];
  for (std::size_t i = 1; i < m; ++i) widest = std::max(widest, angle[i] - angle[i - 1]);
  if (widest < std::numbers::pi - kGapMargin) return true;
  if (widest > std::numbers::pi + kGapMargin) return false;
  return std::nullopt;
}

// A sufficient test for boundedness that takes no angles: the rows run
// counter-clockwise round the circle of normal directions, once, each turn
// from one normal to the next between asin(kOrderedTurn) ≈ 1e-5 rad and
// π − 1e-5 rad. Then every gap between neighbouring normals is below
// π − 1e-5, ten times kGapMargin away from π, and bounded_by_normal_gaps()
// would say "bounded" too. A regular polygon's rows are so (regular_polygon(),
// a formation slot turned with its leader, asked at every update); rows in
// any other order are left to bounded_by_normal_gaps() (false here).
constexpr double kOrderedTurn = 1e-5;

bool bounded_by_ordered_normals(const Eigen::Ref<const Polytope::Matrix>& A) {
  const Eigen::Index m = A.rows();
  int turns_past_zero = 0;  // times the sequence passes the direction (1, 0)
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Index j = i + 1 == m ? 0 : i + 1;
    // Unit normals: the cross product is the sine of the turn from i to j.
    const double turn_sine = A(i, 0) * A(j, 1) - A(i, 1) * A(j, 0);
    if (!(turn_sine > kOrderedTurn)) return false;
    // A counter-clockwise turn below π from below the x-axis to on or above
    // it passes the direction (1, 0).
    if (A(i, 1) < 0.0 && A(j, 1) >= 0.0) ++turns_past_zero;
  }
  return turns_past_zero == 1;
}

// Emptiness from a Chebyshev ball of P: its radius below minus the
// rounding-level tolerance at the size of P's numbers and of the center.
bool ball_says_empty(const Polytope::Ball& ball, double scale) {
  return ball.radius < -scaled_tolerance(std::max(scale, ball.center.cwiseAbs().maxCoeff()));
}

// Planar sets with up to this many rows get the witness search below.
constexpr int kMaxWitnessRows = 128;

// A planar set's best vertex candidate: of the crossings of every two facet
// lines, the one whose least slack (rows are unit) is largest, written into
// `ball` if it beats ball.radius. Called only when the Chebyshev LP's ball
// says empty: with facets within ~1e-14 rad of opposite, a needle ~1e-14 m
// wide, the LP can end with the sign of the radius wrong (found by the
// seed-offset soak of Projection.SliverWedgeIsNotEmpty: radius −1.5e-14
// claimed for a needle whose apex, the crossing of its two long sides, is
// inside every row). A non-empty planar set other than a strip or a
// half-plane has a vertex, so this catches the LP's error on any such set;
// a strip or half-plane has none, and there the LP's answer stands. A
// crossing is found along one of its two lines, from each in
// turn: p = bᵢaᵢ + t·dᵢ with t from row j, so that p is on line i to
// rounding and on line j to rounding times the small angle between them;
// Cramer's rule, at a determinant of 7e-15, put that apex 2.7e-5 m outside.
// Each candidate's slacks are evaluated directly, so the radius reported
// is the one that point has. O(m³), on this rare path only; nothing is
// allocated.
void improve_by_vertex_candidates(const Eigen::Ref<const Polytope::Matrix>& A, const Eigen::Ref<const Vector>& b,
                                  Polytope::Ball& ball) {
  const auto m = A.rows();
  if (m > kMaxWitnessRows) return;
  auto consider = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    double slack = std::numeric_limits<double>::infinity();
    for (Eigen::Index k = 0; k < m && slack > ball.radius; ++k) {
      slack = std::min(slack, b[k] - (A(k, 0) * x + A(k, 1) * y));
    }
    if (slack > ball.radius) {
      ball.center[0] = x;
      ball.center[1] = y;
      ball.radius = slack;
    }
  };
  // The crossing of line `on` with line `with`, found along line `on`.
  auto crossing_along = [&](Eigen::Index on, Eigen::Index with) {
    const double dx = -A(on, 1), dy = A(on, 0);  // along line `on`
    const double rate = A(with, 0) * dx + A(with, 1) * dy;
    if (rate == 0.0) return;
    const double px = b[on] * A(on, 0), py = b[on] * A(on, 1);
    const double t = (b[with] - (A(with, 0) * px + A(with, 1) * py)) / rate;
    consider(px + t * dx, py + t * dy);
  };
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = i + 1; j < m; ++j) {
      crossing_along(i, j);
      crossing_along(j, i);
    }
  }
}

}  // namespace

Polytope::Ball Polytope::chebyshev_ball() const {
  Ball ball;
  chebyshev_ball(ball);
  return ball;
}

void Polytope::chebyshev_ball(Ball& ball) const {
  const int n = dim();
  if (is_whole_space()) {
    ball.center.setZero(n);
    ball.radius = std::numeric_limits<double>::infinity();
    return;
  }
  // A finite optimum is a convex combination Σλᵢbᵢ ≤ scale() (the dual), so
  // reaching the cap 2·scale() means the radius is unbounded.
  ChebyshevScratch& scratch = chebyshev_scratch();
  const double cap = 2.0 * scale();
  const LpSolution* sol = &chebyshev_lp(A(), b(), cap, scratch);
  VIABOT_ASSERT(sol->status == LpSolution::Status::kOptimal, "Chebyshev LP is bounded by its cap");
  if (sol->x[n] >= cap * (1.0 - 1e-9)) {
    // Unbounded radius: report a center with clearance one metre (it exists)
    // rather than one 2·scale() deep inside.
    sol = &chebyshev_lp(A(), b(), 1.0, scratch);
    ball.center = sol->x.head(n);
    ball.radius = std::numeric_limits<double>::infinity();
    return;
  }
  ball.center = sol->x.head(n);
  // The radius the center really has: its least slack (rows are unit), when
  // that is below the LP's own value. With almost parallel rows the LP can
  // end on a point whose slacks disagree with its r by far more than
  // rounding (found by fuzz_polytope: r = −1e-14 claimed, the center 2e-12
  // outside two rows), and emptiness is decided from this radius.
  // A·c into a buffer of the scratch, with the arithmetic of b − A·c
  // evaluated whole (which would allocate A·c).
  scratch.products.resize(static_cast<std::size_t>(num_facets()));
  Eigen::Map<Vector> products(scratch.products.data(), num_facets());
  products.noalias() = A() * ball.center;
  ball.radius = std::min(sol->x[n], (b() - products).minCoeff());
  if (n == 2 && ball_says_empty(ball, scale())) improve_by_vertex_candidates(A(), b(), ball);
}

bool Polytope::is_empty() const {
  if (is_whole_space()) return false;
  Ball& ball = chebyshev_scratch().ball;
  chebyshev_ball(ball);
  return ball_says_empty(ball, scale());
}

bool Polytope::is_empty(const Ball& own_ball) const {
  return !is_whole_space() && ball_says_empty(own_ball, scale());
}

bool Polytope::contains(const Polytope& other, double tol) const {
  if (dim() != other.dim())
    throw GeometryError("Polytope::contains: dimensions differ (" + std::to_string(dim()) + " and " +
                        std::to_string(other.dim()) + "); both sets must have the same");
  if (is_whole_space()) return true;
  const Ball ball = other.chebyshev_ball();
  if (ball_says_empty(ball, other.scale())) return true;  // other is empty
  if (other.is_whole_space()) return false;
  for (int i = 0; i < num_facets(); ++i) {
    const Vector c = A().row(i).transpose();
    const LpSolution sol = maximize_linear(other.A(), other.b(), c, ball.center);
    if (sol.status == LpSolution::Status::kUnbounded || sol.value > b()[i] + tol) return false;
  }
  return true;
}

Polytope Polytope::without_redundant() const {
  if (num_facets() == 0) return *this;
  const Ball ball = chebyshev_ball();
  // An empty set keeps its rows: there is no set for them to be redundant to.
  if (ball_says_empty(ball, scale())) return *this;
  const double tol = scaled_tolerance(scale());
  const int m = num_facets();
  std::vector<char> enabled(m, 1);
  // Row i is redundant if the other rows still kept already imply it:
  // max aᵢ·x over them is ≤ bᵢ (+tol). Removing rows one at a time against
  // the remaining ones keeps the set unchanged (one of two duplicates goes).
  for (int i = 0; i < m; ++i) {
    enabled[i] = 0;
    const Vector c = A().row(i).transpose();
    const LpSolution sol = maximize_linear(A(), b(), c, ball.center, enabled);
    const bool redundant = sol.status == LpSolution::Status::kOptimal && sol.value <= b()[i] + tol;
    if (!redundant) enabled[i] = 1;
  }
  int kept = 0;
  for (char e : enabled) kept += e;
  Matrix kept_rows(kept, dim());
  Vector kept_offsets(kept);
  for (int i = 0, k = 0; i < m; ++i) {
    if (!enabled[i]) continue;
    kept_rows.row(k) = A().row(i);
    kept_offsets[k++] = b()[i];
  }
  return Polytope(kept_rows, kept_offsets);
}

bool Polytope::is_bounded() const {
  // P is bounded iff its recession cone {d : A d ≤ 0} is {0}. Within the box
  // |d_k| ≤ 1 a nonzero cone reaches ‖d‖∞ = 1, so each LP max ±d_k gives 0
  // or 1.
  const int n = dim();
  const int m = num_facets();
  if (m <= n) return false;  // fewer than n + 1 half-spaces cannot bound Rⁿ
  // In the plane the normals' directions answer without the 4 LPs (a
  // formation slot's set is asked at every supervisor tick), except near a
  // gap of π.
  if (n == 2) {
    if (bounded_by_ordered_normals(A())) return true;
    if (const std::optional<bool> bounded = bounded_by_normal_gaps(A())) return *bounded;
  }
  LpMatrix M = LpMatrix::Zero(m + 2 * n, n);
  Vector rhs = Vector::Zero(m + 2 * n);
  M.topRows(m) = A();
  for (int k = 0; k < n; ++k) {
    M(m + 2 * k, k) = 1.0;
    M(m + 2 * k + 1, k) = -1.0;
    rhs[m + 2 * k] = 1.0;
    rhs[m + 2 * k + 1] = 1.0;
  }
  const Vector zero = Vector::Zero(n);
  for (int k = 0; k < n; ++k) {
    for (double sign : {1.0, -1.0}) {
      Vector c = Vector::Zero(n);
      c[k] = sign;
      if (maximize_linear(M, rhs, c, zero).value > 0.5) return false;
    }
  }
  return true;
}

}  // namespace viabot
