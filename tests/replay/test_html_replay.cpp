// Tests of include/viabot/io/html_replay.hpp: the file is self-contained, its
// embedded data give back the run's values bit for bit, nothing in a name can
// end the data element, the size budgets thin as documented, the options
// are validated, and the folder entry point writes atomically where told.
// The page itself is tested in Chromium by replay_browser_test.mjs.
#include "viabot/io/html_replay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "io/test_output_support.hpp"
#include "support/test_seed.hpp"
#include "viabot/io/output_writer.hpp"

namespace viabot {
namespace {

constexpr std::string_view kDataOpen = "<script type=\"application/json\" id=\"viabot-data\">";

// A double in [lo, hi) from the engine's raw output (53 bits).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// The data element's text.
std::string data_text(const std::string& html) {
  const auto open = html.find(kDataOpen);
  EXPECT_NE(open, std::string::npos);
  const auto begin = open + kDataOpen.size();
  const auto end = html.find("</script>", begin);
  EXPECT_NE(end, std::string::npos);
  return html.substr(begin, end - begin);
}
nlohmann::json data_of(const std::string& html) { return nlohmann::json::parse(data_text(html)); }

// "r0", "r1", … (appended, not `"r" + …`, which trips GCC 12's -Wrestrict).
std::string robot_name(int r) {
  std::string name = "r";
  name += std::to_string(r);
  return name;
}

// `robots` robots with `samples` rows each, random poses, modes and two behaviors.
RunOutput random_run(std::uint64_t seed, int robots, int samples) {
  std::mt19937_64 rng(viabot::test_support::test_seed(seed));
  RunOutput run;
  for (int k = 0; k < samples; ++k) {
    for (int r = 0; r < robots; ++r) {
      TrajectoryRow row;
      row.t = 0.01 * k;
      row.robot = robot_name(r);
      row.x = uniform(rng, -3, 3);
      row.y = uniform(rng, -3, 3);
      row.theta = uniform(rng, -3.2, 3.2);
      row.v = uniform(rng, 0, 1);
      row.w = uniform(rng, -1, 1);
      row.mode = rng() % 2 == 0 ? TrajectoryRow::Mode::kViable : TrajectoryRow::Mode::kNotViable;
      row.behavior = std::string(rng() % 3 == 0 ? "b" : "a");
      run.trajectory.push_back(row);
    }
  }
  SetSnapshot s;
  s.robot = "r0";
  s.behavior = "a";
  s.vertices = {Vector2(uniform(rng, -1, 0), -1), Vector2(1, uniform(rng, -1, 0)), Vector2(0, 1)};
  run.sets.push_back(s);
  s.role = SetRole::kHard;
  s.unbounded = true;
  s.clip = {-5, -5, 5, 5};
  s.vertices = {Vector2(-5, -5), Vector2(5, -5), Vector2(5, uniform(rng, 0, 1)), Vector2(-5, 0.5)};
  run.sets.push_back(s);
  run.events.push_back({0.5, "r0", "enter", "a"});
  run.events.push_back({0.25, "r1", "leave", "quoted \"detail\", with comma"});
  run.scene.point_obstacles.push_back({Vector2(0.5, 0.25), 0.05});
  run.scene.routes.push_back({"r1", {Vector2(0, 0), Vector2(1, 1)}, true, 0.2});
  IntruderTrack intruder;
  intruder.name = "intruder";
  intruder.path = {{0.0, Vector2(1, 1)}, {1.0, Vector2(2, 1)}};
  intruder.estimates = {{0.5, Vector2(1.4, 1.1), 0.1}};
  run.scene.intruders.push_back(intruder);
  run.scene.formation_links.push_back({"r0", "r1"});
  return run;
}

TEST(HtmlReplay, IsOneSelfContainedFile) {
  const std::string html = render_html_replay(random_run(1, 2, 50));
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_CONTAINS(html, "default-src 'none'");  // the browser itself forbids any load
  // Nothing that could fetch: no external script, style sheet, image, font or link.
  for (const char* word : {"src=", "href=", "url(", "@import", "<link", "<iframe", "fetch(", "XMLHttpRequest"})
    EXPECT_EQ(html.find(word), std::string::npos) << word;
  EXPECT_EQ(html.find("{{VIABOT_"), std::string::npos) << "a placeholder was left in the page";
  EXPECT_CONTAINS(html, "window.viabotReplay");
  std::size_t scripts = 0;
  for (auto p = html.find("<script"); p != std::string::npos; p = html.find("<script", p + 1)) ++scripts;
  EXPECT_EQ(scripts, 2u);  // the data and the page's script
}

TEST(HtmlReplay, DataGiveBackTheRunBitForBit) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const RunOutput run = random_run(seed, 3, 40);
    const auto data = data_of(render_html_replay(run));
    EXPECT_EQ(data["format"], "viabot-replay");
    EXPECT_EQ(data["version"], 1);
    ASSERT_EQ(data["robots"].size(), 3u);
    EXPECT_EQ(data["sampling"]["stride"], 1);
    EXPECT_EQ(data["sampling"]["rows_kept"], run.trajectory.size());
    for (int r = 0; r < 3; ++r) {
      const auto& jr = data["robots"][static_cast<std::size_t>(r)];
      EXPECT_EQ(jr["name"], robot_name(r));
      ASSERT_EQ(jr["t"].size(), 40u);
      for (std::size_t k = 0; k < 40; ++k) {
        const TrajectoryRow& row = run.trajectory[3 * k + static_cast<std::size_t>(r)];
        EXPECT_EQ(bits(jr["t"][k].get<double>()), bits(row.t));
        EXPECT_EQ(bits(jr["x"][k].get<double>()), bits(row.x));
        EXPECT_EQ(bits(jr["y"][k].get<double>()), bits(row.y));
        EXPECT_EQ(bits(jr["theta"][k].get<double>()), bits(row.theta));
        EXPECT_EQ(jr["mode"][k], row.mode == TrajectoryRow::Mode::kViable ? 0 : 1);
        EXPECT_EQ(jr["behaviors"][jr["behavior"][k].get<std::size_t>()], row.behavior);
      }
    }
    ASSERT_EQ(data["sets"].size(), 2u);
    const auto& hard = data["sets"][1];
    EXPECT_EQ(hard["role"], "hard");
    EXPECT_EQ(hard["unbounded"], true);
    EXPECT_EQ(hard["clip"], nlohmann::json({-5.0, -5.0, 5.0, 5.0}));
    ASSERT_EQ(hard["vertices"][0].size(), 4u);
    EXPECT_EQ(bits(hard["vertices"][0][2][1].get<double>()), bits(run.sets[1].vertices[2].y()));
    // Events in time order; the scene as sets.json writes it.
    ASSERT_EQ(data["events"].size(), 2u);
    EXPECT_EQ(data["events"][0], nlohmann::json({0.25, "r1", "leave", "quoted \"detail\", with comma"}));
    EXPECT_EQ(data["scene"]["point_obstacles"][0]["safety_distance"], 0.05);
    EXPECT_EQ(data["scene"]["intruders"][0]["estimates"][0], nlohmann::json({0.5, 1.4, 1.1, 0.1}));
    EXPECT_EQ(data["scene"]["formation_links"][0]["follower"], "r1");
    EXPECT_EQ(data["time"], nlohmann::json({0.0, 1.0}));  // the intruder's path reaches t = 1
  }
}

