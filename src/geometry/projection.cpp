// Exact Euclidean projection onto {x : A x ≤ b} by the dual active-set method
// of Goldfarb and Idnani (1983) with Hessian H = I (the algorithm is stated in
// polytope.hpp at project()).
#include <cmath>
#include <limits>

#include "active_basis.hpp"
#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot {
namespace {

// ‖z‖ below this (rows are unit vectors) means n_p lies in the span of the
// active normals: exactly dependent normals leave a residual of ~1e-16.
constexpr double kDependent = 64.0 * kEps;
// r_j above this counts as positive in the step-length test; below it is
// rounding noise of an exact zero.
constexpr double kPositiveR = 1e-13;

template <int N>
struct DualState {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Idx = Eigen::Matrix<int, N, 1>;
  explicit DualState(int n) : x(n), u(n), active(n) {}
  Vec x;       // the current primal point
  Vec u;       // multipliers of the active rows (first q entries)
  Idx active;  // indices of the active rows, linearly independent
  int q = 0;
};

// Solves min ½‖x − y‖² s.t. A x ≤ b. On return (true) the state satisfies, to
// rounding: x − y + Σ u_c a_{active[c]} = 0, u ≥ 0, a_{active}·x = b_active,
// max_i (aᵢ·x − bᵢ) ≤ accept = scaled_tolerance(max(scale, ‖x‖∞)). Returns
// false when the constraints are inconsistent by more than `accept` (the set
// is empty), and when the method has not finished after max_steps rounds:
// with almost opposite active facets (multipliers ~1e6) it can trade two
// rows in and out while the dual objective creeps up by rounding-level
// amounts (found by fuzz_polytope), and when the final x, checked against
// every row, breaks the bound on max_i above (ill-conditioned active rows).
// The caller tells emptiness from the others with the emptiness LP
// (solve_or_fall_back).
//
// A row is added only if violated by more than tau = accept/4, so that
// rounding-level violations at a degenerate vertex cannot make it cycle.
// Both scale with ‖x‖∞ too: aᵢ·x carries rounding of order ε‖x‖ even when
// every bᵢ is small (an unbounded set far from the origin).
template <int N>
bool solve_projection(const Eigen::Ref<const Polytope::Matrix>& A, const Eigen::Ref<const Vector>& b, const double* y, double scale,
                      DualState<N>& s) {
  using Vec = typename DualState<N>::Vec;
  // A compile-time constant for fixed N, so that the loops below unroll.
  const int n = N == Eigen::Dynamic ? static_cast<int>(A.cols()) : N;
  const int m = static_cast<int>(A.rows());
  const double* a = A.data();
  auto row = [&](int i) { return a + static_cast<std::ptrdiff_t>(i) * n; };
  auto dot = [&](const double* r, const Vec& v) {
    double acc = 0.0;
    for (int k = 0; k < n; ++k) acc += r[k] * v[k];
    return acc;
  };
  detail::ActiveBasis<N> basis(n);
  auto refactor = [&] { basis.factorize(s.q, [&](int c) { return row(s.active[c]); }); };
  Vec w(n), z(n), r(n);
  for (int k = 0; k < n; ++k) s.x[k] = y[k];
  s.q = 0;

  // Snap x onto the affine set of the active rows: x += Q R⁻ᵀ(b_A − N_Aᵀx).
  // The residual is evaluated at x, not at the (possibly far) y, so the
  // active rows hold to the rounding of |x|.
  auto snap = [&] {
    for (int c = 0; c < s.q; ++c) w[c] = b[s.active[c]] - dot(row(s.active[c]), s.x);
    basis.solve_rt(w);
    basis.apply_q(w, z);
    for (int k = 0; k < n; ++k) s.x[k] += z[k];
  };

  const int max_steps = 100 + 20 * (m + n);
  int steps = 0;
  double floor = 0.0;  // raised past rounding-level dependent rows (below)
  for (;;) {
    double xmag = scale;
    for (int k = 0; k < n; ++k) xmag = std::max(xmag, std::abs(s.x[k]));
    const double accept = scaled_tolerance(xmag);
    const double tau = std::max(0.25 * accept, floor);
    // The most violated inactive row (the lowest index on ties).
    int p = -1;
    double worst = tau;
    for (int i = 0; i < m; ++i) {
      const double v = dot(row(i), s.x) - b[i];
      if (v <= worst) continue;
      bool is_active = false;
      for (int c = 0; c < s.q; ++c) is_active = is_active || s.active[c] == i;
      if (!is_active) {
        worst = v;
        p = i;
      }
    }
    if (p < 0) break;

    double u_p = 0.0;  // multiplier of p while it is being added
    for (;;) {
      if (++steps >= max_steps) return false;
      // z: the primal step direction (n_p projected off the active normals);
      // r: how the active multipliers must change as u_p grows.
      basis.decompose(row(p), w, z);
      for (int c = 0; c < s.q; ++c) r[c] = w[c];
      basis.solve_r(r);
      double znorm2 = 0.0;
      for (int k = 0; k < n; ++k) znorm2 += z[k] * z[k];
      const bool independent = std::sqrt(znorm2) > kDependent;

      double t_dual = std::numeric_limits<double>::infinity();  // partial step
      int drop = -1;
      for (int c = 0; c < s.q; ++c) {
        if (r[c] > kPositiveR) {
          const double t = s.u[c] / r[c];
          if (t < t_dual) {
            t_dual = t;
            drop = c;
          }
        }
      }
      const double viol = dot(row(p), s.x) - b[p];
      const double t_full =
          independent ? viol / dot(row(p), z) : std::numeric_limits<double>::infinity();

      if (!independent && drop < 0) {
        // n_p = N r. Before concluding r ≤ 0 (the rows are inconsistent),
        // admit any positive r_c, however small: the threshold kPositiveR
        // guards the ordinary step against noise, but a genuine tiny rate
        // (an active row almost orthogonal to a pair of almost opposite
        // ones: a sliver, found by fuzz_automaton_step) would otherwise make
        // a non-empty set look empty. Dropping it is a legal dual step.
        for (int c = 0; c < s.q; ++c) {
          if (r[c] > 0.0) {
            const double t = s.u[c] / r[c];
            if (drop < 0 || t < t_dual) {
              t_dual = t;
              drop = c;
            }
          }
        }
      }
      if (!independent && drop < 0) {
        // n_p = N r with r ≤ 0: a nonpositive combination of the active
        // normals, so the rows are inconsistent unless the gap is rounding.
        if (viol <= accept) {
          floor = std::max(floor, viol);
          break;
        }
        return false;
      }
      // A step of infinite length is rounding, not geometry: u_c / r_c
      // overflows for a rate r_c of 1e-287 (a pair of active rows 1e-12 rad
      // from opposite, and a row in their span; found by fuzz_polytope), and
      // then t_full = t_dual = ∞ would admit a dependent row as a full step,
      // one more active row than dimensions. Such a solve has failed; the
      // caller's fallback answers it.
      if (!(std::min(t_full, t_dual) < std::numeric_limits<double>::infinity())) return false;
      if (t_full <= t_dual) {
        for (int k = 0; k < n; ++k) s.x[k] -= t_full * z[k];
        for (int c = 0; c < s.q; ++c) s.u[c] = std::max(0.0, s.u[c] - t_full * r[c]);
        s.active[s.q] = p;
        s.u[s.q] = u_p + t_full;
        ++s.q;
        refactor();
        snap();
        break;
      }
      if (independent)
        for (int k = 0; k < n; ++k) s.x[k] -= t_dual * z[k];
      for (int c = 0; c < s.q; ++c) s.u[c] = std::max(0.0, s.u[c] - t_dual * r[c]);
      u_p += t_dual;
      for (int c = drop; c + 1 < s.q; ++c) {
        s.active[c] = s.active[c + 1];
        s.u[c] = s.u[c + 1];
      }
      --s.q;
      refactor();
    }
  }

  // One more snap, with the residual evaluated at the final x: the active
  // rows were last snapped when x was possibly much farther out (y far from
  // P), and a partial step moves x without a snap, so their residual can
  // still carry rounding of that larger |x| (found by fuzz_polytope). Kept
  // only if it lowers the largest violation over all rows: with almost
  // parallel active normals R is nearly singular, and the snap can move x
  // far along the direction they leave ill-determined (found too).
  auto worst_violation = [&] {
    double worst = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < m; ++i) worst = std::max(worst, dot(row(i), s.x) - b[i]);
    return worst;
  };
  double violation = worst_violation();
  if (s.q > 0) {
    const Vec before = s.x;
    snap();
    const double after = worst_violation();
    if (after < violation) {
      violation = after;
    } else {
      s.x = before;
    }
  }
  // The promise above, checked over every row, the active ones included: a
  // pair of almost opposite active rows (a zero-width slab) leaves R so
  // ill-conditioned that a snap cannot make both hold, and a partial step
  // may have moved x 1e12 m out and back (found by fuzz_polytope: a result
  // 4e-12 outside an active row). Such a solve has failed; the caller's
  // fallback answers it.
  double xmag = scale;
  for (int k = 0; k < n; ++k) xmag = std::max(xmag, std::abs(s.x[k]));
  if (!(violation <= scaled_tolerance(xmag))) return false;

