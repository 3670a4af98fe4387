#pragma once
// Histogram + empirical CDF of one metric over a sweep's runs, as a PNG
// (Cairo, the colours and font of io/plot.cpp).
//
// Bins: ⌈√n⌉ clamped to [1, 40] equal bins over [min, max]; a value equal to
// max falls in the last bin; when min = max there is one bin of width 1
// centred on the value. The CDF F(x) = #{xᵢ ≤ x}/n is drawn as a step line on
// the right-hand axis [0, 1].
#include <span>
#include <string>
#include <string_view>

namespace viabot::sweep {

/// PNG bytes. `values` non-empty and finite (checked: a bug otherwise).
std::string metric_histogram_png(std::string_view metric, std::span<const double> values, int width = 640,
                                 int height = 400);

}  // namespace viabot::sweep
