#include "viabot/sim/neighbor_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "support/test_seed.hpp"
#include "support/uniform_draws.hpp"
#include "viabot/core/error.hpp"

namespace viabot {
namespace {

double unit(std::mt19937_64& rng) { return test_support::unit_from(rng); }

TEST(NeighborGrid, MatchesBruteForceOnRandomSets) {
  std::mt19937_64 rng(viabot::test_support::test_seed(20240605));
  for (int c = 0; c < 60; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const int n = 1 + static_cast<int>(rng() % 400);
    const double extent = 1.0 + 200.0 * unit(rng);
    const double cell = 0.5 + 20.0 * unit(rng);
    std::vector<Vector2> pts(static_cast<std::size_t>(n));
    for (auto& p : pts) p = Vector2{extent * (2 * unit(rng) - 1), extent * (2 * unit(rng) - 1)};
    // Duplicates and points on cell borders on purpose.
    if (n > 3) pts[1] = pts[0];
    if (n > 4) pts[2] = Vector2(cell * 3, -cell * 2);
    NeighborGrid grid(cell);
    grid.build(pts);
    ASSERT_EQ(grid.size(), n);
    for (int q = 0; q < 20; ++q) {
      const Vector2 x = q < 10 ? pts[static_cast<std::size_t>(rng() % pts.size())]
                               : Vector2{extent * (2 * unit(rng) - 1), extent * (2 * unit(rng) - 1)};
      const double radius = cell * 2.5 * unit(rng);
      std::vector<int> got;
      grid.within(x, radius, got);
      std::vector<int> want;
      for (int j = 0; j < n; ++j) {
        const double dx = pts[static_cast<std::size_t>(j)].x() - x.x();
        const double dy = pts[static_cast<std::size_t>(j)].y() - x.y();
        if (dx * dx + dy * dy <= radius * radius) want.push_back(j);
      }
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, want) << "query " << q;
    }
  }
}

TEST(NeighborGrid, ReportsSquaredDistanceAndPointAtQuery) {
  NeighborGrid grid(1.0);
  const std::vector<Vector2> pts{{0, 0}, {3, 4}, {-0.5, 0.25}};
  grid.build(pts);
  std::vector<std::pair<int, double>> hits;
  grid.for_each_within(Vector2(0, 0), 5.0, [&](int j, double d2) { hits.emplace_back(j, d2); });
  std::sort(hits.begin(), hits.end());
  ASSERT_EQ(hits.size(), 3u);
  EXPECT_EQ(hits[0], std::make_pair(0, 0.0));
  EXPECT_EQ(hits[1], std::make_pair(1, 25.0));  // on the closed ball's border
  EXPECT_EQ(hits[2], std::make_pair(2, 0.3125));
}

TEST(NeighborGrid, RebuildReusesAndEmptyIsQuiet) {
  NeighborGrid grid(2.0);
  grid.build({});
  std::vector<int> out;
  grid.within(Vector2(0, 0), 10.0, out);
  EXPECT_TRUE(out.empty());
  const std::vector<Vector2> a{{0, 0}, {1, 0}}, b{{100, 100}};
  grid.build(a);
  grid.build(b);
  grid.within(Vector2(100, 100), 0.0, out);
  EXPECT_EQ(out, std::vector<int>{0});
}

TEST(NeighborGrid, RefusesBadCellSize) {
  try {
    NeighborGrid grid(0.0);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cell size must be a finite number > 0 m (got 0)"), std::string::npos)
        << e.what();
  }
}

// The points within `radius` of point i, i left out, in index order: what
// NeighborLists::of(i) must be.
std::vector<int> brute_force(const std::vector<Vector2>& points, std::size_t i, double radius) {
  std::vector<int> out;
  for (std::size_t j = 0; j < points.size(); ++j) {
    const double dx = points[j].x() - points[i].x();
    const double dy = points[j].y() - points[i].y();
    if (j != i && dx * dx + dy * dy <= radius * radius) out.push_back(static_cast<int>(j));
  }
  return out;
}

void fill_in_parts(NeighborLists& lists, std::size_t n, int parts) {
  for (int c = 0; c < parts; ++c) {
    lists.fill(n * static_cast<std::size_t>(c) / static_cast<std::size_t>(parts),
               n * static_cast<std::size_t>(c + 1) / static_cast<std::size_t>(parts), c);
  }
}

void expect_brute_force(const NeighborLists& lists, const std::vector<Vector2>& points, double radius,
                        const std::string& where) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto got = lists.of(i);
    ASSERT_EQ(std::vector<int>(got.begin(), got.end()), brute_force(points, i, radius)) << where << ", point " << i;
    ASSERT_EQ(lists.point(i), points[i]);
  }
}

