#pragma once
// A small dense linear-program solver for the low-dimensional LPs of the
// geometry layer (emptiness, Chebyshev ball, redundancy, containment,
// boundedness):
//
//     maximize cᵀx  subject to  aᵢ·x ≤ bᵢ  for every enabled row i,  x ∈ Rⁿ free,
//
// started from a given feasible point x0. Every LP the geometry layer needs
// has an obvious feasible point (the Chebyshev LP is feasible at x = 0 with a
// small enough radius; the others start from a Chebyshev center), so no
// phase 1 is needed.
//
// Method: the primal active-set (inequality-form simplex) method. A working
// set W of linearly independent active rows is kept. While c has a component
// d in the null space of W's normals, x moves along d until the first row
// blocks (ratio test) and that row joins W; no blocking row means the LP is
// unbounded. Otherwise c = Σ_W λⱼaⱼ; if every λⱼ ≥ 0 the point is optimal
// (the multipliers certify it), else the row of W with the smallest index
// and λⱼ < 0 leaves W. Ties in the ratio test go to the smallest row index.
// At a vertex (|W| = n) this is the simplex method with Bland's rule, so it
// terminates; an iteration cap guards against rounding-induced cycling
// (VIABOT_ASSERT: exceeding it is a bug).
//
// Cost per iteration O(m·n + n³); n is small (≤ ~8), m up to a few hundred.
// LPs of two and three variables (the plane's containment and boundedness
// questions, the planar Chebyshev ball) run with fixed-size vectors and
// basis; every sum runs in index order in both, so the size a problem is
// solved with does not change its bits.
//
// Allocation: the overload that returns its LpSolution allocates its buffers
// at every call. The one that takes an LpWorkspace and an LpSolution to fill
// keeps both's buffers: once they have served an LP of as many rows and the
// same number of variables, a call allocates nothing (the per-step path:
// the automaton's Chebyshev centres, polytope_queries.cpp). Both run the same
// arithmetic, so they give the same bits.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "viabot/core/numeric.hpp"

namespace viabot {

struct LpSolution {
  enum class Status { kOptimal, kUnbounded };
  Status status = Status::kOptimal;
  /// The optimal point; for kUnbounded the last point reached.
  Vector x;
  /// cᵀx (for kUnbounded, +∞).
  double value = 0.0;
  /// For kUnbounded: a direction d with cᵀd > 0 and aᵢ·d ≤ 0 for every
  /// enabled row. Otherwise empty, or (a reused solution) left as it was.
  Vector ray;
  /// The working set at the end and its multipliers: c = Σ λⱼ a_{working[j]}.
  std::vector<int> working;
  std::vector<double> multipliers;
  int iterations = 0;
};

/// maximize cᵀx s.t. A x ≤ b over the rows with enabled[i] != 0 (all rows if
/// `enabled` is empty). x0 must satisfy the enabled rows up to rounding (a
/// row violated at x0 is treated as active there). Rows need not be
/// normalized; all tolerances are relative to the row norms and ‖c‖.
using LpMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
LpSolution maximize_linear(const Eigen::Ref<const LpMatrix>& A, const Eigen::Ref<const Vector>& b, const Vector& c, const Vector& x0,
                           const std::vector<char>& enabled = {});

/// The solver's scratch (unit rows, masks, the working set's basis), kept
/// from one call to the next. Its contents never reach a result: every
/// entry a call reads, that call wrote. One workspace serves one thread at a
/// time.
class LpWorkspace {
 public:
  LpWorkspace();
  ~LpWorkspace();
  LpWorkspace(LpWorkspace&&) noexcept;
  LpWorkspace& operator=(LpWorkspace&&) noexcept;

  struct Buffers;  // linear_program.cpp

 private:
  friend void maximize_linear(const Eigen::Ref<const LpMatrix>& A, const Eigen::Ref<const Vector>& b,
                              const Vector& c, const Vector& x0, const std::vector<char>& enabled,
                              LpWorkspace& workspace, LpSolution& out);
  std::unique_ptr<Buffers> buffers_;
};

/// The same LP, written into `out` (every field set, but `ray` only for
/// kUnbounded), with `workspace`'s buffers: see "Allocation" above.
void maximize_linear(const Eigen::Ref<const LpMatrix>& A, const Eigen::Ref<const Vector>& b, const Vector& c,
                     const Vector& x0, const std::vector<char>& enabled, LpWorkspace& workspace, LpSolution& out);

}  // namespace viabot