TEST(HtmlReplay, NoNameCanEndTheDataElement) {
  RunOutput run = random_run(2, 1, 3);
  const std::string evil = "</script><script>alert(1)</script><!--";
  for (auto& row : run.trajectory) row.robot = evil;
  run.events[0].detail = "</SCRIPT> & <!-- -->";
  ReplayOptions options;
  options.title = "a <b>title</b> & \"more\"";
  const std::string html = render_html_replay(run, options);
  const std::string text = data_text(html);
  EXPECT_EQ(text.find('<'), std::string::npos);
  const auto data = nlohmann::json::parse(text);
  EXPECT_EQ(data["robots"][0]["name"], evil);
  EXPECT_EQ(data["events"][1][3], "</SCRIPT> & <!-- -->");
  EXPECT_EQ(data["title"], options.title);
  EXPECT_CONTAINS(html, "<title>a &lt;b&gt;title&lt;/b&gt; &amp; &quot;more&quot; · viabot replay</title>");
}

TEST(HtmlReplay, TitleComesFromTheOptionsThenTheSummary) {
  RunOutput run = random_run(3, 1, 3);
  EXPECT_EQ(data_of(render_html_replay(run))["title"], "viabot replay");
  run.summary = nlohmann::json{{"scenario", "s.yaml"}};
  EXPECT_EQ(data_of(render_html_replay(run))["title"], "s.yaml");
  (*run.summary)["title"] = "Fig. 6";
  EXPECT_EQ(data_of(render_html_replay(run))["title"], "Fig. 6");
  ReplayOptions options;
  options.title = "mine";
  EXPECT_EQ(data_of(render_html_replay(run, options))["title"], "mine");
}

// Kept indices of n samples at stride k: 0, k, 2k, … and n − 1.
std::vector<std::size_t> kept(std::size_t n, std::size_t k) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < n; ++i)
    if (i % k == 0 || i + 1 == n) out.push_back(i);
  return out;
}