  // Multipliers of the final point, recomputed from y − x = N u.
  for (int k = 0; k < n; ++k) r[k] = y[k] - s.x[k];
  basis.decompose(r.data(), w, z);
  basis.solve_r(w);
  for (int c = 0; c < s.q; ++c) s.u[c] = std::max(0.0, w[c]);
  return true;
}

[[noreturn]] void throw_empty(const Polytope& P) {
  throw GeometryError("Polytope::project: the set " + P.to_string() +
                      " is empty; there is no point to project onto");
}

// A point with a NaN or an infinity has no projection: refused, rather than
// answered with a point the active-set method made of it.
[[noreturn]] void throw_not_finite(const char* who, const double* y, Eigen::Index size) {
  throw GeometryError(std::string(who) + ": the point " + format_point(y, size) +
                      " must be finite (no NaN or infinity)");
}

void check_point(const Polytope& P, const Eigen::Ref<const Vector>& y, const char* who) {
  if (y.size() != P.dim())
    throw GeometryError(std::string(who) + ": point has dimension " + std::to_string(y.size()) +
                        ", the set has dimension " + std::to_string(P.dim()));
  if (!y.allFinite()) throw_not_finite(who, y.data(), y.size());
}

// solve_projection, with a fallback for the sets where the active-set
// method and the emptiness LP disagree. Facets within ~1e-13 rad of parallel
// (a sliver, or a zero-width strip bounded by almost opposite facets) make
// its dependence and sign tests meet rounding, and it can stop on a
// "contradiction" that the LP (is_empty()) does not see (found by
// fuzz_automaton_step) or run out of rounds. Then the rows are relaxed by
// the LP's own emptiness tolerance (1×, then 4×), which gives the sliver a
// width the method resolves; the result violates P by at most that much
// more. The last resort is the LP's Chebyshev center: a point of P within
// its tolerance, not the nearest one. Throws only when the LP finds P empty
// too. Only this fallback allocates.
template <int N>
void solve_or_fall_back(const Polytope& P, const double* y, DualState<N>& s) {
  if (solve_projection<N>(P.A(), P.b(), y, P.scale(), s)) return;
  if (P.is_empty()) throw_empty(P);
  const double relax = scaled_tolerance(P.scale());
  for (double k : {1.0, 4.0}) {
    const Vector relaxed = P.b().array() + k * relax;
    if (solve_projection<N>(P.A(), relaxed, y, P.scale(), s)) return;
  }
  const Vector center = P.chebyshev_ball().center;
  for (int k = 0; k < P.dim(); ++k) s.x[k] = center[k];
  s.q = 0;
}

}  // namespace

