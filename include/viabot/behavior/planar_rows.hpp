#pragma once
// The facets aᵢ·x ≤ bᵢ of a planar polytope, stored by column (a₀, a₁, b)
// for the automaton's per-step scans. The slack of every facet,
//     sᵢ(x) = bᵢ − (aᵢ₀·x₀ + aᵢ₁·x₁),
// is then one vectorized pass, and the largest violation is −min sᵢ exactly
// (IEEE subtraction is sign-symmetric: fl(c − b) = −fl(b − c)), so the
// guards and the facet gathering read the same numbers.
#include <Eigen/Core>
#include <limits>

#include "viabot/core/numeric.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot {

class PlanarRows {
 public:
  PlanarRows() = default;
  /// The rows of a planar polytope (dim() == 2), in its own order.
  explicit PlanarRows(const Polytope& p);

  int size() const { return static_cast<int>(b_.size()); }
  double a0(int i) const { return a0_[i]; }
  double a1(int i) const { return a1_[i]; }
  double b(int i) const { return b_[i]; }
  /// sᵢ(x), with the same expression as least_slack().
  double slack(int i, const Vector2& x) const { return b_[i] - (a0_[i] * x.x() + a1_[i] * x.y()); }

  /// minᵢ sᵢ(x): the slack of the nearest facet; +∞ without rows.
  double least_slack(const Vector2& x) const {
    if (b_.size() == 0) return std::numeric_limits<double>::infinity();
    return (b_ - (a0_ * x.x() + a1_ * x.y())).minCoeff();
  }
  /// maxᵢ aᵢ·x − bᵢ, the largest violation; −∞ without rows.
  double violation(const Vector2& x) const { return -least_slack(x); }

  void swap(PlanarRows& other) noexcept {
    a0_.swap(other.a0_);
    a1_.swap(other.a1_);
    b_.swap(other.b_);
  }

 private:
  Eigen::ArrayXd a0_, a1_, b_;
};

}  // namespace viabot