TEST(HtmlReplay, LongTrajectoriesAreThinnedToTheBudgetWithExactSamples) {
  std::mt19937_64 rng(viabot::test_support::test_seed(77));
  for (int c = 0; c < 8; ++c) {
    const int robots = 1 + static_cast<int>(rng() % 4);
    const int samples = 50 + static_cast<int>(rng() % 400);
    const auto budget = static_cast<std::int64_t>(2 * robots + rng() % static_cast<std::uint64_t>(robots * samples));
    SCOPED_TRACE("case " + std::to_string(c) + ": " + std::to_string(robots) + " robots x " +
                 std::to_string(samples) + ", budget " + std::to_string(budget));
    const RunOutput run = random_run(1000 + static_cast<std::uint64_t>(c), robots, samples);
    ReplayOptions options;
    options.max_points = budget;
    const auto data = data_of(render_html_replay(run, options));
    const auto stride = data["sampling"]["stride"].get<std::size_t>();
    const auto n = static_cast<std::size_t>(samples);
    const auto r = static_cast<std::size_t>(robots);
    EXPECT_LE(data["sampling"]["rows_kept"].get<std::int64_t>(), budget);
    EXPECT_EQ(data["sampling"]["rows"], r * n);
    EXPECT_EQ(data["sampling"]["rows_kept"], r * kept(n, stride).size());
    // The smallest stride that fits (or the last resort, first and last only).
    if (stride > 1 && stride < n) {
      EXPECT_GT(r * kept(n, stride - 1).size(), static_cast<std::size_t>(budget));
    }
    for (std::size_t j = 0; j < r; ++j) {
      const auto& jr = data["robots"][j];
      const auto idx = kept(n, stride);
      ASSERT_EQ(jr["x"].size(), idx.size());
      for (std::size_t m = 0; m < idx.size(); ++m) {
        const TrajectoryRow& row = run.trajectory[idx[m] * r + j];
        ASSERT_EQ(bits(jr["t"][m].get<double>()), bits(row.t));
        ASSERT_EQ(bits(jr["x"][m].get<double>()), bits(row.x));
        ASSERT_EQ(bits(jr["y"][m].get<double>()), bits(row.y));
        ASSERT_EQ(bits(jr["theta"][m].get<double>()), bits(row.theta));
      }
    }
  }
}

TEST(HtmlReplay, MovingSetsAreThinnedKeepingFirstAndLast) {
  RunOutput run = random_run(4, 1, 10);
  run.sets.clear();
  for (int k = 0; k < 500; ++k) {
    SetSnapshot s;
    s.robot = "r0";
    s.behavior = std::string("a");
    s.t = 0.1 * k;
    for (int v = 0; v < 8; ++v) s.vertices.emplace_back(k + std::cos(v), std::sin(v));
    run.sets.push_back(s);
  }
  ReplayOptions options;
  options.max_set_vertices = 800;  // 100 snapshots of 8
  const auto data = data_of(render_html_replay(run, options));
  const auto& set = data["sets"][0];
  EXPECT_EQ(data["sampling"]["set_vertices"], 4000);
  EXPECT_LE(data["sampling"]["set_vertices_kept"].get<int>(), 800);
  EXPECT_EQ(data["sampling"]["set_stride"], 6);  // 5 would keep 100 + the last = 808 vertices
  EXPECT_EQ(set["t"].front(), 0.0);
  EXPECT_EQ(set["t"].back(), run.sets.back().t);
  EXPECT_EQ(set["vertices"].back()[0][0], run.sets.back().vertices[0].x());
  options.max_set_vertices = 0;  // even then: the first and the last snapshot
  EXPECT_EQ(data_of(render_html_replay(run, options))["sets"][0]["t"].size(), 2u);
}

TEST(HtmlReplay, EventsBeyondTheBudgetAreDroppedLatestFirst) {
  RunOutput run = random_run(5, 1, 10);
  ReplayOptions options;
  options.max_events = 1;
  const auto data = data_of(render_html_replay(run, options));
  ASSERT_EQ(data["events"].size(), 1u);
  EXPECT_EQ(data["events"][0][0], 0.25);
  EXPECT_EQ(data["sampling"]["events"], 2);
  EXPECT_EQ(data["sampling"]["events_kept"], 1);
}