TEST(NeighborLists, AreTheBruteForceInIndexOrderForAnySplitAndSkin) {
  std::mt19937_64 rng(viabot::test_support::test_seed(7));
  std::vector<Vector2> points(300);
  for (auto& p : points) {
    const double x = test_support::uniform_from(rng, -40.0, 40.0);
    p = Vector2(x, test_support::uniform_from(rng, -40.0, 40.0));
  }
  for (const double skin : {0.0, 2.0, 15.0}) {
    for (const int parts : {1, 2, 7}) {
      NeighborLists lists;
      lists.configure(15.0, skin);
      EXPECT_TRUE(lists.start_instant(points, parts));
      fill_in_parts(lists, points.size(), parts);
      expect_brute_force(lists, points, 15.0, "skin " + std::to_string(skin) + ", " + std::to_string(parts) + " parts");
    }
  }
}

// Points in index order that share cells (a ring like the Circle's, squads
// of three, points exactly on cell borders and duplicates): consecutive
// points then query the same block of cells, whose slots the gathering of
// candidates reuses. The lists must still be the brute force's.
TEST(NeighborLists, ReusedCellBlocksGiveTheBruteForce) {
  std::mt19937_64 rng(viabot::test_support::test_seed(11));
  auto jitter = [&rng] { return test_support::uniform_from(rng, -0.5, 0.5); };
  std::vector<Vector2> points;
  for (int k = 0; k < 200; ++k) {  // a ring of radius 150 m, 4.7 m apart
    const double a = 2 * std::numbers::pi * k / 200.0;
    points.emplace_back(150 * std::cos(a), 150 * std::sin(a));
  }
  for (int s = 0; s < 40; ++s) {  // squads of three
    const Vector2 c{std::floor(jitter() * 200), std::floor(jitter() * 200)};
    for (int m = 0; m < 3; ++m) points.push_back(c + Vector2{jitter(), jitter()});
  }
  for (int k = 0; k < 30; ++k) points.emplace_back(15.0 * (k % 5), 15.0 * (k / 5 % 3));  // on cell borders
  points.push_back(points.back());  // a duplicate
  for (const double radius : {15.0, 10.0}) {
    for (const double skin : {0.0, 5.0}) {
      for (const int parts : {1, 3}) {
        NeighborLists lists;
        lists.configure(radius, skin);
        lists.start_instant(points, parts);
        fill_in_parts(lists, points.size(), parts);
        expect_brute_force(lists, points, radius, "radius " + std::to_string(radius) + ", skin " + std::to_string(skin));
      }
    }
  }
}

