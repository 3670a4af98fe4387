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
  int size() const { return static_cast<int>(slot_.size()); }
  /// The position of point j as given to build().
  const Vector2& point(int j) const { return sorted_position_[slot_[static_cast<std::size_t>(j)]]; }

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
  // By point index: its bucket while build() sorts the points, then its
  // slot k in the sorted order (point j is sorted_position_[slot_[j]]: the
  // positions are kept once, 16 bytes per point less).
  std::vector<std::uint32_t> slot_;
  std::vector<std::uint32_t> start_;     // bucket b's points are order_[start_[b] … start_[b+1])
  std::vector<std::uint32_t> order_;     // point indices sorted by bucket (stable: by index within)
  std::vector<Vector2> sorted_position_; // point order_[k]
  std::vector<Cell> sorted_cell_;        // cell of order_[k]
};

/// Each point's neighbours within a fixed radius ρ at the current instant,
/// found once and then read by every consumer of that instant: the
/// simulator's robot avoidance and its separation counter share them.
///
/// They are filtered from candidate lists kept over several instants (Verlet
/// lists): at a rebuild, a grid query of radius ρ + s over the points (their
/// anchors) gathers each point's candidates; while every point stays within
/// s/2 of its anchor, two points within ρ of each other now were within
/// ρ + s at the anchors, so the candidates hold every neighbour, and a
/// distance test on them finds exactly the points within ρ. start_instant()
/// rebuilds them when a point has moved farther (the skin s trades the
/// rebuilds against the candidates' length).
///
/// Guarantees:
///  - of(i) lists, for every point j ≠ i with ‖p_j − p_i‖² ≤ ρ² (computed as
///    the brute force does, to the bit), the index j exactly once, in
///    increasing order, and no other index: the order of a scan of all
///    points, whatever the skin, the split or the instants before;
///  - fill() of disjoint index ranges into distinct parts may run
///    concurrently, and the result does not depend on how the points are
///    split into parts;
///  - no allocation once the buffers have grown to the largest lists seen.
class NeighborLists {
 public:
  /// radius ρ > 0 and skin s ≥ 0 [m], both finite (InputError otherwise);
  /// the next start_instant() rebuilds.
  void configure(double radius, double skin);
  /// Starts an instant over `points` (finite; read until the next
  /// start_instant(), so they must stay where they are), to be filled in
  /// `parts` parts (≥ 1). Rebuilds the candidates (returns true) at the
  /// first call, when the number of points changed or when a point is more
  /// than s/2 from its anchor. O(N).
  bool start_instant(std::span<const Vector2> points, int parts);
  /// Whether point j at p keeps its candidates: it is within s/2 (less the
  /// margin) of its anchor. Const: threads may ask for their own points
  /// while they move them, and then hand the answer to the overload below.
  bool keeps(std::size_t j, const Vector2& p) const {
    // Negated so that a NaN does not keep them.
    return !stale_ && j < anchor_count_ && (p - grid_.point(static_cast<int>(j))).squaredNorm() <= moved_limit2_;
  }
  /// start_instant() for a caller that has asked keeps(j, points[j]) for
  /// every point since the points last changed: `every_point_kept` is the
  /// conjunction of the answers, and replaces the O(N) scan.
  bool start_instant(std::span<const Vector2> points, int parts, bool every_point_kept);
  /// Fills the lists of points [begin, end) into part `part`.
  void fill(std::size_t begin, std::size_t end, int part);
  std::span<const std::uint32_t> of(std::size_t i) const { return {begin_[i], count_[i]}; }
  /// The position of point j at this instant.
  const Vector2& point(std::size_t j) const { return points_[j]; }
  double radius() const { return radius_; }
  /// How many times start_instant() has rebuilt the candidates.
  std::int64_t rebuilds() const { return rebuilds_; }

 private:
  // One part's buffers, a cache line apart from the next part's: parts
  // filled on different threads push through their own vector headers.
  struct alignas(64) Part {
    std::vector<std::uint32_t> lists;            // this instant's lists, point after point
    std::vector<std::uint32_t> candidates;       // from the anchors, point after point
    std::vector<std::uint32_t> candidate_start;  // point begin + k's candidates start at [k]
    std::vector<std::uint32_t> block;            // scratch: the slots of the last cell block queried
    std::size_t begin = 0, end = 0;              // the points whose candidates it holds
    std::int64_t built = -1;                     // at which rebuild
  };
  void gather(Part& part, std::size_t begin, std::size_t end);

  NeighborGrid grid_;  // over the anchors
  double radius_ = 1.0;
  double skin_ = 0.0;
  double moved_limit2_ = -1.0;  // the largest squared move from its anchor that keeps a point's candidates; < 0: none
  std::span<const Vector2> points_;
  std::size_t anchor_count_ = 0;
  std::int64_t rebuilds_ = 0;
  bool stale_ = true;
  std::vector<Part> parts_;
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
  if (slot_.empty()) return;
  const double r2 = radius * radius;
  for_each_slot_in(cells_meeting(x, radius), [&](std::uint32_t k) {
    const double dx = sorted_position_[k].x() - x.x();
    const double dy = sorted_position_[k].y() - x.y();
    const double d2 = dx * dx + dy * dy;
    if (d2 <= r2) f(static_cast<int>(order_[k]), d2);
  });
}

}  // namespace viabot