TEST(HtmlReplay, OptionsOutOfRangeAreRefusedByName) {
  const RunOutput run = random_run(6, 3, 10);
  auto message = [&](const ReplayOptions& o) {
    try {
      (void)render_html_replay(run, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ReplayOptions o;
  o.max_points = 1;
  EXPECT_EQ(message(o), "replay option max_points = 1 is out of range; allowed: 2 to 100000000");
  o = {};
  o.max_events = -1;
  EXPECT_EQ(message(o), "replay option max_events = -1 is out of range; allowed: 0 to 100000000");
  o = {};
  o.max_set_vertices = 100000001;
  EXPECT_EQ(message(o), "replay option max_set_vertices = 100000001 is out of range; allowed: 0 to 100000000");
  o = {};
  o.max_points = 5;
  EXPECT_EQ(message(o),
            "replay: max_points 5 cannot hold the first and last sample of each of the run's 3 robots; allowed: at "
            "least 6");
}

TEST(HtmlReplay, SameRunSameBytes) {
  const RunOutput run = random_run(7, 2, 30);
  EXPECT_EQ(render_html_replay(run), render_html_replay(run));
}

class HtmlReplayFolder : public viabot::testing::ScratchDir {
 protected:
  // A complete run folder as `viabot run` leaves it.
  std::filesystem::path make_run(const std::string& name) {
    const auto dir = root_ / name;
    const RunOutput run = random_run(8, 2, 20);
    OutputDirectory out = OutputDirectory::create(dir);
    TrajectoryWriter t = out.open_trajectory();
    for (const auto& row : run.trajectory) t.write(row);
    t.close();
    EventWriter e = out.open_events();
    for (const auto& row : run.events) e.write(row);
    e.close();
    out.write_sets(run.sets, run.scene);
    out.write_summary({{"title", "folder run"}});
    return dir;
  }
};

TEST_F(HtmlReplayFolder, WritesReplayHtmlIntoTheFolder) {
  const auto dir = make_run("run");
  EXPECT_EQ(replay_output_directory(dir), dir / "replay.html");
  const std::string html = slurp(dir / "replay.html");
  EXPECT_EQ(data_of(html)["title"], "folder run");
  EXPECT_EQ(data_of(html)["robots"].size(), 2u);
  // Atomic: no temporary is left behind.
  for (const auto& name : listing(dir)) EXPECT_EQ(name.find("viabot-tmp"), std::string::npos) << name;
  // The same as rendering what the folder holds.
  EXPECT_EQ(html, render_html_replay(read_output_directory(dir), ReplayOptions{.title = "folder run"}));
}

TEST_F(HtmlReplayFolder, WritesElsewhereWhenAsked) {
  const auto dir = make_run("run");
  const auto out = root_ / "elsewhere.html";
  EXPECT_EQ(replay_output_directory(dir, {}, false, out), out);
  EXPECT_EQ(slurp(out), render_html_replay(read_output_directory(dir), ReplayOptions{.title = "folder run"}));
  EXPECT_FALSE(std::filesystem::exists(dir / "replay.html"));
  try {
    replay_output_directory(dir, {}, false, root_ / "missing" / "r.html");
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_CONTAINS(e.what(), "does not exist");
    EXPECT_CONTAINS(e.what(), "missing");
  }
}

// A file of the --out name that is not a replay viabot wrote is the user's:
// it is refused, byte for byte untouched, unless forced; a replay is simply
// written again.
TEST_F(HtmlReplayFolder, ReplacesOnlyAReplayItWroteUnlessForced) {
  const auto dir = make_run("run");
  const auto out = root_ / "notes.html";
  {
    std::ofstream(out) << "<html><head><title>my notes</title></head></html>\n";
  }
  const std::string mine = slurp(out);
  try {
    replay_output_directory(dir, {}, false, out);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_CONTAINS(e.what(), "notes.html");
    EXPECT_CONTAINS(e.what(), "is not a replay viabot wrote");
    EXPECT_CONTAINS(e.what(), "--force");
  }
  EXPECT_EQ(slurp(out), mine);
  const std::string replay = render_html_replay(read_output_directory(dir), ReplayOptions{.title = "folder run"});
  EXPECT_EQ(replay_output_directory(dir, {}, /*force=*/true, out), out);
  EXPECT_EQ(slurp(out), replay);
  // Now it is a replay: written again without --force.
  { std::ofstream(out, std::ios::app) << "<!-- edited -->"; }
  EXPECT_EQ(replay_output_directory(dir, {}, false, out), out);
  EXPECT_EQ(slurp(out), replay);
  // A folder of that name is not a file to write.
  std::filesystem::create_directory(root_ / "a_folder");
  try {
    replay_output_directory(dir, {}, true, root_ / "a_folder");
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_CONTAINS(e.what(), "is a folder");
  }
}

TEST_F(HtmlReplayFolder, RefusesAFolderViabotDidNotMake) {
  const auto dir = make_run("run");
  std::filesystem::remove(dir / std::string(OutputDirectory::kMarkerName));
  try {
    replay_output_directory(dir);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_CONTAINS(e.what(), "was not made by viabot");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "replay.html"));
  EXPECT_EQ(replay_output_directory(dir, {}, /*force=*/true), dir / "replay.html");
}

}  // namespace
}  // namespace viabot