// The candidates kept over instants: random fleets moving by random steps
// (some robots jump far, some stand still, some move exactly to a list's
// border), with a split that changes between instants. At every instant the
// lists are the brute force's; candidates are rebuilt exactly when a point
// is more than s/2 from where it was at the last rebuild (or, within the
// margin of 10⁻⁶·(ρ + s) + 10⁻⁸ m below that, may be).
TEST(NeighborLists, KeptCandidatesGiveTheBruteForceAtEveryInstant) {
  std::mt19937_64 rng(viabot::test_support::test_seed(2026));
  int rebuilt = 0, kept = 0;
  for (int c = 0; c < 60; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const std::size_t n = 2 + rng() % 200;
    const double radius = 1.0 + 20.0 * unit(rng);
    const double skin = c % 5 == 0 ? 0.0 : radius * unit(rng);
    const double extent = 10.0 + 100.0 * unit(rng);
    std::vector<Vector2> points(n), anchors;
    for (auto& p : points) p = Vector2{extent * (2 * unit(rng) - 1), extent * (2 * unit(rng) - 1)};
    // `lists` scans for moved points itself; `checked` is told by a caller
    // that asked keeps() for every point, as the simulator does.
    NeighborLists lists, checked;
    lists.configure(radius, skin);
    checked.configure(radius, skin);
    for (int instant = 0; instant < 25; ++instant) {
      if (instant > 0) {
        const double step = skin * unit(rng) * 0.3;
        for (auto& p : points) {
          const double kind = unit(rng);
          if (kind < 0.01) {
            p = Vector2{extent * (2 * unit(rng) - 1), extent * (2 * unit(rng) - 1)};  // a jump
          } else if (kind < 0.8) {
            const double a = 2 * std::numbers::pi * unit(rng);
            p += step * Vector2(std::cos(a), std::sin(a));
          }
        }
        // Two points pushed apart to exactly the radius.
        points[1] = points[0] + Vector2(radius, 0.0);
      }
      double moved = instant == 0 ? std::numeric_limits<double>::infinity() : 0.0;
      for (std::size_t j = 0; j < anchors.size() && j < n; ++j) moved = std::max(moved, (points[j] - anchors[j]).norm());
      const int parts = 1 + static_cast<int>(rng() % 5);
      bool every_point_kept = true;
      for (std::size_t j = 0; j < n; ++j) every_point_kept = every_point_kept && checked.keeps(j, points[j]);
      const bool rebuild = lists.start_instant(points, parts);
      EXPECT_EQ(checked.start_instant(points, parts, every_point_kept), rebuild) << "instant " << instant;
      if (moved > 0.5 * skin) {
        EXPECT_TRUE(rebuild) << "moved " << moved << " > s/2 = " << 0.5 * skin;
      } else if (moved < 0.5 * skin - (1e-6 * (radius + skin) + 1e-8) - 1e-9) {
        EXPECT_FALSE(rebuild) << "moved " << moved;
      }
      if (rebuild) anchors = points;
      (rebuild ? rebuilt : kept) += 1;
      fill_in_parts(lists, n, parts);
      expect_brute_force(lists, points, radius, "instant " + std::to_string(instant));
      fill_in_parts(checked, n, parts);
      expect_brute_force(checked, points, radius, "instant " + std::to_string(instant) + ", checked");
    }
  }
  // Both paths were taken, many times.
  EXPECT_GT(rebuilt, 100);
  EXPECT_GT(kept, 300);
}

TEST(NeighborLists, RebuildsFirstWhenTheCountChangesAndWhenTold) {
  std::vector<Vector2> points{{0, 0}, {1, 0}, {5, 0}};
  NeighborLists lists;
  lists.configure(2.0, 10.0);
  EXPECT_FALSE(lists.keeps(0, points[0]));  // nothing built yet
  EXPECT_TRUE(lists.start_instant(points, 1, true));
  EXPECT_TRUE(lists.keeps(0, points[0]));
  EXPECT_FALSE(lists.keeps(3, points[0]));  // no such point at the last rebuild
  EXPECT_FALSE(lists.keeps(0, Vector2(std::numeric_limits<double>::quiet_NaN(), 0.0)));
  EXPECT_FALSE(lists.start_instant(points, 1));
  EXPECT_TRUE(lists.start_instant(points, 1, false));  // told that a point left
  points.emplace_back(0.5, 0.5);
  EXPECT_TRUE(lists.start_instant(points, 2));
  fill_in_parts(lists, points.size(), 2);
  expect_brute_force(lists, points, 2.0, "four points");
  EXPECT_EQ(lists.rebuilds(), 3);
}

TEST(NeighborLists, RefusesBadRadiusOrSkin) {
  NeighborLists lists;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [radius, skin, message] :
       std::vector<std::tuple<double, double, std::string>>{
           {0.0, 1.0, "radius must be a finite number > 0 m (got 0)"},
           {nan, 1.0, "radius must be a finite number > 0 m (got nan)"},
           {1.0, -1.0, "skin must be a finite number >= 0 m (got -1)"},
           {1.0, std::numeric_limits<double>::infinity(), "skin must be a finite number >= 0 m (got inf)"}}) {
    try {
      lists.configure(radius, skin);
      ADD_FAILURE() << "no throw for " << message;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace viabot
