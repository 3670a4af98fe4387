#include "viabot/io/plot.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include "viabot/io/output_error.hpp"
#include "viabot/io/output_writer.hpp"

namespace viabot {
namespace {

struct Rgb {
  double r, g, b;
};
// Okabe–Ito colours: distinguishable with every common colour-vision deficiency
// and in greyscale print (blue is dark, orange is light).
constexpr Rgb kViable{0.0, 0.447, 0.698};      // blue
constexpr Rgb kNotViable{0.902, 0.624, 0.0};   // orange
constexpr Rgb kIntruder{0.80, 0.10, 0.12};     // red
constexpr Rgb kHard{0.30, 0.30, 0.30};
constexpr Rgb kObstacle{0.55, 0.55, 0.55};
constexpr Rgb kRoute{0.0, 0.62, 0.45};         // bluish green
constexpr Rgb kText{0.10, 0.10, 0.10};
constexpr double kFont = 10.0;

void set(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

struct Bounds {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -x0, y1 = -x0;
  void add(double x, double y, double r = 0.0) {
    x0 = std::min(x0, x - r);
    y0 = std::min(y0, y - r);
    x1 = std::max(x1, x + r);
    y1 = std::max(y1, y + r);
  }
  void add(const Vector2& p, double r = 0.0) { add(p.x(), p.y(), r); }
  bool empty() const { return !(x0 <= x1 && y0 <= y1); }
};

struct RobotPath {
  std::string name;
  std::vector<double> t, x, y;
  std::vector<TrajectoryRow::Mode> mode;
};

// One trajectory per robot, robots in order of first appearance, rows by time
// (stable, so equal times keep file order).
std::vector<RobotPath> group_paths(const std::vector<TrajectoryRow>& rows) {
  std::vector<RobotPath> paths;
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<const TrajectoryRow*>> per;
  for (const auto& r : rows) {
    auto [it, inserted] = index.emplace(r.robot, paths.size());
    if (inserted) {
      paths.push_back({r.robot, {}, {}, {}, {}});
      per.emplace_back();
    }
    per[it->second].push_back(&r);
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    auto& v = per[i];
    std::stable_sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->t < b->t; });
    for (auto* r : v) {
      paths[i].t.push_back(r->t);
      paths[i].x.push_back(r->x);
      paths[i].y.push_back(r->y);
      paths[i].mode.push_back(r->mode);
    }
  }
  return paths;
}

// Position of a robot at time t (linear between samples; clamped at the ends).
bool position_at(const RobotPath& p, double t, Vector2& out) {
  if (p.t.empty()) return false;
  auto it = std::lower_bound(p.t.begin(), p.t.end(), t);
  if (it == p.t.begin()) {
    out = {p.x.front(), p.y.front()};
  } else if (it == p.t.end()) {
    out = {p.x.back(), p.y.back()};
  } else {
    const std::size_t k = static_cast<std::size_t>(it - p.t.begin());
    const double dt = p.t[k] - p.t[k - 1];
    const double a = dt > 0 ? (t - p.t[k - 1]) / dt : 1.0;
    out = {p.x[k - 1] + a * (p.x[k] - p.x[k - 1]), p.y[k - 1] + a * (p.y[k] - p.y[k - 1])};
  }
  return true;
}

// 1, 2 or 5 × 10^k, the one giving a number of intervals over `span` closest
// to `target` (ties to the larger step).
double nice_step(double span, int target) {
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double best = mag, best_err = std::numeric_limits<double>::infinity();
  for (double m : {0.5, 1.0, 2.0, 5.0, 10.0}) {
    const double err = std::abs(span / (m * mag) - target);
    if (err <= best_err) {
      best = m * mag;
      best_err = err;
    }
  }
  return best;
}

std::string tick_label(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::abs(v) < step * 1e-6) v = 0.0;  // no "-0"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s[0] == '-') s = "\u2212" + s.substr(1);  // a true minus sign
  return s;
}

enum class Marker { kNone, kPlus, kCross, kStar, kTriangle, kDiamond, kSquare };
Marker robot_marker(std::size_t i) {
  static constexpr Marker kOrder[] = {Marker::kNone,     Marker::kPlus,    Marker::kCross, Marker::kStar,
                                      Marker::kTriangle, Marker::kDiamond, Marker::kSquare};
  return kOrder[i % std::size(kOrder)];
}

