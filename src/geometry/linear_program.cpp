#include "viabot/geometry/linear_program.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "active_basis.hpp"
#include "viabot/core/error.hpp"

namespace viabot {
namespace {

// A component of c (or of a direction) below this fraction of its norm is
// rounding noise: c lies in the span of the working set.
constexpr double kNullspaceTol = 1e-11;
// A row blocks a direction d only if aᵢ·d exceeds this fraction of ‖d‖; rows
// nearly parallel to d would otherwise join the working set with a
// near-singular basis.
constexpr double kBlockTol = 1e-12;

}  // namespace

struct LpWorkspace::Buffers {
  std::vector<double> unit_rows;     // U, m×n row-major: the enabled rows over their norms
  std::vector<double> unit_offsets;  // ub
  std::vector<double> norms;
  std::vector<char> on, in_working;
  std::vector<int> working;
  // The dynamic-size solver's basis (rebuilt when n changes) and vectors.
  std::optional<detail::ActiveBasis<Eigen::Dynamic>> basis;
  Vector w, d;
};

LpWorkspace::LpWorkspace() : buffers_(std::make_unique<Buffers>()) {}
LpWorkspace::~LpWorkspace() = default;
LpWorkspace::LpWorkspace(LpWorkspace&&) noexcept = default;
LpWorkspace& LpWorkspace::operator=(LpWorkspace&&) noexcept = default;

LpSolution maximize_linear(const Eigen::Ref<const LpMatrix>& A, const Eigen::Ref<const Vector>& b, const Vector& c,
                           const Vector& x0, const std::vector<char>& enabled) {
  LpWorkspace workspace;
  LpSolution out;
  maximize_linear(A, b, c, x0, enabled, workspace, out);
  return out;
}

namespace {

// Σ_k u[k]·v[k] in index order: the same association for every N, so that
// the fixed-size and the dynamic solvers give the same bits.
template <int N>
double dot(const double* u, const double* v, int n) {
  const int size = N == Eigen::Dynamic ? n : N;
  double s = 0.0;
  for (int k = 0; k < size; ++k) s += u[k] * v[k];
  return s;
}

// The active-set method for N variables, with x, w, d and the basis given
// (a fixed N: on the caller's stack; Eigen::Dynamic: in the workspace and
// the solution). Rows are read through raw pointers into the unit-row
// buffer, and every sum runs in index order.
template <int N>
void solve(const Eigen::Ref<const LpMatrix>& A, const Eigen::Ref<const Vector>& b, const Vector& c, const Vector& x0,
           const std::vector<char>& enabled, LpWorkspace::Buffers& ws, LpSolution& out,
           typename detail::ActiveBasis<N>::Vec& x, typename detail::ActiveBasis<N>::Vec& w,
           typename detail::ActiveBasis<N>::Vec& d, detail::ActiveBasis<N>& basis) {
  const int m = static_cast<int>(A.rows());
  const int n = static_cast<int>(A.cols());
  const auto rows = static_cast<std::size_t>(m);

  // Work with unit rows so that slacks are distances and tolerances absolute.
  ws.unit_rows.resize(rows * static_cast<std::size_t>(n));
  ws.unit_offsets.resize(rows);
  ws.norms.resize(rows);
  ws.on.assign(rows, 1);
  double* const U = ws.unit_rows.data();
  auto unit_row = [&](int i) { return U + std::ptrdiff_t{i} * n; };
  std::vector<char>& on = ws.on;
  for (int i = 0; i < m; ++i) {
    on[i] = enabled.empty() ? 1 : enabled[i];
    double squares = 0.0;
    for (int k = 0; k < n; ++k) squares += A(i, k) * A(i, k);
    const double norm = std::sqrt(squares);
    ws.norms[i] = norm;
    if (!on[i]) continue;
    VIABOT_ASSERT(norm > 0.0, "LP row with a zero normal");
    for (int k = 0; k < n; ++k) unit_row(i)[k] = A(i, k) / norm;
    ws.unit_offsets[i] = b[i] / norm;
  }

  out.status = LpSolution::Status::kOptimal;
  out.value = 0.0;
  out.working.clear();
  out.multipliers.clear();
  out.iterations = 0;
  for (int k = 0; k < n; ++k) x[k] = x0[k];
  const double cnorm = std::sqrt(dot<N>(c.data(), c.data(), n));
  if (cnorm == 0.0) return;

  std::vector<int>& working = ws.working;
  working.clear();
  ws.in_working.assign(rows, 0);
  std::vector<char>& in_working = ws.in_working;
  const int max_iterations = 100 + 20 * (m + n);
  for (int iter = 0;; ++iter) {
    VIABOT_ASSERT(iter < max_iterations, "LP active-set method did not terminate (cycling)");
    out.iterations = iter + 1;
    basis.factorize(static_cast<int>(working.size()), [&](int k) { return unit_row(working[k]); });
    basis.decompose(c.data(), w, d);
    const double dnorm = std::sqrt(dot<N>(d.data(), d.data(), n));
    if (dnorm > kNullspaceTol * cnorm) {
      // Ascend along the projected objective until a row blocks.
      int blocking = -1;
      double t_best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < m; ++i) {
        if (!on[i] || in_working[i]) continue;
        const double ad = dot<N>(unit_row(i), d.data(), n);
        if (ad <= kBlockTol * dnorm) continue;
        const double slack = std::max(0.0, ws.unit_offsets[i] - dot<N>(unit_row(i), x.data(), n));
        const double t = slack / ad;
        if (t < t_best) {
          t_best = t;
          blocking = i;
        }
      }
      if (blocking < 0) {
        out.status = LpSolution::Status::kUnbounded;
        out.value = std::numeric_limits<double>::infinity();
        out.ray = d;
        out.working = working;
        return;
      }
      for (int k = 0; k < n; ++k) x[k] += t_best * d[k];
      working.push_back(blocking);
      in_working[blocking] = 1;
      continue;
    }
    // c lies in the span of the working set: check the multipliers' signs.
    basis.solve_r(w);
    int leave = -1;
    for (int k = 0; k < static_cast<int>(working.size()); ++k) {
      if (w[k] < -kNullspaceTol * cnorm && (leave < 0 || working[k] < working[leave])) leave = k;
    }
    if (leave < 0) {
      out.status = LpSolution::Status::kOptimal;
      out.value = dot<N>(c.data(), x.data(), n);
      out.working = working;
      for (int k = 0; k < static_cast<int>(working.size()); ++k)
        out.multipliers.push_back(std::max(0.0, w[k]) / ws.norms[working[k]]);
      return;
    }
    in_working[working[leave]] = 0;
    working.erase(working.begin() + leave);
  }
}

template <int N>
void solve_fixed(const Eigen::Ref<const LpMatrix>& A, const Eigen::Ref<const Vector>& b, const Vector& c,
                 const Vector& x0, const std::vector<char>& enabled, LpWorkspace::Buffers& ws, LpSolution& out) {
  typename detail::ActiveBasis<N>::Vec x, w, d;
  detail::ActiveBasis<N> basis(N);
  solve<N>(A, b, c, x0, enabled, ws, out, x, w, d, basis);
  out.x = x;
}

}  // namespace