Vector2 Polytope::project_2d(const Vector2& y) const {
  VIABOT_ASSERT(dim() == 2, "project_2d on a set that is not planar");
  const double violation = max_violation(y);
  if (violation <= 0.0) return y;
  // NaN exactly when y is not finite (max_violation()); the rows are.
  if (std::isnan(violation)) [[unlikely]]
    throw_not_finite("Polytope::project_2d", y.data(), 2);
  DualState<2> s(2);
  solve_or_fall_back<2>(*this, y.data(), s);
  return s.x;
}

Vector Polytope::project(const Eigen::Ref<const Vector>& y) const {
  check_point(*this, y, "Polytope::project");
  if (dim() == 2) return project_2d(Vector2(y[0], y[1]));
  if (max_violation(y) <= 0.0) return y;
  DualState<Eigen::Dynamic> s(dim());
  const Vector yc = y;
  solve_or_fall_back<Eigen::Dynamic>(*this, yc.data(), s);
  return s.x;
}

Polytope::Projection Polytope::project_with_multipliers(const Eigen::Ref<const Vector>& y) const {
  check_point(*this, y, "Polytope::project_with_multipliers");
  DualState<Eigen::Dynamic> s(dim());
  const Vector yc = y;
  solve_or_fall_back<Eigen::Dynamic>(*this, yc.data(), s);
  Projection out;
  out.point = s.x;
  for (int c = 0; c < s.q; ++c) {
    out.active.push_back(s.active[c]);
    out.multipliers.push_back(s.u[c]);
  }
  return out;
}

double Polytope::distance(const Eigen::Ref<const Vector>& y) const {
  check_point(*this, y, "Polytope::distance");
  if (dim() == 2) {
    const Vector2 p(y[0], y[1]);
    return (project_2d(p) - p).norm();
  }
  return (project(y) - y).norm();
}

}  // namespace viabot