void draw_marker(cairo_t* cr, Marker m, double x, double y, double r) {
  switch (m) {
    case Marker::kNone:
      return;
    case Marker::kPlus:
      cairo_move_to(cr, x - r, y);
      cairo_line_to(cr, x + r, y);
      cairo_move_to(cr, x, y - r);
      cairo_line_to(cr, x, y + r);
      break;
    case Marker::kCross: {
      const double q = r * 0.75;
      cairo_move_to(cr, x - q, y - q);
      cairo_line_to(cr, x + q, y + q);
      cairo_move_to(cr, x - q, y + q);
      cairo_line_to(cr, x + q, y - q);
      break;
    }
    case Marker::kStar:
      for (int k = 0; k < 3; ++k) {
        const double a = std::numbers::pi / 2 + k * std::numbers::pi / 3;
        cairo_move_to(cr, x - r * std::cos(a), y - r * std::sin(a));
        cairo_line_to(cr, x + r * std::cos(a), y + r * std::sin(a));
      }
      break;
    case Marker::kTriangle:
      cairo_move_to(cr, x, y - r);
      cairo_line_to(cr, x + 0.87 * r, y + 0.5 * r);
      cairo_line_to(cr, x - 0.87 * r, y + 0.5 * r);
      cairo_close_path(cr);
      break;
    case Marker::kDiamond:
      cairo_move_to(cr, x, y - r);
      cairo_line_to(cr, x + r, y);
      cairo_line_to(cr, x, y + r);
      cairo_line_to(cr, x - r, y);
      cairo_close_path(cr);
      break;
    case Marker::kSquare:
      cairo_rectangle(cr, x - 0.7 * r, y - 0.7 * r, 1.4 * r, 1.4 * r);
      break;
  }
  cairo_stroke(cr);
}

// An edge of an unbounded set's polygon that lies on its drawing box is not a
// facet of the set.
bool on_clip_box(const Vector2& a, const Vector2& b, const Box2& c) {
  const double tol = 1e-9 * std::max({1.0, std::abs(c.x_min), std::abs(c.x_max), std::abs(c.y_min),
                                      std::abs(c.y_max)});
  auto same = [&](double u, double v) { return std::abs(u - v) <= tol; };
  return (same(a.x(), c.x_min) && same(b.x(), c.x_min)) || (same(a.x(), c.x_max) && same(b.x(), c.x_max)) ||
         (same(a.y(), c.y_min) && same(b.y(), c.y_min)) || (same(a.y(), c.y_max) && same(b.y(), c.y_max));
}

class Figure {
 public:
  Figure(const PlotInput& in, const PlotOptions& opt) : in_(in), opt_(opt), paths_(group_paths(in.trajectory)) {
    layout();
  }
  double width() const { return width_; }
  double height() const { return height_; }

  void draw(cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);

    cairo_save(cr);
    cairo_rectangle(cr, ax_, ay_, aw_, ah_);
    cairo_clip(cr);
    draw_grid(cr);
    draw_obstacles(cr);
    draw_routes(cr);
    draw_sets(cr);
    draw_intruders(cr);
    draw_links(cr);
    draw_trajectories(cr);
    draw_events(cr);
    cairo_restore(cr);

