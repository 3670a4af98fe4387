#include "viabot/sim/neighbor_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "viabot/core/error.hpp"

namespace viabot {
namespace {

double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

TEST(NeighborGrid, MatchesBruteForceOnRandomSets) {
  std::mt19937_64 rng(20240605);
  for (int c = 0; c < 60; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const int n = 1 + static_cast<int>(rng() % 400);
    const double extent = 1.0 + 200.0 * unit(rng);
    const double cell = 0.5 + 20.0 * unit(rng);
    std::vector<Vector2> pts(static_cast<std::size_t>(n));
    for (auto& p : pts) p = Vector2(extent * (2 * unit(rng) - 1), extent * (2 * unit(rng) - 1));
    // Duplicates and points on cell borders on purpose.
    if (n > 3) pts[1] = pts[0];
    if (n > 4) pts[2] = Vector2(cell * 3, -cell * 2);
    NeighborGrid grid(cell);
    grid.build(pts);
    ASSERT_EQ(grid.size(), n);
    for (int q = 0; q < 20; ++q) {
      const Vector2 x = q < 10 ? pts[static_cast<std::size_t>(rng() % pts.size())]
                               : Vector2(extent * (2 * unit(rng) - 1), extent * (2 * unit(rng) - 1));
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

TEST(NeighborLists, AreTheGridQueriesWithoutSelfForAnySplit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  std::vector<Vector2> points(300);
  for (auto& p : points) p = Vector2(u(rng), u(rng));
  NeighborGrid grid(15.0);
  grid.build(points);
  for (const int parts : {1, 2, 7}) {
    NeighborLists lists;
    lists.reset(grid, points.size(), parts, 15.0);
    for (int c = 0; c < parts; ++c) {
      lists.fill(points.size() * static_cast<std::size_t>(c) / static_cast<std::size_t>(parts),
                 points.size() * static_cast<std::size_t>(c + 1) / static_cast<std::size_t>(parts), c);
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::vector<int> expected;
      grid.within(points[i], 15.0, expected);
      expected.erase(std::remove(expected.begin(), expected.end(), static_cast<int>(i)), expected.end());
      const auto got = lists.of(i);
      ASSERT_EQ(got.size(), expected.size()) << "point " << i << ", " << parts << " parts";
      for (std::size_t k = 0; k < got.size(); ++k) EXPECT_EQ(static_cast<int>(got[k]), expected[k]);
      EXPECT_EQ(lists.point(i), points[i]);
    }
  }
}

// Points in index order that share cells (a ring like the Circle's, squads
// of three, points exactly on cell borders and duplicates): consecutive
// points then query the same block of cells, whose slots fill() reuses. The
// lists must still be the grid queries without self, and the brute force's
// set of points within the radius.
TEST(NeighborLists, ReusedCellBlocksGiveTheGridQueries) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5);
  std::vector<Vector2> points;
  for (int k = 0; k < 200; ++k) {  // a ring of radius 150 m, 4.7 m apart
    const double a = 2 * std::numbers::pi * k / 200.0;
    points.emplace_back(150 * std::cos(a), 150 * std::sin(a));
  }
  for (int s = 0; s < 40; ++s) {  // squads of three
    const Vector2 c(std::floor(jitter(rng) * 200), std::floor(jitter(rng) * 200));
    for (int m = 0; m < 3; ++m) points.push_back(c + Vector2(jitter(rng), jitter(rng)));
  }
  for (int k = 0; k < 30; ++k) points.emplace_back(15.0 * (k % 5), 15.0 * (k / 5 % 3));  // on cell borders
  points.push_back(points.back());  // a duplicate
  for (const double radius : {15.0, 10.0}) {
    NeighborGrid grid(15.0);
    grid.build(points);
    for (const int parts : {1, 3}) {
      NeighborLists lists;
      lists.reset(grid, points.size(), parts, radius);
      for (int c = 0; c < parts; ++c) {
        lists.fill(points.size() * static_cast<std::size_t>(c) / static_cast<std::size_t>(parts),
                   points.size() * static_cast<std::size_t>(c + 1) / static_cast<std::size_t>(parts), c);
      }
      for (std::size_t i = 0; i < points.size(); ++i) {
        std::vector<int> expected;
        grid.within(points[i], radius, expected);
        expected.erase(std::remove(expected.begin(), expected.end(), static_cast<int>(i)), expected.end());
        const auto got = lists.of(i);
        ASSERT_EQ(std::vector<int>(got.begin(), got.end()), expected) << "point " << i << ", radius " << radius;
        std::vector<int> brute;
        for (std::size_t j = 0; j < points.size(); ++j) {
          if (j != i && (points[j] - points[i]).squaredNorm() <= radius * radius) brute.push_back(static_cast<int>(j));
        }
        std::vector<int> sorted(got.begin(), got.end());
        std::sort(sorted.begin(), sorted.end());
        EXPECT_EQ(sorted, brute) << "point " << i << ", radius " << radius;
      }
    }
  }
}

}  // namespace
}  // namespace viabot