void maximize_linear(const Eigen::Ref<const LpMatrix>& A, const Eigen::Ref<const Vector>& b, const Vector& c,
                     const Vector& x0, const std::vector<char>& enabled, LpWorkspace& workspace, LpSolution& out) {
  const int m = static_cast<int>(A.rows());
  const int n = static_cast<int>(A.cols());
  VIABOT_ASSERT(b.size() == m && c.size() == n && x0.size() == n, "LP sizes disagree");
  VIABOT_ASSERT(enabled.empty() || static_cast<int>(enabled.size()) == m, "LP mask size");
  LpWorkspace::Buffers& ws = *workspace.buffers_;
  // The geometry layer's LPs have two variables (containment, redundancy
  // and boundedness in the plane) or three (the planar Chebyshev ball, asked
  // at every update of a moving set): those run with fixed sizes.
  switch (n) {
    case 2:
      return solve_fixed<2>(A, b, c, x0, enabled, ws, out);
    case 3:
      return solve_fixed<3>(A, b, c, x0, enabled, ws, out);
    default: {
      out.x.resize(n);
      ws.w.resize(n);
      ws.d.resize(n);
      if (!ws.basis || ws.basis->dim() != n) ws.basis.emplace(n);
      return solve<Eigen::Dynamic>(A, b, c, x0, enabled, ws, out, out.x, ws.w, ws.d, *ws.basis);
    }
  }
}

}  // namespace viabot