    draw_axes(cr);
    draw_legend(cr);
  }

 private:
  double X(double x) const { return ax_ + (x - vx0_) * s_; }
  double Y(double y) const { return ay_ + ah_ - (y - vy0_) * s_; }
  void move(cairo_t* cr, const Vector2& p) const { cairo_move_to(cr, X(p.x()), Y(p.y())); }
  void line(cairo_t* cr, const Vector2& p) const { cairo_line_to(cr, X(p.x()), Y(p.y())); }
  void polygon(cairo_t* cr, const std::vector<Vector2>& v) const {
    if (v.empty()) return;
    move(cr, v[0]);
    for (std::size_t i = 1; i < v.size(); ++i) line(cr, v[i]);
    cairo_close_path(cr);
  }

  void layout() {
    Bounds b;
    for (const auto& p : paths_)
      for (std::size_t i = 0; i < p.x.size(); ++i) b.add(p.x[i], p.y[i]);
    for (const auto& s : in_.sets)
      if (!s.unbounded)
        for (const auto& v : s.vertices) b.add(v);
    for (const auto& o : in_.overlay.point_obstacles) b.add(o.center, o.safety_distance);
    for (const auto& o : in_.overlay.polygon_obstacles)
      for (const auto& v : o.vertices) b.add(v, o.safety_distance);
    for (const auto& r : in_.overlay.routes)
      for (const auto& v : r.waypoints) b.add(v, r.corridor_width / 2);
    for (const auto& it : in_.overlay.intruders) {
      for (const auto& p : it.path) b.add(p.p);
      for (const auto& e : it.estimates) b.add(e.p, e.radius);
    }
    if (b.empty()) b = Bounds{-1, -1, 1, 1};
    double sx = b.x1 - b.x0, sy = b.y1 - b.y0;
    const double span = std::max({sx, sy, 1e-6});
    // Degenerate content (one point, a straight line) still gets a square-ish view.
    if (sx < 0.05 * span) {
      b.x0 -= (0.05 * span - sx) / 2;
      sx = 0.05 * span;
    }
    if (sy < 0.05 * span) {
      b.y0 -= (0.05 * span - sy) / 2;
      sy = 0.05 * span;
    }
    const double margin = 0.06 * span;
    vx0_ = b.x0 - margin;
    vy0_ = b.y0 - margin;
    double vw = sx + 2 * margin, vh = sy + 2 * margin;

    measure_legend();
    const double left = 52, right = legend_w_ > 0 ? legend_w_ + 22 : 16, top = in_.title.empty() ? 14 : 34,
                 bottom = 42;
    const double aw_max = opt_.width - left - right;
    const double ah_max = 1.25 * aw_max, ah_min = 0.5 * aw_max;
    s_ = aw_max / vw;
    if (vh * s_ > ah_max) s_ = ah_max / vh;
    if (vh * s_ < ah_min) {  // a wide scene: grow the view vertically, equal aspect kept
      const double grow = ah_min / s_ - vh;
      vy0_ -= grow / 2;
      vh += grow;
    }
    aw_ = vw * s_;
    ah_ = vh * s_;
    ax_ = left;
    ay_ = top;
    width_ = std::ceil(left + aw_ + right);
    height_ = std::ceil(std::max(top + ah_ + bottom, top + legend_h_ + 10));
    vw_ = vw;
    vh_ = vh;
  }

  // ------------------------------------------------------------------ legend
  struct Entry {
    std::string label;
    std::function<void(cairo_t*, double x, double y)> glyph;  // in a 22 × 10 box centred at y
  };

  void measure_legend() {
    entries_.clear();
    bool viable = false, not_viable = false;
    for (const auto& p : paths_)
      for (auto m : p.mode) (m == TrajectoryRow::Mode::kViable ? viable : not_viable) = true;
    auto mode_line = [](Rgb colour) {
      return [colour](cairo_t* cr, double x, double y) {
        set(cr, colour);
        cairo_set_line_width(cr, 1.6);
        cairo_move_to(cr, x, y);
        cairo_line_to(cr, x + 22, y);
        cairo_stroke(cr);
      };
    };
    if (viable) entries_.push_back({"viable (z\u2080)", mode_line(kViable)});
    if (not_viable) entries_.push_back({"not viable (z\u2081)", mode_line(kNotViable)});
    // One row per robot, with its line width and marker, up to
    // kMaxRobotRows robots; a fleet gets one row for all (its robots are
    // drawn alike, thin and without markers: a row each made the figure of
    // a 1000-robot fleet 15,000 pt tall, more than an image surface may be).
    if (fleet()) {
      entries_.push_back({std::to_string(paths_.size()) + " robots", [](cairo_t* cr, double x, double y) {
                            set(cr, kText, 0.8);
                            cairo_set_line_width(cr, kFleetLineWidth);
                            cairo_move_to(cr, x, y);
                            cairo_line_to(cr, x + 22, y);
                            cairo_stroke(cr);
                          }});
    } else if (paths_.size() > 1) {
      for (std::size_t i = 0; i < paths_.size(); ++i) {
        const double w = i == 0 ? 2.2 : 1.0;
        const Marker m = robot_marker(i);
        entries_.push_back({paths_[i].name, [w, m](cairo_t* cr, double x, double y) {
                              set(cr, kText, 0.8);
                              cairo_set_line_width(cr, w);
                              cairo_move_to(cr, x, y);
                              cairo_line_to(cr, x + 22, y);
                              cairo_stroke(cr);
                              cairo_set_line_width(cr, 1.0);
                              draw_marker(cr, m, x + 11, y, 3.5);
                            }});
      }
    }
    if (!paths_.empty())
      entries_.push_back({"start", [](cairo_t* cr, double x, double y) {
                            cairo_arc(cr, x + 11, y, 3.2, 0, 2 * std::numbers::pi);
                            cairo_set_source_rgb(cr, 1, 1, 1);
                            cairo_fill_preserve(cr);
                            set(cr, kText);
                            cairo_set_line_width(cr, 1.0);
                            cairo_stroke(cr);
                          }});
    bool soft = false, hard = false, moving = false;
    for (const auto& [key, idx] : set_groups()) {
      (in_.sets[idx.front()].role == SetRole::kSoft ? soft : hard) = true;
      if (idx.size() > 1 && !in_.sets[idx.back()].unbounded) moving = true;
    }
    if (soft)
      entries_.push_back({"viable set (soft)", [](cairo_t* cr, double x, double y) {
                            cairo_rectangle(cr, x + 2, y - 5, 18, 10);
                            set(cr, kViable, 0.12);
                            cairo_fill_preserve(cr);
                            set(cr, kViable);
                            cairo_set_line_width(cr, 1.0);
                            cairo_stroke(cr);
                          }});
    if (hard)
      entries_.push_back({"hard set", [](cairo_t* cr, double x, double y) {
                            cairo_set_line_width(cr, 1.0);
                            set(cr, kHard);
                            cairo_move_to(cr, x + 1, y + 2);
                            cairo_line_to(cr, x + 21, y + 2);
                            cairo_stroke(cr);
                            hatch_segment(cr, x + 1, y + 2, x + 21, y + 2);
                          }});
    if (moving)
      entries_.push_back({"earlier snapshots", [](cairo_t* cr, double x, double y) {
                            cairo_rectangle(cr, x + 2, y - 5, 18, 10);
                            set(cr, kViable, 0.35);
                            cairo_set_line_width(cr, 0.6);
                            cairo_stroke(cr);
                          }});
    const auto& ov = in_.overlay;
    if (!ov.point_obstacles.empty() || !ov.polygon_obstacles.empty())
      entries_.push_back({"obstacle", [](cairo_t* cr, double x, double y) {
                            cairo_rectangle(cr, x + 6, y - 4, 10, 8);
                            set(cr, kObstacle);
                            cairo_fill(cr);
                          }});
    bool safety = false;
    for (const auto& o : ov.point_obstacles) safety |= o.safety_distance > 0;
    for (const auto& o : ov.polygon_obstacles) safety |= o.safety_distance > 0;
    if (safety)
      entries_.push_back({"safety distance", [](cairo_t* cr, double x, double y) {
                            const double d[] = {2.5, 2.0};
                            cairo_set_dash(cr, d, 2, 0);
                            cairo_set_line_width(cr, 0.8);
                            set(cr, kText, 0.8);
                            cairo_arc(cr, x + 11, y, 5, 0, 2 * std::numbers::pi);
                            cairo_stroke(cr);
                            cairo_set_dash(cr, nullptr, 0, 0);
                          }});
    if (!ov.routes.empty())
      entries_.push_back({"waypoints", [](cairo_t* cr, double x, double y) {
                            cairo_rectangle(cr, x + 7, y - 4, 8, 8);
                            set(cr, kRoute);
                            cairo_fill(cr);
                          }});
    bool path = false, est = false;
    for (const auto& it : ov.intruders) {
      path |= !it.path.empty();
      est |= !it.estimates.empty();
    }
    if (path)
      entries_.push_back({"intruder (true)", [](cairo_t* cr, double x, double y) {
                            const double d[] = {5.0, 3.0};
                            cairo_set_dash(cr, d, 2, 0);
                            cairo_set_line_width(cr, 1.3);
                            set(cr, kIntruder);
                            cairo_move_to(cr, x, y);
                            cairo_line_to(cr, x + 22, y);
                            cairo_stroke(cr);
                            cairo_set_dash(cr, nullptr, 0, 0);
                          }});
    if (est)
      entries_.push_back({"intruder estimate", [](cairo_t* cr, double x, double y) {
                            set(cr, kIntruder, 0.08);
                            cairo_arc(cr, x + 11, y, 5, 0, 2 * std::numbers::pi);
                            cairo_fill_preserve(cr);
                            set(cr, kIntruder, 0.6);
                            cairo_set_line_width(cr, 0.6);
                            cairo_stroke(cr);
                            cairo_set_line_width(cr, 1.0);
                            set(cr, kIntruder);
                            draw_marker(cr, Marker::kPlus, x + 11, y, 2.5);
                          }});
    if (!ov.formation_links.empty() && paths_.size() > 1)
      entries_.push_back({"leader\u2013follower", [](cairo_t* cr, double x, double y) {
                            cairo_set_line_width(cr, 0.5);
                            set(cr, kText, 0.45);
                            cairo_move_to(cr, x, y);
                            cairo_line_to(cr, x + 22, y);
                            cairo_stroke(cr);
                          }});
    if (drawn_events() > 0)
      entries_.push_back({"event", [](cairo_t* cr, double x, double y) {
                            set(cr, kText);
                            cairo_set_line_width(cr, 0.9);
                            draw_marker(cr, Marker::kDiamond, x + 11, y, 3.2);
                          }});

    legend_w_ = legend_h_ = 0;
    if (entries_.empty()) return;
    cairo_surface_t* probe = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t* cr = cairo_create(probe);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, kFont * 0.9);
    double tw = 0;
    for (const auto& e : entries_) {
      cairo_text_extents_t ext;
      cairo_text_extents(cr, e.label.c_str(), &ext);
      tw = std::max(tw, ext.x_advance);
    }
    cairo_destroy(cr);
    cairo_surface_destroy(probe);
    legend_w_ = 8 + 22 + 6 + tw + 8;
    legend_h_ = 6 + kRowH * static_cast<double>(entries_.size()) + 4;
  }

  void draw_legend(cairo_t* cr) {
    if (entries_.empty()) return;
    const double x = ax_ + aw_ + 14, y = ay_;
    cairo_rectangle(cr, x + 0.5, y + 0.5, legend_w_, legend_h_);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    set(cr, kText, 0.5);
    cairo_set_line_width(cr, 0.6);
    cairo_stroke(cr);
    cairo_set_font_size(cr, kFont * 0.9);
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      const double cy = y + 6 + kRowH * (static_cast<double>(i) + 0.5);
      cairo_save(cr);
      cairo_new_path(cr);  // a glyph's arc must not join the previous point
      entries_[i].glyph(cr, x + 8, cy);
      cairo_restore(cr);
      set(cr, kText);
      cairo_move_to(cr, x + 8 + 22 + 6, cy + 3.3);
      cairo_show_text(cr, entries_[i].label.c_str());
    }
  }

  // ------------------------------------------------------------------ axes
  void draw_grid(cairo_t* cr) {
    const double step = tick_step();
    cairo_set_source_rgb(cr, 0.91, 0.91, 0.91);
    cairo_set_line_width(cr, 0.5);
    for (double v = std::ceil(vx0_ / step) * step; v <= vx0_ + vw_; v += step) {
      cairo_move_to(cr, X(v), ay_);
      cairo_line_to(cr, X(v), ay_ + ah_);
    }
    for (double v = std::ceil(vy0_ / step) * step; v <= vy0_ + vh_; v += step) {
      cairo_move_to(cr, ax_, Y(v));
      cairo_line_to(cr, ax_ + aw_, Y(v));
    }
    cairo_stroke(cr);
  }

  double tick_step() const { return nice_step(std::max(vw_, vh_), 6); }

  void draw_axes(cairo_t* cr) {
    set(cr, kText);
    cairo_set_line_width(cr, 0.8);
    cairo_rectangle(cr, ax_, ay_, aw_, ah_);
    cairo_stroke(cr);
    const double step = tick_step();
    cairo_set_font_size(cr, kFont * 0.9);
    cairo_text_extents_t ext;
    for (double v = std::ceil(vx0_ / step - 1e-9) * step; v <= vx0_ + vw_ + 1e-12; v += step) {
      const double x = X(v);
      cairo_move_to(cr, x, ay_ + ah_);
      cairo_line_to(cr, x, ay_ + ah_ + 4);
      cairo_stroke(cr);
      const std::string s = tick_label(v, step);
      cairo_text_extents(cr, s.c_str(), &ext);
      cairo_move_to(cr, x - ext.x_advance / 2, ay_ + ah_ + 15);
      cairo_show_text(cr, s.c_str());
    }
    for (double v = std::ceil(vy0_ / step - 1e-9) * step; v <= vy0_ + vh_ + 1e-12; v += step) {
      const double y = Y(v);
      cairo_move_to(cr, ax_, y);
      cairo_line_to(cr, ax_ - 4, y);
      cairo_stroke(cr);
      const std::string s = tick_label(v, step);
      cairo_text_extents(cr, s.c_str(), &ext);
      cairo_move_to(cr, ax_ - 7 - ext.x_advance, y + 3.3);
      cairo_show_text(cr, s.c_str());
    }
    cairo_set_font_size(cr, kFont);
    cairo_text_extents(cr, "x [m]", &ext);
    cairo_move_to(cr, ax_ + aw_ / 2 - ext.x_advance / 2, ay_ + ah_ + 32);
    cairo_show_text(cr, "x [m]");
    cairo_save(cr);
    cairo_text_extents(cr, "y [m]", &ext);
    cairo_move_to(cr, ax_ - 38, ay_ + ah_ / 2 + ext.x_advance / 2);
    cairo_rotate(cr, -std::numbers::pi / 2);
    cairo_show_text(cr, "y [m]");
    cairo_restore(cr);
    if (!in_.title.empty()) {
      cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
      cairo_set_font_size(cr, kFont * 1.15);
      cairo_text_extents(cr, in_.title.c_str(), &ext);
      cairo_move_to(cr, ax_ + aw_ / 2 - ext.x_advance / 2, ay_ - 12);
      cairo_show_text(cr, in_.title.c_str());
      cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    }
  }

  // ------------------------------------------------------------------ scene
  void draw_obstacles(cairo_t* cr) {
    const double dash[] = {3.0, 2.5};
    for (const auto& o : in_.overlay.polygon_obstacles) {
      if (o.safety_distance > 0) {  // the safety band: the polygon grown by d (Minkowski sum)
        polygon(cr, o.vertices);
        cairo_set_line_width(cr, 2 * o.safety_distance * s_);
        set(cr, kObstacle, 0.18);
        cairo_stroke_preserve(cr);
        cairo_fill(cr);
      }
      polygon(cr, o.vertices);
      set(cr, kObstacle);
      cairo_fill_preserve(cr);
      set(cr, kText, 0.7);
      cairo_set_line_width(cr, 0.6);
      cairo_stroke(cr);
    }
    for (const auto& o : in_.overlay.point_obstacles) {
      if (o.safety_distance > 0) {
        cairo_new_sub_path(cr);
        cairo_arc(cr, X(o.center.x()), Y(o.center.y()), o.safety_distance * s_, 0, 2 * std::numbers::pi);
        set(cr, kObstacle, 0.15);
        cairo_fill_preserve(cr);
        cairo_set_dash(cr, dash, 2, 0);
        cairo_set_line_width(cr, 0.8);
        set(cr, kText, 0.8);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
      }
      cairo_new_sub_path(cr);
      cairo_arc(cr, X(o.center.x()), Y(o.center.y()), 2.6, 0, 2 * std::numbers::pi);
      set(cr, kText);
      cairo_fill(cr);
    }
  }

  void draw_routes(cairo_t* cr) {
    for (const auto& r : in_.overlay.routes) {
      if (r.waypoints.empty()) continue;
      auto route_path = [&] {
        move(cr, r.waypoints[0]);
        for (std::size_t i = 1; i < r.waypoints.size(); ++i) line(cr, r.waypoints[i]);
        if (r.closed) cairo_close_path(cr);
      };
      if (r.corridor_width > 0) {
        route_path();
        cairo_set_line_width(cr, r.corridor_width * s_);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
        set(cr, kRoute, 0.10);
        cairo_stroke(cr);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      }
      route_path();
      const double dots[] = {1.0, 3.0};
      cairo_set_dash(cr, dots, 2, 0);
      cairo_set_line_width(cr, 0.9);
      set(cr, kRoute, 0.9);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
      cairo_set_font_size(cr, kFont * 0.8);
      for (std::size_t i = 0; i < r.waypoints.size(); ++i) {
        const double x = X(r.waypoints[i].x()), y = Y(r.waypoints[i].y());
        cairo_rectangle(cr, x - 3, y - 3, 6, 6);
        set(cr, kRoute);
        cairo_fill(cr);
        const std::string n = std::to_string(i + 1);
        cairo_move_to(cr, x + 4.5, y - 4.5);
        cairo_text_path(cr, n.c_str());
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_set_line_width(cr, 2.2);
        cairo_stroke_preserve(cr);  // a white halo keeps the number legible over lines
        set(cr, kRoute);
        cairo_fill(cr);
      }
    }
  }

  // Snapshots grouped by (robot, behavior, role), in order of first appearance.
  std::vector<std::pair<std::string, std::vector<std::size_t>>> set_groups() const {
    std::vector<std::pair<std::string, std::vector<std::size_t>>> groups;
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < in_.sets.size(); ++i) {
      const auto& s = in_.sets[i];
      std::string key = s.robot + '\x1f' + s.behavior + '\x1f' + to_string(s.role);
      auto [it, inserted] = index.emplace(key, groups.size());
      if (inserted) groups.push_back({key, {}});
      groups[it->second].second.push_back(i);
    }
    for (auto& [key, idx] : groups)
      std::stable_sort(idx.begin(), idx.end(), [&](auto a, auto b) { return in_.sets[a].t < in_.sets[b].t; });
    return groups;
  }

  // Short slanted strokes on the right of the device-space segment a→b. The
  // y axis points down on the page, so a polygon that is counter-clockwise in
  // the world has its outside on the right of each edge there.
  static void hatch_segment(cairo_t* cr, double x0, double y0, double x1, double y1) {
    const double len = std::hypot(x1 - x0, y1 - y0);
    if (len < 1e-9) return;
    const double ux = (x1 - x0) / len, uy = (y1 - y0) / len;
    const double nx = -uy, ny = ux;
    const double spacing = 4.0, h = 4.0;
    cairo_set_line_width(cr, 0.7);
    for (double d = spacing / 2; d < len; d += spacing) {
      const double px = x0 + ux * d, py = y0 + uy * d;
      cairo_move_to(cr, px, py);
      cairo_line_to(cr, px + h * (nx * 0.7 - ux * 0.7), py + h * (ny * 0.7 - uy * 0.7));
    }
    cairo_stroke(cr);
  }

  void draw_set(cairo_t* cr, const SetSnapshot& s, bool strong) {
    const auto& v = s.vertices;
    if (v.size() < 2) return;
    const std::size_t n = v.size();
    if (s.role == SetRole::kSoft) {
      if (strong) {
        polygon(cr, v);
        set(cr, kViable, s.unbounded ? 0.05 : 0.10);
        cairo_fill(cr);
      }
      set(cr, kViable, strong ? 0.95 : 0.28);
      cairo_set_line_width(cr, strong ? 1.1 : 0.6);
    } else {
      set(cr, kHard, strong ? 1.0 : 0.3);
      cairo_set_line_width(cr, strong ? 1.0 : 0.6);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Vector2& a = v[i];
      const Vector2& b = v[(i + 1) % n];
      if (s.unbounded && on_clip_box(a, b, s.clip)) continue;
      move(cr, a);
      line(cr, b);
    }
    cairo_stroke(cr);
    if (s.role == SetRole::kHard && strong)
      for (std::size_t i = 0; i < n; ++i) {
        const Vector2& a = v[i];
        const Vector2& b = v[(i + 1) % n];
        if (s.unbounded && on_clip_box(a, b, s.clip)) continue;
        hatch_segment(cr, X(a.x()), Y(a.y()), X(b.x()), Y(b.y()));
      }
  }

  void draw_sets(cairo_t* cr) {
    const auto groups = set_groups();
    // A set that several robots share (a fleet's whole plane, a common
    // arena) is drawn once in each pass: its translucent fill drawn a
    // thousand times over was an opaque sheet.
    std::set<std::vector<double>> drawn;
    auto first_time = [&drawn](const SetSnapshot& snapshot, bool strong) {
      std::vector<double> key{strong ? 1.0 : 0.0, snapshot.role == SetRole::kSoft ? 1.0 : 0.0};
      for (const Vector2& v : snapshot.vertices) key.insert(key.end(), {v.x(), v.y()});
      return drawn.insert(std::move(key)).second;
    };
    // Faint snapshots first, over all groups, then the strong last ones.
    for (const auto& [key, idx] : groups) {
      // Earlier snapshots of an unbounded set (obstacle avoidance refreshed
      // each supervisor period) would be long lines across the whole figure:
      // only its current one is drawn.
      if (idx.size() < 2 || in_.sets[idx.back()].unbounded) continue;
      const std::size_t faint = idx.size() - 1;
      const std::size_t shown = std::min<std::size_t>(faint, static_cast<std::size_t>(opt_.max_snapshots));
      for (std::size_t k = 0; k < shown; ++k) {
        const std::size_t j = shown == faint ? k : (k * faint) / shown;
        if (first_time(in_.sets[idx[j]], false)) draw_set(cr, in_.sets[idx[j]], false);
      }
    }
    for (const auto& [key, idx] : groups)
      if (first_time(in_.sets[idx.back()], true)) draw_set(cr, in_.sets[idx.back()], true);
  }

  void draw_intruders(cairo_t* cr) {
    for (const auto& it : in_.overlay.intruders) {
      const std::size_t n = it.estimates.size();
      const std::size_t shown = std::min<std::size_t>(n, 16);
      for (std::size_t k = 0; k < shown; ++k) {
        const auto& e = it.estimates[shown == n ? k : (k * (n - 1)) / (shown - 1)];
        const double x = X(e.p.x()), y = Y(e.p.y());
        if (e.radius > 0) {
          cairo_new_sub_path(cr);
          cairo_arc(cr, x, y, e.radius * s_, 0, 2 * std::numbers::pi);
          set(cr, kIntruder, 0.05);
          cairo_fill_preserve(cr);
          set(cr, kIntruder, 0.45);
          cairo_set_line_width(cr, 0.5);
          cairo_stroke(cr);
        }
        set(cr, kIntruder);
        cairo_set_line_width(cr, 0.9);
        draw_marker(cr, Marker::kPlus, x, y, 2.5);
      }
      if (it.path.size() >= 2) {
        move(cr, it.path[0].p);
        for (std::size_t i = 1; i < it.path.size(); ++i) line(cr, it.path[i].p);
        const double d[] = {5.0, 3.0};
        cairo_set_dash(cr, d, 2, 0);
        cairo_set_line_width(cr, 1.3);
        set(cr, kIntruder);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
      }
    }
  }

  const RobotPath* path_of(const std::string& name) const {
    for (const auto& p : paths_)
      if (p.name == name) return &p;
    return nullptr;
  }

  void draw_links(cairo_t* cr) {
    if (opt_.link_samples <= 0) return;
    set(cr, kText, 0.45);
    cairo_set_line_width(cr, 0.5);
    for (const auto& l : in_.overlay.formation_links) {
      const RobotPath* a = path_of(l.leader);
      const RobotPath* b = path_of(l.follower);
      if (a == nullptr || b == nullptr || a->t.empty()) continue;
      const double t0 = a->t.front(), t1 = a->t.back();
      for (int k = 0; k <= opt_.link_samples; ++k) {
        const double t = t0 + (t1 - t0) * k / opt_.link_samples;
        Vector2 pa, pb;
        if (!position_at(*a, t, pa) || !position_at(*b, t, pb)) continue;
        move(cr, pa);
        line(cr, pb);
      }
    }
    cairo_stroke(cr);
  }

  void draw_trajectories(cairo_t* cr) {
    for (std::size_t r = 0; r < paths_.size(); ++r) {
      const RobotPath& p = paths_[r];
      const std::size_t n = p.x.size();
      if (n == 0) continue;
      const double width = fleet() ? kFleetLineWidth : (paths_.size() > 1 && r == 0) ? 2.2 : 1.3;
      cairo_set_line_width(cr, width);
      // Runs of equal mode; a run starts at the last point of the previous one
      // so that the line is continuous. Points closer than 0.2 pt to the last
      // drawn one are skipped (long runs make small files).
      std::size_t i = 0;
      while (i + 1 < n) {
        const auto mode = p.mode[i];
        set(cr, mode == TrajectoryRow::Mode::kViable ? kViable : kNotViable);
        double lx = X(p.x[i]), ly = Y(p.y[i]);
        cairo_move_to(cr, lx, ly);
        std::size_t j = i + 1;
        for (; j < n; ++j) {
          const double x = X(p.x[j]), y = Y(p.y[j]);
          const bool last = j + 1 == n || p.mode[j] != mode;
          if (last || std::hypot(x - lx, y - ly) >= 0.2) {
            cairo_line_to(cr, x, y);
            lx = x;
            ly = y;
          }
          if (last) break;
        }
        cairo_stroke(cr);
        i = j;
      }
      const Marker m = robot_marker(r);
      if (paths_.size() > 1 && !fleet() && m != Marker::kNone) {
        // Markers evenly spaced along the path length, ~14 per path.
        double length = 0;
        for (std::size_t k = 1; k < n; ++k) length += std::hypot(X(p.x[k]) - X(p.x[k - 1]), Y(p.y[k]) - Y(p.y[k - 1]));
        const double spacing = std::max(18.0, length / 14);
        double next = spacing / 2, acc = 0;
        set(cr, kText, 0.85);
        cairo_set_line_width(cr, 0.9);
        for (std::size_t k = 1; k < n; ++k) {
          acc += std::hypot(X(p.x[k]) - X(p.x[k - 1]), Y(p.y[k]) - Y(p.y[k - 1]));
          if (acc >= next) {
            draw_marker(cr, m, X(p.x[k]), Y(p.y[k]), 3.5);
            next += spacing;
          }
        }
      }
    }
    for (const auto& p : paths_) {  // starts on top of every line
      if (p.x.empty()) continue;
      cairo_new_sub_path(cr);
      cairo_arc(cr, X(p.x[0]), Y(p.y[0]), fleet() ? 1.2 : 3.4, 0, 2 * std::numbers::pi);
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_fill_preserve(cr);
      set(cr, kText);
      cairo_set_line_width(cr, fleet() ? kFleetLineWidth : 1.1);
      cairo_stroke(cr);
    }
  }

  std::size_t drawn_events() const {
    return in_.events.size() <= static_cast<std::size_t>(opt_.max_events) ? in_.events.size() : 0;
  }

  void draw_events(cairo_t* cr) {
    if (drawn_events() == 0) return;
    set(cr, kText);
    cairo_set_line_width(cr, 0.9);
    for (const auto& e : in_.events) {
      const RobotPath* p = path_of(e.robot);
      Vector2 q;
      if (p == nullptr || !position_at(*p, e.t, q)) continue;
      draw_marker(cr, Marker::kDiamond, X(q.x()), Y(q.y()), 3.2);
    }
  }

  static constexpr double kRowH = 15.0;
  // More robots than this are a fleet: one legend row, thin lines, no
  // markers, small starts.
  static constexpr std::size_t kMaxRobotRows = 12;
  static constexpr double kFleetLineWidth = 0.5;
  bool fleet() const { return paths_.size() > kMaxRobotRows; }
  const PlotInput& in_;
  const PlotOptions& opt_;
  std::vector<RobotPath> paths_;
  std::vector<Entry> entries_;
  double legend_w_ = 0, legend_h_ = 0;
  double vx0_ = 0, vy0_ = 0, vw_ = 1, vh_ = 1, s_ = 1;   // view box and scale [pt/m]
  double ax_ = 0, ay_ = 0, aw_ = 0, ah_ = 0;             // axes rectangle [pt]
  double width_ = 0, height_ = 0;
};

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw IoFailure(std::string("plot: ") + what + ": " + cairo_status_to_string(status));
}

}  // namespace

