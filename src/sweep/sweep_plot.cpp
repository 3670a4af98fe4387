#include "viabot/sweep/sweep_plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "viabot/core/error.hpp"

namespace viabot::sweep {
namespace {

constexpr double kBar[3] = {0.0, 0.447, 0.698};  // io/plot.cpp's viable blue
constexpr double kCdf[3] = {0.902, 0.624, 0.0};  // its not-viable orange
constexpr double kText = 0.10;
constexpr double kFont = 10.0;

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double align_x, double align_y) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align_x * e.width - e.x_bearing, y - align_y * e.height - e.y_bearing);
  cairo_show_text(cr, s.c_str());
}

}  // namespace

std::string metric_histogram_png(std::string_view metric, std::span<const double> values, int width, int height) {
  VIABOT_ASSERT(!values.empty(), "a histogram of at least one value");
  std::vector<double> v(values.begin(), values.end());
  std::sort(v.begin(), v.end());
  VIABOT_ASSERT(std::isfinite(v.front()) && std::isfinite(v.back()), "finite values");
  const auto n = v.size();
  double lo = v.front(), hi = v.back();
  if (!(hi > lo)) {
    lo -= 0.5;
    hi += 0.5;
  }
  const int bins = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))), 1, 40);
  std::vector<int> count(static_cast<std::size_t>(bins), 0);
  for (const double x : v) {
    const int b = std::min(bins - 1, static_cast<int>((x - lo) / (hi - lo) * bins));
    ++count[static_cast<std::size_t>(std::max(0, b))];
  }
  const int peak = *std::max_element(count.begin(), count.end());

  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> owner(cairo_create(surface.get()), cairo_destroy);
  cairo_t* cr = owner.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, kFont);

  const double ax = 60, ay = 30, aw = width - 120.0, ah = height - 80.0;
  auto X = [&](double x) { return ax + (x - lo) / (hi - lo) * aw; };
  auto Yc = [&](double c) { return ay + ah - c / peak * ah; };
  auto Yf = [&](double f) { return ay + ah - f * ah; };

  cairo_set_source_rgba(cr, kBar[0], kBar[1], kBar[2], 0.6);
  for (int b = 0; b < bins; ++b) {
    const double x0 = X(lo + (hi - lo) * b / bins), x1 = X(lo + (hi - lo) * (b + 1) / bins);
    const double y = Yc(count[static_cast<std::size_t>(b)]);
    cairo_rectangle(cr, x0 + 0.5, y, std::max(0.0, x1 - x0 - 1.0), ay + ah - y);
  }
  cairo_fill(cr);

  // Empirical CDF as steps.
  cairo_set_source_rgb(cr, kCdf[0], kCdf[1], kCdf[2]);
  cairo_set_line_width(cr, 1.6);
  cairo_move_to(cr, X(lo), Yf(0));
  const double nd = static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    cairo_line_to(cr, X(v[i]), Yf(static_cast<double>(i) / nd));
    cairo_line_to(cr, X(v[i]), Yf(static_cast<double>(i + 1) / nd));
  }
  cairo_line_to(cr, X(hi), Yf(1));
  cairo_stroke(cr);

  // Axes, ticks, labels.
  cairo_set_source_rgb(cr, kText, kText, kText);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, ax, ay, aw, ah);
  cairo_stroke(cr);
  for (int i = 0; i <= 5; ++i) {
    const double f = i / 5.0;
    const double x = ax + f * aw;
    cairo_move_to(cr, x, ay + ah);
    cairo_line_to(cr, x, ay + ah + 4);
    text(cr, x, ay + ah + 6, label(lo + f * (hi - lo)), 0.5, 0.0);
    cairo_move_to(cr, ax, Yc(f * peak));
    cairo_line_to(cr, ax - 4, Yc(f * peak));
    text(cr, ax - 6, Yc(f * peak), label(f * peak), 1.0, 0.5);
    cairo_move_to(cr, ax + aw, Yf(f));
    cairo_line_to(cr, ax + aw + 4, Yf(f));
    text(cr, ax + aw + 6, Yf(f), label(f), 0.0, 0.5);
  }
  cairo_stroke(cr);
  text(cr, ax + aw / 2, ay + ah + 24, std::string(metric), 0.5, 0.0);
  text(cr, ax + aw / 2, 10, std::string(metric) + ": histogram (bars, runs) and CDF (line, right axis), n = " +
                                std::to_string(n),
       0.5, 0.0);

  std::string bytes;
  cairo_surface_flush(surface.get());
  const auto status = cairo_surface_write_to_png_stream(surface.get(), append_bytes, &bytes);
  VIABOT_ASSERT(status == CAIRO_STATUS_SUCCESS, "PNG encoding of an in-memory image");
  return bytes;
}

}  // namespace viabot::sweep
