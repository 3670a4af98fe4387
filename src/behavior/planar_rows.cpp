#include "viabot/behavior/planar_rows.hpp"

#include "viabot/core/error.hpp"

namespace viabot {

PlanarRows::PlanarRows(const Polytope& p) : size_(p.num_facets()) {
  VIABOT_ASSERT(p.dim() == 2, "planar rows come from a planar polytope");
  if (size_ == 0) return;  // the whole plane: no rows, least_slack() is +∞
  const std::size_t padded = (static_cast<std::size_t>(size_) + kLanes - 1) / kLanes * kLanes;
  a0_.resize(padded);
  a1_.resize(padded);
  b_.resize(padded);
  for (std::size_t i = 0; i < padded; ++i) {
    const Eigen::Index row = static_cast<Eigen::Index>(std::min(i, static_cast<std::size_t>(size_) - 1));
    a0_[i] = p.A()(row, 0);
    a1_[i] = p.A()(row, 1);
    b_[i] = p.b()[row];
  }
}

}  // namespace viabot