void PlotOptions::validate() const {
  auto bad = [](const std::string& what) { throw InputError("plot option " + what); };
  if (!(width >= 100 && width <= 5000)) bad("width is " + std::to_string(width) + ", allowed [100, 5000] pt");
  if (!(png_scale >= 0.25 && png_scale <= 10))
    bad("png_scale is " + std::to_string(png_scale) + ", allowed [0.25, 10]");
  if (max_snapshots < 0) bad("max_snapshots is " + std::to_string(max_snapshots) + ", must be >= 0");
  if (max_events < 0) bad("max_events is " + std::to_string(max_events) + ", must be >= 0");
  if (link_samples < 0) bad("link_samples is " + std::to_string(link_samples) + ", must be >= 0");
}

std::string render_png(const PlotInput& input, const PlotOptions& options) {
  options.validate();
  Figure fig(input, options);
  const int w = static_cast<int>(std::ceil(fig.width() * options.png_scale));
  const int h = static_cast<int>(std::ceil(fig.height() * options.png_scale));
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, options.png_scale, options.png_scale);
  fig.draw(cr);
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  std::string bytes;
  const cairo_status_t written =
      drawn == CAIRO_STATUS_SUCCESS ? cairo_surface_write_to_png_stream(surface, append_bytes, &bytes) : drawn;
  cairo_surface_destroy(surface);
  check(written, "cannot render the PNG figure");
  return bytes;
}

std::string render_svg(const PlotInput& input, const PlotOptions& options) {
  options.validate();
  Figure fig(input, options);
  std::string bytes;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(append_bytes, &bytes, fig.width(), fig.height());
  cairo_svg_surface_restrict_to_version(surface, CAIRO_SVG_VERSION_1_1);
  cairo_t* cr = cairo_create(surface);
  fig.draw(cr);
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t finished = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  check(drawn != CAIRO_STATUS_SUCCESS ? drawn : finished, "cannot render the SVG figure");
  return bytes;
}

void write_plot(OutputDirectory& dir, const PlotInput& input, const PlotOptions& options) {
  const std::string png = render_png(input, options);
  const std::string svg = render_svg(input, options);
  dir.write_file("plot.png", png);
  dir.write_file("plot.svg", svg);
}

}  // namespace viabot
