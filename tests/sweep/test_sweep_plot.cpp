#include "viabot/sweep/sweep_plot.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace viabot::sweep {
namespace {

bool is_png(const std::string& b) { return b.size() > 100 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0; }

TEST(SweepPlot, WritesPngForSpreadConstantAndSingleValues) {
  std::vector<double> spread;
  for (int i = 0; i < 500; ++i) spread.push_back(i * 0.01);
  EXPECT_TRUE(is_png(metric_histogram_png("time_to_enter", spread)));
  EXPECT_TRUE(is_png(metric_histogram_png("viability_violations", std::vector<double>(20, 0.0))));
  EXPECT_TRUE(is_png(metric_histogram_png("x", std::vector<double>{3.5})));
  // Deterministic for the same input.
  EXPECT_EQ(metric_histogram_png("t", spread, 320, 200), metric_histogram_png("t", spread, 320, 200));
}

}  // namespace
}  // namespace viabot::sweep
