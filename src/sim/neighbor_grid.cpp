#include "viabot/sim/neighbor_grid.hpp"

#include <algorithm>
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
  // 2^k ≥ 2N buckets keep the expected load per bucket below one half.
  const std::uint64_t buckets = std::bit_ceil(std::max<std::uint64_t>(2 * n, 16));
  mask_ = buckets - 1;
  start_.assign(buckets + 1, 0);
  slot_.resize(n);
  order_.resize(n);
  sorted_position_.resize(n);
  sorted_cell_.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    VIABOT_ASSERT(points[j].allFinite(), "neighbor grid points are finite");
    slot_[j] = bucket_of(cell_of(points[j]));  // its bucket, for now
    ++start_[slot_[j] + 1];
  }
  for (std::uint64_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
  // Stable placement: within a bucket, points keep their index order. The
  // running cursor of bucket b is start_[b] shifted back afterwards.
  for (std::size_t j = 0; j < n; ++j) {
    const std::uint32_t k = start_[slot_[j]]++;
    order_[k] = static_cast<std::uint32_t>(j);
    sorted_position_[k] = points[j];
    sorted_cell_[k] = cell_of(points[j]);
    slot_[j] = k;  // its bucket is not needed again
  }
  for (std::uint64_t b = buckets; b > 0; --b) start_[b] = start_[b - 1];
  start_[0] = 0;
}

void NeighborGrid::within(const Vector2& x, double radius, std::vector<int>& out) const {
  for_each_within(x, radius, [&](int j, double) { out.push_back(j); });
}

void NeighborLists::configure(double radius, double skin) {
  if (!(radius > 0) || !std::isfinite(radius)) {
    throw InputError("neighbor lists: radius must be a finite number > 0 m (got " + format_value(radius) + ")");
  }
  if (!(skin >= 0) || !std::isfinite(skin)) {
    throw InputError("neighbor lists: skin must be a finite number >= 0 m (got " + format_value(skin) + ")");
  }
  radius_ = radius;
  skin_ = skin;
  grid_.set_cell_size(radius + skin);
  // A point may move s/2 less a margin before the candidates are rebuilt.
  // The margin, 10⁻⁶ of the candidates' radius plus 10⁻⁸ m, is far above
  // the rounding of distances between coordinates up to kMaxCoordinate
  // (an ulp there is 1.2·10⁻¹⁰ m), so the triangle inequality the
  // candidates rest on holds for the computed distances too. A skin no
  // wider than the margin rebuilds at every move.
  const double half = 0.5 * skin - (1e-6 * (radius + skin) + 1e-8);
  moved_limit2_ = half > 0 ? half * half : -1.0;
  stale_ = true;
}

bool NeighborLists::start_instant(std::span<const Vector2> points, int parts) {
  bool every_point_kept = true;
  for (std::size_t j = 0; j < points.size() && every_point_kept; ++j) every_point_kept = keeps(j, points[j]);
  return start_instant(points, parts, every_point_kept);
}

bool NeighborLists::start_instant(std::span<const Vector2> points, int parts, bool every_point_kept) {
  points_ = points;
  parts_.resize(static_cast<std::size_t>(std::max(parts, 1)));
  const std::size_t n = points.size();
  const bool rebuild = stale_ || n != anchor_count_ || !every_point_kept;
  if (rebuild) {
    grid_.build(points);
    anchor_count_ = n;
    ++rebuilds_;
    stale_ = false;
  }
  // Resized, not cleared: every list is rewritten by the fill that covers it.
  begin_.resize(n, nullptr);
  count_.resize(n, 0);
  return rebuild;
}

void NeighborLists::gather(Part& part, std::size_t begin, std::size_t end) {
  part.candidates.clear();
  part.candidate_start.clear();
  part.block.clear();
  part.begin = begin;
  part.end = end;
  part.built = rebuilds_;
  // A point's query visits a block of cells; the next point in index order
  // usually lies in the same cells (a fleet is written squad by squad, a
  // Circle robot by robot), and then the block's slots are reused instead of
  // hashing and scanning its cells again.
  const double reach = radius_ + skin_;
  const double r2 = reach * reach;
  bool have_block = false;
  NeighborGrid::CellBlock block{};
  for (std::size_t i = begin; i < end; ++i) {
    const Vector2& x = grid_.point(static_cast<int>(i));
    const NeighborGrid::CellBlock mine = grid_.cells_meeting(x, reach);
    if (!have_block || !(mine == block)) {
      block = mine;
      have_block = true;
      part.block.clear();
      grid_.for_each_slot_in(block, [&](std::uint32_t k) { part.block.push_back(k); });
    }
    const std::size_t first = part.candidates.size();
    part.candidate_start.push_back(static_cast<std::uint32_t>(first));
    for (const std::uint32_t k : part.block) {
      const Vector2& p = grid_.slot_point(k);
      const double dx = p.x() - x.x();
      const double dy = p.y() - x.y();
      const std::uint32_t j = grid_.slot_index(k);
      if (dx * dx + dy * dy <= r2 && j != i) part.candidates.push_back(j);
    }
    // In index order, so that the lists filtered from them are too.
    std::sort(part.candidates.begin() + static_cast<std::ptrdiff_t>(first), part.candidates.end());
  }
  part.candidate_start.push_back(static_cast<std::uint32_t>(part.candidates.size()));
}

void NeighborLists::fill(std::size_t begin, std::size_t end, int part_index) {
  Part& part = parts_[static_cast<std::size_t>(part_index)];
  if (part.built != rebuilds_ || part.begin != begin || part.end != end) gather(part, begin, end);
  // Every list is part of its candidates: with room for all of them, the
  // loop writes every candidate and the distance test only decides whether
  // the write stays. No capacity check, and no branch to mispredict on the
  // candidates near the radius. The room is the candidates' capacity, not
  // what the vector's own doubling from its last size would give: the
  // lists never need more, and the doubling held up to twice that (Circle
  // of 1000, free flow: 12 entries per point for 8 candidates' worth). It
  // grows, and allocates, only when the candidates' buffer has.
  if (part.lists.capacity() < part.candidates.size()) {
    part.lists.clear();  // nothing to copy into the new buffer
    part.lists.reserve(part.candidates.capacity());
  }
  part.lists.resize(part.candidates.size());
  std::uint32_t* const out = part.lists.data();
  const std::uint32_t* const candidates = part.candidates.data();
  const std::uint32_t* const start = part.candidate_start.data() - begin;
  const double r2 = radius_ * radius_;
  std::uint32_t m = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const Vector2 x = points_[i];
    const std::uint32_t first = m;
    for (std::uint32_t k = start[i], stop = start[i + 1]; k < stop; ++k) {
      const std::uint32_t j = candidates[k];
      const double dx = points_[j].x() - x.x();
      const double dy = points_[j].y() - x.y();
      out[m] = j;
      m += dx * dx + dy * dy <= r2 ? 1 : 0;
    }
    begin_[i] = out + first;
    count_[i] = m - first;
  }
}

}  // namespace viabot
