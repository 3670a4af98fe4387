#include "viabot/io/plot.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "test_output_support.hpp"
#include "viabot/io/output_reader.hpp"
#include "viabot/io/output_writer.hpp"

namespace viabot {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

std::vector<Vector2> regular_polygon(int facets, double radius, Vector2 c) {
  std::vector<Vector2> v;
  for (int k = 0; k < facets; ++k) {
    const double a = 2 * kPi * k / facets;
    v.push_back(c + radius * Vector2(std::cos(a), std::sin(a)));
  }
  return v;
}

// A synthetic scene with every kind of content: the paper's 15-facet set of
// radius 0.3 (Fig. 4), an obstacle with its safety distance (Fig. 5), a
// leader and two followers in moving slots (Fig. 6), a patrol route, a wall,
// an intruder with estimates and an unbounded hard set.
PlotInput synthetic_input() {
  PlotInput in;
  in.title = "Synthetic scene: every kind of content";
  SetSnapshot arena{"leader", "elliptic", SetRole::kSoft, 0.0, regular_polygon(15, 0.3, {0, 0}), false, {}};
  in.sets.push_back(arena);
  // Leader: enters from outside (not viable), then an ellipse-like loop.
  const double dt = 0.05;
  for (int i = 0; i <= 400; ++i) {
    const double t = i * dt;
    TrajectoryRow r;
    r.t = t;
    r.robot = "leader";
    r.behavior = "elliptic";
    if (t < 2.0) {
      r.x = 0.55 - 0.15 * t;
      r.y = 0.35 - 0.12 * t;
      r.mode = TrajectoryRow::Mode::kNotViable;
    } else {
      const double a = 0.6 * (t - 2.0);
      r.x = 0.25 - 0.18 * (1 - std::cos(a));
      r.y = 0.11 + 0.12 * std::sin(a);
      r.mode = TrajectoryRow::Mode::kViable;
    }
    in.trajectory.push_back(r);
    for (int f = 0; f < 2; ++f) {
      TrajectoryRow q = r;
      q.robot = f == 0 ? "f1" : "f2";
      q.behavior = "follow";
      const double off = f == 0 ? 0.1 : -0.1;
      const double catchup = std::exp(-t);
      q.x = r.x + off * 0.3 + 0.2 * catchup;
      q.y = r.y + off - 0.25 * catchup * (f ? 1 : -1);
      q.mode = catchup > 0.2 ? TrajectoryRow::Mode::kNotViable : TrajectoryRow::Mode::kViable;
      in.trajectory.push_back(q);
      if (i % 40 == 0)
        in.sets.push_back({q.robot, "follow", SetRole::kSoft, t,
                           regular_polygon(8, 0.05, {r.x + off * 0.3, r.y + off}), false, {}});
    }
  }
  // An unbounded hard half-plane x <= 0.75, clipped to a drawing box.
  const Box2 clip{-3, -3, 3, 3};
  in.sets.push_back({"leader", "avoid_wall", SetRole::kHard, 0.0,
                     {Vector2(-3, -3), Vector2(0.75, -3), Vector2(0.75, 3), Vector2(-3, 3)}, true, clip});
  in.overlay.point_obstacles = {{Vector2(-0.05, -0.15), 0.05}};
  in.overlay.polygon_obstacles = {{{Vector2(0.8, -0.3), Vector2(0.9, -0.3), Vector2(0.9, 0.2), Vector2(0.8, 0.2)}, 0.03}};
  in.overlay.routes = {{"patroller", {Vector2(-0.5, -0.45), Vector2(0.5, -0.45), Vector2(0.5, -0.55)}, false, 0.06}};
  IntruderTrack thief{"thief", {}, {}};
  for (int k = 0; k <= 20; ++k) {
    const double t = k * 1.0;
    const Vector2 p(-0.55 + 0.02 * t, 0.5 - 0.01 * t);
    thief.path.push_back({t, p});
    if (k % 2 == 0) thief.estimates.push_back({t, p + Vector2(0.01 * std::sin(k), 0.01 * std::cos(k)), 0.04});
  }
  in.overlay.intruders = {thief};
  in.overlay.formation_links = {{"leader", "f1"}, {"leader", "f2"}};
  in.events = {{2.0, "leader", "mode_switch", "entered"}};
  return in;
}

bool is_png(const std::string& bytes) { return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0; }

class Plot : public testing::ScratchDir {};

TEST_F(Plot, WritesAValidPngAndSvgIntoTheOutputDirectory) {
  const fs::path run = root_ / "run";
  auto dir = OutputDirectory::create(run);
  PlotOptions opt;
  write_plot(dir, synthetic_input(), opt);
  const std::string png = slurp(run / "plot.png");
  ASSERT_TRUE(is_png(png));
  cairo_surface_t* img = cairo_image_surface_create_from_png((run / "plot.png").c_str());
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  const int w = cairo_image_surface_get_width(img);
  const int h = cairo_image_surface_get_height(img);
  cairo_surface_destroy(img);
  EXPECT_EQ(w, static_cast<int>(std::ceil(opt.width * opt.png_scale)));
  EXPECT_GT(h, w / 3);
  EXPECT_LT(h, 2 * w);
  const std::string svg = slurp(run / "plot.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(listing(run), (std::vector<std::string>{".viabot-run", "plot.png", "plot.svg"}));
}

TEST_F(Plot, BackgroundIsWhiteAndTheDataIsDrawn) {
  const std::string png = render_png(synthetic_input());
  spit(root_ / "p.png", png);
  cairo_surface_t* img = cairo_image_surface_create_from_png((root_ / "p.png").c_str());
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  cairo_surface_flush(img);
  const unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  const int w = cairo_image_surface_get_width(img), h = cairo_image_surface_get_height(img);
  auto pixel = [&](int x, int y) { return *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x) & 0xffffff; };
  EXPECT_EQ(pixel(1, 1), 0xffffffu);
  EXPECT_EQ(pixel(w - 2, h - 2), 0xffffffu);
  // Both mode colours appear: blue (0, 114, 178) and orange (230, 159, 0).
  std::size_t blue = 0, orange = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint32_t p = pixel(x, y);
      blue += p == 0x0072b2u;
      orange += p == 0xe69f00u;
    }
  cairo_surface_destroy(img);
  EXPECT_GT(blue, 500u);
  EXPECT_GT(orange, 500u);
}

