#include "viabot/sim/neighbor_grid.hpp"

#include <bit>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"

namespace viabot {

NeighborGrid::NeighborGrid(double cell) { set_cell_size(cell); }

void NeighborGrid::set_cell_size(double cell) {
  if (!(cell > 0) || !std::isfinite(cell)) {
    throw InputError("neighbor grid: cell size must be a finite number > 0 m (got " + format_value(cell) + ")");
  }
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
}

void NeighborGrid::build(std::span<const Vector2> points) {
  const std::size_t n = points.size();
  position_.assign(points.begin(), points.end());
  // 2^k ≥ 2N buckets keep the expected load per bucket below one half.
  const std::uint64_t buckets = std::bit_ceil(std::max<std::uint64_t>(2 * n, 16));
  mask_ = buckets - 1;
  start_.assign(buckets + 1, 0);
  bucket_.resize(n);
  order_.resize(n);
  sorted_position_.resize(n);
  sorted_cell_.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    VIABOT_ASSERT(points[j].allFinite(), "neighbor grid points are finite");
    bucket_[j] = bucket_of(cell_of(points[j]));
    ++start_[bucket_[j] + 1];
  }
  for (std::uint64_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
  // Stable placement: within a bucket, points keep their index order. The
  // running cursor of bucket b is start_[b] shifted back afterwards.
  for (std::size_t j = 0; j < n; ++j) {
    const std::uint32_t k = start_[bucket_[j]]++;
    order_[k] = static_cast<std::uint32_t>(j);
    sorted_position_[k] = points[j];
    sorted_cell_[k] = cell_of(points[j]);
  }
  for (std::uint64_t b = buckets; b > 0; --b) start_[b] = start_[b - 1];
  start_[0] = 0;
}

void NeighborGrid::within(const Vector2& x, double radius, std::vector<int>& out) const {
  for_each_within(x, radius, [&](int j, double) { out.push_back(j); });
}

}  // namespace viabot
