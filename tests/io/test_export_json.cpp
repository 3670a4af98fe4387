#include "viabot/io/export_json.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "test_export_support.hpp"

namespace viabot {
namespace {

namespace fs = std::filesystem;
using testing::same_bits;

class ExportJson : public testing::ScratchDir {};

// Every row of `rows`, regrouped per robot, is in `doc` bit for bit; nothing
// else is.
void expect_trajectory_equal(const nlohmann::json& doc, const std::vector<TrajectoryRow>& rows) {
  ASSERT_EQ(doc.at("format"), "viabot-trace");
  ASSERT_EQ(doc.at("version"), 1);
  const auto& robots = doc.at("robots");
  std::map<std::string, std::size_t> next;  // robot name -> rows seen
  std::vector<std::string> order;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    const TrajectoryRow& r = rows[i];
    if (!next.contains(r.robot)) order.push_back(r.robot);
    const std::size_t k = static_cast<std::size_t>(std::find(order.begin(), order.end(), r.robot) - order.begin());
    ASSERT_LT(k, robots.size());
    const auto& c = robots[k];
    ASSERT_EQ(c.at("name").get<std::string>(), r.robot);
    const std::size_t j = next[r.robot]++;
    ASSERT_LT(j, c.at("t").size());
    EXPECT_TRUE(same_bits(c["t"][j].get<double>(), r.t));
    EXPECT_TRUE(same_bits(c["x"][j].get<double>(), r.x));
    EXPECT_TRUE(same_bits(c["y"][j].get<double>(), r.y));
    EXPECT_TRUE(same_bits(c["theta"][j].get<double>(), r.theta));
    EXPECT_TRUE(same_bits(c["v"][j].get<double>(), r.v));
    EXPECT_TRUE(same_bits(c["w"][j].get<double>(), r.w));
    EXPECT_EQ(c["mode"][j].get<std::string>(), to_string(r.mode));
    EXPECT_EQ(c["behavior"][j].get<std::string>(), r.behavior);
  }
  ASSERT_EQ(robots.size(), order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto& c = robots[k];
    EXPECT_EQ(c.at("samples").get<std::size_t>(), next[order[k]]);
    for (const char* key : {"t", "x", "y", "theta", "v", "w", "mode", "behavior"})
      EXPECT_EQ(c.at(key).size(), next[order[k]]) << key;
  }
}

void expect_events_and_sets_equal(const nlohmann::json& doc, const RunOutput& run) {
  const auto& events = doc.at("events");
  ASSERT_EQ(events.size(), run.events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    SCOPED_TRACE("event " + std::to_string(i));
    EXPECT_TRUE(same_bits(events[i].at("t").get<double>(), run.events[i].t));
    EXPECT_EQ(events[i].at("robot"), run.events[i].robot);
    EXPECT_EQ(events[i].at("kind"), run.events[i].kind);
    EXPECT_EQ(events[i].at("detail"), run.events[i].detail);
  }
  const auto& sets = doc.at("sets");
  ASSERT_EQ(sets.size(), run.sets.size());
  for (std::size_t i = 0; i < sets.size(); ++i) {
    SCOPED_TRACE("set " + std::to_string(i));
    const SetSnapshot& s = run.sets[i];
    EXPECT_EQ(sets[i].at("robot"), s.robot);
    EXPECT_EQ(sets[i].at("behavior"), s.behavior);
    EXPECT_EQ(sets[i].at("role"), to_string(s.role));
    EXPECT_TRUE(same_bits(sets[i].at("t").get<double>(), s.t));
    EXPECT_EQ(sets[i].at("unbounded").get<bool>(), s.unbounded);
    const auto& v = sets[i].at("vertices");
    ASSERT_EQ(v.size(), s.vertices.size());
    for (std::size_t j = 0; j < v.size(); ++j) {
      EXPECT_TRUE(same_bits(v[j][0].get<double>(), s.vertices[j].x()));
      EXPECT_TRUE(same_bits(v[j][1].get<double>(), s.vertices[j].y()));
    }
  }
}

TEST_F(ExportJson, AwkwardRecordsRoundTripBitForBit) {
  const RunOutput run = testing::awkward_run();
  OutputDirectory dir = OutputDirectory::create(root_ / "out");
  write_trace_json(dir, run);
  const nlohmann::json doc = read_json_file(root_ / "out" / "trajectory.json");
  expect_trajectory_equal(doc, run.trajectory);
  expect_events_and_sets_equal(doc, run);
  EXPECT_EQ(doc.at("robots")[1].at("name"), "f,1 \"é\"");
  EXPECT_EQ(doc.at("scene").at("point_obstacles").size(), 1u);
  // No temporary is left behind.
  EXPECT_EQ(listing(root_ / "out"), (std::vector<std::string>{".viabot-run", "trajectory.json"}));
}

TEST_F(ExportJson, NumbersAreInTheirShortestForm) {
  RunOutput run;
  run.trajectory.push_back(testing::row(0.1, "r", 1.0, -0.0, 5e-324, 1e21, 0.30000000000000004));
  const std::string text = trace_json(run);
  EXPECT_CONTAINS(text, "\"t\": [0.1]");
  EXPECT_CONTAINS(text, "\"x\": [1.0]");
  EXPECT_CONTAINS(text, "\"y\": [-0.0]");
  EXPECT_CONTAINS(text, "\"theta\": [5e-324]");
  EXPECT_CONTAINS(text, "\"v\": [1e+21]");
  EXPECT_CONTAINS(text, "\"w\": [0.30000000000000004]");
  EXPECT_CONTAINS(text, "\"mode\": [\"viable\"]");
}

TEST_F(ExportJson, AnEmptyRunIsAValidDocument) {
  const nlohmann::json doc = nlohmann::json::parse(trace_json(RunOutput{}));
  EXPECT_TRUE(doc.at("robots").empty());
  EXPECT_TRUE(doc.at("events").empty());
  EXPECT_TRUE(doc.at("sets").empty());
}

TEST_F(ExportJson, RefusesNonFiniteNumbersNamingTheRowAndField) {
  RunOutput run;
  run.trajectory.push_back(testing::row(0.0, "r", 0.0, 0.0, 0.0));
  run.trajectory.push_back(testing::row(0.1, "r", 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0));
  try {
    (void)trace_json(run);
    FAIL() << "no exception";
  } catch (const NonFiniteValueError& e) {
    EXPECT_STREQ(e.what(), "trajectory.json: trajectory row 2: field 'y' is NaN; output files hold finite numbers only");
  }
  run.trajectory.pop_back();
  run.events.push_back({std::numeric_limits<double>::infinity(), "r", "k", ""});
  try {
    (void)trace_json(run);
    FAIL() << "no exception";
  } catch (const NonFiniteValueError& e) {
    EXPECT_STREQ(e.what(), "trajectory.json: event 1: field 't' is infinite; output files hold finite numbers only");
  }
}

// End to end: `run_scenario` with formats {"json"}; the JSON equals the CSV
// files written by the same run, bit for bit.
TEST_F(ExportJson, ARunsTraceEqualsItsCsvExactly) {
  const auto result = testing::run_export_scenario(root_ / "run", {"json"});
  const RunOutput csv = read_output_directory(root_ / "run");
  ASSERT_TRUE(csv.summary.has_value());
  ASSERT_GT(csv.trajectory.size(), 100u);
  ASSERT_FALSE(csv.events.empty());
  ASSERT_FALSE(csv.sets.empty());
  const nlohmann::json doc = read_json_file(root_ / "run" / "trajectory.json");
  expect_trajectory_equal(doc, csv.trajectory);
  expect_events_and_sets_equal(doc, csv);
  EXPECT_FALSE(fs::exists(root_ / "run" / "trajectory.mat"));
}

}  // namespace
}  // namespace viabot
