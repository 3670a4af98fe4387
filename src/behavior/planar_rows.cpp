#include "viabot/behavior/planar_rows.hpp"

#include "viabot/core/error.hpp"

namespace viabot {

void PlanarRows::assign(const Polytope& p) {
  VIABOT_ASSERT(p.dim() == 2, "planar rows come from a planar polytope");
  size_ = p.num_facets();
  padded_ = static_cast<std::uint32_t>((static_cast<std::size_t>(size_) + kLanes - 1) / kLanes * kLanes);
  columns_.resize(3 * std::size_t{padded_});  // keeps its capacity when it shrinks
  if (size_ == 0) return;  // the whole plane: no rows, least_slack() is +∞
  const Polytope::RowsView A = p.A();
  const Polytope::OffsetsView b = p.b();
  for (std::size_t i = 0; i < padded_; ++i) {
    const Eigen::Index row = static_cast<Eigen::Index>(std::min(i, static_cast<std::size_t>(size_) - 1));
    columns_[i] = A(row, 0);
    columns_[padded_ + i] = A(row, 1);
    columns_[2 * padded_ + i] = b[row];
  }
}

}  // namespace viabot