TEST_F(Plot, EmptyInputStillMakesAFigure) {
  EXPECT_TRUE(is_png(render_png(PlotInput{})));
  EXPECT_EQ(render_svg(PlotInput{}).rfind("<?xml", 0), 0u);
}

TEST_F(Plot, RendersADegenerateScene) {
  PlotInput in;  // one robot standing still: zero-size content
  in.trajectory = {{0, "r", 1e5, -1e5, 0, 0, 0, TrajectoryRow::Mode::kViable, "b"},
                   {1, "r", 1e5, -1e5, 0, 0, 0, TrajectoryRow::Mode::kViable, "b"}};
  EXPECT_TRUE(is_png(render_png(in)));
}

// A fleet (more than 12 robots) has one legend row for all its robots: with
// a row per robot the figure of 1000 robots was 15,000 pt tall, and the PNG
// could not be made (Cairo's image surfaces stop at 32,767 pixels).
PlotInput fleet(int robots) {
  PlotInput in;
  for (int i = 0; i < robots; ++i) {
    const double a = 2 * kPi * i / robots;
    for (int k = 0; k < 2; ++k) {
      const double r = 800.0 * (1 - k);
      in.trajectory.push_back({1.0 * k, std::string(1, 'r').append(std::to_string(i)), r * std::cos(a),
                               r * std::sin(a), 0, 1, 0, TrajectoryRow::Mode::kViable, "go"});
    }
  }
  return in;
}

TEST_F(Plot, AFleetsLegendStaysShort) {
  auto png_height = [](const fs::path& file, const std::string& png) {
    spit(file, png);
    cairo_surface_t* img = cairo_image_surface_create_from_png(file.c_str());
    const int h = cairo_surface_status(img) == CAIRO_STATUS_SUCCESS ? cairo_image_surface_get_height(img) : -1;
    const int w = h < 0 ? 0 : cairo_image_surface_get_width(img);
    cairo_surface_destroy(img);
    EXPECT_LE(h, 3 * w / 2) << file;  // the axes are at most 1.25 times as tall as wide
    return h;
  };
  for (const int robots : {12, 13, 1000, 10000}) {
    const PlotInput in = fleet(robots);
    EXPECT_GT(png_height(root_ / (std::to_string(robots) + ".png"), render_png(in)), 0) << robots;
    EXPECT_CONTAINS(render_svg(in), "<svg");
  }
}

TEST_F(Plot, OptionsAreValidated) {
  PlotOptions opt;
  opt.width = 10;
  try {
    render_png(PlotInput{}, opt);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_CONTAINS(e.what(), "plot option width is 10");
  }
}

TEST_F(Plot, PlotOutputDirectoryRedrawsARun) {
  const fs::path run = root_ / "fig";
  const PlotInput in = synthetic_input();
  {
    auto dir = OutputDirectory::create(run);
    auto traj = dir.open_trajectory();
    for (const auto& r : in.trajectory) traj.write(r);
    traj.close();
    auto ev = dir.open_events();
    for (const auto& e : in.events) ev.write(e);
    ev.close();
    dir.write_sets(in.sets, in.overlay);
    dir.write_summary({{"title", "Redrawn from the folder"}});
  }
  plot_output_directory(run);
  EXPECT_TRUE(is_png(slurp(run / "plot.png")));
  EXPECT_NE(slurp(run / "plot.svg").find("<svg"), std::string::npos);
  EXPECT_TRUE(fs::exists(run / "summary.json"));  // redrawing keeps the run complete
  fs::create_directories(root_ / "foreign");
  EXPECT_THROW(plot_output_directory(root_ / "foreign"), OutputError);
}

}  // namespace
}  // namespace viabot
