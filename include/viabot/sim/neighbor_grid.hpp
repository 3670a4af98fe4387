#pragma once
// A spatial hash for fixed-radius neighbour queries among N points in the
// plane: the building block that keeps robot avoidance and the simulator's
// separation counters linear in N.
//
// The plane is cut into square cells of side h (cell (i, j) is
// [i·h, (i+1)·h) × [j·h, (j+1)·h)); each occupied cell is hashed into one of
// 2^k ≥ 2N buckets. build() sorts the points by bucket (a counting sort:
// O(N), and no allocation once the buffers have grown to N). A query for the
// points within radius ρ of x visits the cells that meet the square
// [x − ρ, x + ρ]², (2⌈ρ/h⌉ + 1)² of them at most, and in each the points
// whose own cell is that cell (so two cells sharing a bucket never report a
// point twice). With ρ ≤ h a query costs 9 bucket visits plus the points
// found there: O(1) per query for a bounded density, O(N) for all of them.
//
// Guarantees:
//  - for_each_within(x, ρ, f) calls f exactly once for every point p_j with
//    ‖p_j − x‖² ≤ ρ² (the same test a brute-force scan makes, to the bit),
//    and for no other point;
//  - the order of the calls depends only on the points and the query, never
//    on a thread count or on earlier queries, so results built from it are
//    deterministic;
//  - queries are const and may run concurrently.
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "viabot/core/numeric.hpp"

namespace viabot {

class NeighborGrid {
 public:
  /// cell > 0 [m], the side h of a cell; queries are cheapest with ρ ≤ h.
  explicit NeighborGrid(double cell = 1.0);

  /// Changes the cell side; takes effect at the next build(). Throws
  /// InputError for a non-finite or non-positive side.
  void set_cell_size(double cell);
  double cell_size() const { return cell_; }

  /// Rebuilds the grid over `points` (indices 0 … N−1). Coordinates must be
  /// finite. O(N).
  void build(std::span<const Vector2> points);
  int size() const { return static_cast<int>(position_.size()); }
  /// The position of point j as given to build().
  const Vector2& point(int j) const { return position_[static_cast<std::size_t>(j)]; }

  /// Calls f(j, d2) with d2 = ‖p_j − x‖² for every point within `radius`
  /// of x (closed ball), including a point at x itself.
  template <class F>
  void for_each_within(const Vector2& x, double radius, F&& f) const;

  /// The indices within `radius` of x, in the order for_each_within visits
  /// them, appended to `out` (for tests and callers that want a list).
  void within(const Vector2& x, double radius, std::vector<int>& out) const;

  struct Cell {
    std::int64_t i, j;
    bool operator==(const Cell&) const = default;
  };
  /// The block of cells a query of (x, radius) visits, corners included.
  struct CellBlock {
    Cell lo, hi;
    bool operator==(const CellBlock&) const = default;
  };
  CellBlock cells_meeting(const Vector2& x, double radius) const {
    return {cell_of(Vector2(x.x() - radius, x.y() - radius)), cell_of(Vector2(x.x() + radius, x.y() + radius))};
  }
  /// Calls f(k) for the sorted slot k of every point in the block's cells,
  /// in the order for_each_within visits them (it is this loop with a
  /// distance test); slot_index(k) and slot_point(k) tell which point.
  template <class F>
  void for_each_slot_in(const CellBlock& block, F&& f) const;
  std::uint32_t slot_index(std::uint32_t k) const { return order_[k]; }
  const Vector2& slot_point(std::uint32_t k) const { return sorted_position_[k]; }

 private:
  Cell cell_of(const Vector2& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() * inv_cell_)),
            static_cast<std::int64_t>(std::floor(p.y() * inv_cell_))};
  }
  std::uint32_t bucket_of(const Cell& c) const {
    const std::uint64_t h = static_cast<std::uint64_t>(c.i) * 0x9E3779B97F4A7C15ull ^
                            static_cast<std::uint64_t>(c.j) * 0xC2B2AE3D27D4EB4Full;
    return static_cast<std::uint32_t>((h ^ (h >> 29)) & mask_);
  }

  double cell_ = 1.0;
  double inv_cell_ = 1.0;
  std::uint64_t mask_ = 0;
  std::vector<Vector2> position_;        // by point index
  std::vector<std::uint32_t> bucket_;    // by point index, then scratch
  std::vector<std::uint32_t> start_;     // bucket b's points are order_[start_[b] … start_[b+1])
  std::vector<std::uint32_t> order_;     // point indices sorted by bucket (stable: by index within)
  std::vector<Vector2> sorted_position_; // position_[order_[k]]
  std::vector<Cell> sorted_cell_;        // cell of order_[k]
};

/// Each point's neighbours within a fixed radius, found once (one grid query
/// per point) and then read by every consumer of that instant: the
/// simulator's robot avoidance and its separation counter share them.
///
/// Guarantees:
///  - of(i) lists, for every point j ≠ i with ‖p_j − p_i‖² ≤ ρ², the index j
///    exactly once, in the order NeighborGrid::for_each_within(p_i, ρ)
///    visits them; a query with a radius ρ′ ≤ ρ filtered from it therefore
///    sees the same points in the same order as the grid query of ρ′ would;
///  - fill() of disjoint index ranges into distinct parts may run
///    concurrently, and the result does not depend on how the points are
///    split into parts;
///  - no allocation once the buffers have grown to the largest lists seen.
class NeighborLists {
 public:
  /// Prepares for `n` points filled in `parts` parts (≥ 1), with `grid`
  /// built over them; of(i) is valid once a fill() has covered i.
  void reset(const NeighborGrid& grid, std::size_t n, int parts, double radius);
  /// Fills the lists of points [begin, end) into part `part`.
  void fill(std::size_t begin, std::size_t end, int part);
  std::span<const std::uint32_t> of(std::size_t i) const { return {begin_[i], count_[i]}; }
  /// The position of point j (the grid's).
  const Vector2& point(std::size_t j) const { return grid_->point(static_cast<int>(j)); }
  double radius() const { return radius_; }

 private:
  const NeighborGrid* grid_ = nullptr;
  double radius_ = 0.0;
  std::vector<std::vector<std::uint32_t>> parts_;
  // Per part: the slots of the last cell block queried, reused while the
  // next points query the same block (neighbours in index order share cells).
  std::vector<std::vector<std::uint32_t>> candidates_;
  std::vector<const std::uint32_t*> begin_;
  std::vector<std::uint32_t> count_;
};

template <class F>
void NeighborGrid::for_each_slot_in(const CellBlock& block, F&& f) const {
  for (std::int64_t ci = block.lo.i; ci <= block.hi.i; ++ci) {
    for (std::int64_t cj = block.lo.j; cj <= block.hi.j; ++cj) {
      const Cell c{ci, cj};
      const std::uint32_t b = bucket_of(c);
      for (std::uint32_t k = start_[b], end = start_[b + 1]; k < end; ++k) {
        if (sorted_cell_[k] == c) f(k);
      }
    }
  }
}

template <class F>
void NeighborGrid::for_each_within(const Vector2& x, double radius, F&& f) const {
  if (position_.empty()) return;
  const double r2 = radius * radius;
  for_each_slot_in(cells_meeting(x, radius), [&](std::uint32_t k) {
    const double dx = sorted_position_[k].x() - x.x();
    const double dy = sorted_position_[k].y() - x.y();
    const double d2 = dx * dx + dy * dy;
    if (d2 <= r2) f(static_cast<int>(order_[k]), d2);
  });
}

}  // namespace viabot
