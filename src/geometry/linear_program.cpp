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
  std::optional<detail::ActiveBasis<Eigen::Dynamic>> basis;  // for n variables, rebuilt when n changes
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

void maximize_linear(const Eigen::Ref<const LpMatrix>& A, const Eigen::Ref<const Vector>& b, const Vector& c,
                     const Vector& x0, const std::vector<char>& enabled, LpWorkspace& workspace, LpSolution& out) {
  const int m = static_cast<int>(A.rows());
  const int n = static_cast<int>(A.cols());
  VIABOT_ASSERT(b.size() == m && c.size() == n && x0.size() == n, "LP sizes disagree");
  VIABOT_ASSERT(enabled.empty() || static_cast<int>(enabled.size()) == m, "LP mask size");
  LpWorkspace::Buffers& ws = *workspace.buffers_;
  const auto rows = static_cast<std::size_t>(m);

  // Work with unit rows so that slacks are distances and tolerances absolute.
  ws.unit_rows.resize(rows * static_cast<std::size_t>(n));
  ws.unit_offsets.resize(rows);
  ws.norms.resize(rows);
  ws.on.assign(rows, 1);
  Eigen::Map<LpMatrix> U(ws.unit_rows.data(), m, n);
  Eigen::Map<Vector> ub(ws.unit_offsets.data(), m);
  Eigen::Map<Vector> norms(ws.norms.data(), m);
  std::vector<char>& on = ws.on;
  for (int i = 0; i < m; ++i) {
    on[i] = enabled.empty() ? 1 : enabled[i];
    norms[i] = A.row(i).norm();
    if (!on[i]) continue;
    VIABOT_ASSERT(norms[i] > 0.0, "LP row with a zero normal");
    U.row(i) = A.row(i) / norms[i];
    ub[i] = b[i] / norms[i];
  }

  out.status = LpSolution::Status::kOptimal;
  out.x = x0;
  out.value = 0.0;
  out.working.clear();
  out.multipliers.clear();
  out.iterations = 0;
  Vector& x = out.x;
  const double cnorm = c.norm();
  if (cnorm == 0.0) return;

  if (!ws.basis || ws.basis->dim() != n) ws.basis.emplace(n);
  detail::ActiveBasis<Eigen::Dynamic>& basis = *ws.basis;
  std::vector<int>& working = ws.working;
  working.clear();
  ws.in_working.assign(rows, 0);
  std::vector<char>& in_working = ws.in_working;
  Vector& w = ws.w;
  Vector& d = ws.d;
  w.resize(n);
  d.resize(n);
  const int max_iterations = 100 + 20 * (m + n);
  for (int iter = 0;; ++iter) {
    VIABOT_ASSERT(iter < max_iterations, "LP active-set method did not terminate (cycling)");
    out.iterations = iter + 1;
    basis.factorize(static_cast<int>(working.size()),
                    [&](int k) { return U.row(working[k]).data(); });
    basis.decompose(c.data(), w, d);
    const double dnorm = d.norm();
    if (dnorm > kNullspaceTol * cnorm) {
      // Ascend along the projected objective until a row blocks.
      int blocking = -1;
      double t_best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < m; ++i) {
        if (!on[i] || in_working[i]) continue;
        const double ad = U.row(i).dot(d);
        if (ad <= kBlockTol * dnorm) continue;
        const double slack = std::max(0.0, ub[i] - U.row(i).dot(x));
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
      x += t_best * d;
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
      out.value = c.dot(x);
      out.working = working;
      for (int k = 0; k < static_cast<int>(working.size()); ++k)
        out.multipliers.push_back(std::max(0.0, w[k]) / norms[working[k]]);
      return;
    }
    in_working[working[leave]] = 0;
    working.erase(working.begin() + leave);
  }
}

}  // namespace viabot
