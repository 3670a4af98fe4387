#include "viabot/sim/path_clearance.hpp"

#include <algorithm>
#include <cmath>

namespace viabot {

double min_distance_along_arc(const StateVector& q, const InputVector& u, double dt, const RobotModel& model,
                              const Vector2& point, double refine_within) {
  constexpr int kBrackets = 8;
  auto distance_at = [&](double s) { return (RobotModel::position(model.advance(q, u, s)) - point).norm(); };
  double best = (RobotModel::position(q) - point).norm();
  int best_k = 0;
  for (int k = 1; k <= kBrackets; ++k) {
    const double d = distance_at(dt * k / kBrackets);
    if (d < best) {
      best = d;
      best_k = k;
    }
  }
  if (best > refine_within) return best;
  double lo = dt * std::max(0, best_k - 1) / kBrackets;
  double hi = dt * std::min(kBrackets, best_k + 1) / kBrackets;
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = hi - ratio * (hi - lo), b = lo + ratio * (hi - lo);
  double fa = distance_at(a), fb = distance_at(b);
  while (hi - lo > 1e-12 * dt) {
    if (fa <= fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - ratio * (hi - lo);
      fa = distance_at(a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + ratio * (hi - lo);
      fb = distance_at(b);
    }
  }
  return std::min({best, fa, fb});
}

}  // namespace viabot
