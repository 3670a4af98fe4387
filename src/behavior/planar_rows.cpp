#include "viabot/behavior/planar_rows.hpp"

#include <algorithm>
#include <new>

#include "viabot/core/error.hpp"

namespace viabot {

PlanarRows::Header* PlanarRows::allocate(std::uint32_t capacity) {
  void* memory = ::operator new(sizeof(Header) + 3 * std::size_t{capacity} * sizeof(double));
  return new (memory) Header{0, 0, capacity, 0};
}

void PlanarRows::release() noexcept {
  if (block_ != no_rows()) ::operator delete(block_);
  block_ = no_rows();
}

PlanarRows::PlanarRows(const PlanarRows& other) { *this = other; }

PlanarRows& PlanarRows::operator=(const PlanarRows& other) {
  if (this == &other) return *this;
  const std::uint32_t padded = other.block_->padded;
  if (padded > block_->capacity) {
    Header* grown = allocate(padded);
    release();
    block_ = grown;
  }
  if (block_ == no_rows()) return *this;  // nothing to hold, and the shared block is never written
  block_->padded = padded;
  block_->size = other.block_->size;
  std::copy_n(other.columns(), 3 * std::size_t{padded}, columns());
  return *this;
}

void PlanarRows::assign(const Polytope& p) {
  VIABOT_ASSERT(p.dim() == 2, "planar rows come from a planar polytope");
  const int size = p.num_facets();
  const auto padded = static_cast<std::uint32_t>((static_cast<std::size_t>(size) + kLanes - 1) / kLanes * kLanes);
  // Grown as a vector that resizes grows (to the larger of the need and
  // twice the rows held), and kept when the rows shrink.
  if (padded > block_->capacity) {
    Header* grown = allocate(std::max(padded, 2 * block_->padded));
    release();
    block_ = grown;
  }
  if (block_ == no_rows()) return;  // the whole plane, never held rows: least_slack() is +∞
  block_->padded = padded;
  block_->size = size;
  if (size == 0) return;  // the whole plane: no rows, least_slack() is +∞
  const Polytope::RowsView A = p.A();
  const Polytope::OffsetsView b = p.b();
  double* a0 = columns();
  double* a1 = a0 + padded;
  double* bs = a1 + padded;
  for (std::size_t i = 0; i < padded; ++i) {
    const Eigen::Index row = static_cast<Eigen::Index>(std::min(i, static_cast<std::size_t>(size) - 1));
    a0[i] = A(row, 0);
    a1[i] = A(row, 1);
    bs[i] = b[row];
  }
}

}  // namespace viabot
