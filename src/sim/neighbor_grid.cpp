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

void NeighborLists::reset(const NeighborGrid& grid, std::size_t n, int parts, double radius) {
  grid_ = &grid;
  radius_ = radius;
  parts_.resize(static_cast<std::size_t>(parts));
  candidates_.resize(static_cast<std::size_t>(parts));
  // Resized, not cleared: every list is rewritten by the fill that covers it.
  begin_.resize(n, nullptr);
  count_.resize(n, 0);
}

void NeighborLists::fill(std::size_t begin, std::size_t end, int part) {
  // Filled through a local vector, moved in and out: the parts' vector
  // headers sit side by side in parts_, and pushing through them from two
  // threads made every push a cache-line transfer between the cores.
  std::vector<std::uint32_t> out = std::move(parts_[static_cast<std::size_t>(part)]);
  std::vector<std::uint32_t> candidates = std::move(candidates_[static_cast<std::size_t>(part)]);
  out.clear();
  candidates.clear();
  // A point's query visits a block of cells; the next point in index order
  // usually lies in the same cells (a fleet is written squad by squad, a
  // Circle robot by robot), and then the block's slots are reused instead of
  // hashing and scanning its cells again. The distance test and its order are
  // for_each_within's, so the lists are the same.
  const double r2 = radius_ * radius_;
  bool have_block = false;
  NeighborGrid::CellBlock block{};
  std::vector<std::uint32_t>::size_type offset = 0;  // offsets first: the buffer may move while it grows
  for (std::size_t i = begin; i < end; ++i) {
    const Vector2& x = grid_->point(static_cast<int>(i));
    const NeighborGrid::CellBlock mine = grid_->cells_meeting(x, radius_);
    if (!have_block || !(mine == block)) {
      block = mine;
      have_block = true;
      candidates.clear();
      grid_->for_each_slot_in(block, [&](std::uint32_t k) { candidates.push_back(k); });
    }
    for (const std::uint32_t k : candidates) {
      const Vector2& p = grid_->slot_point(k);
      const double dx = p.x() - x.x();
      const double dy = p.y() - x.y();
      const double d2 = dx * dx + dy * dy;
      const std::uint32_t j = grid_->slot_index(k);
      if (d2 <= r2 && j != i) out.push_back(j);
    }
    count_[i] = static_cast<std::uint32_t>(out.size() - offset);
    offset = out.size();
  }
  candidates_[static_cast<std::size_t>(part)] = std::move(candidates);
  for (std::size_t i = begin, at = 0; i < end; at += count_[i], ++i) begin_[i] = out.data() + at;
  parts_[static_cast<std::size_t>(part)] = std::move(out);  // the buffer moves, its data does not
}

}  // namespace viabot
