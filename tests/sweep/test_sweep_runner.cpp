#include "viabot/sweep/sweep_runner.hpp"

#include <gtest/gtest.h>

#include "sweep/sweep_test_support.hpp"
#include "viabot/io/output_error.hpp"
#include "viabot/io/output_writer.hpp"

namespace viabot::sweep {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::slurp;

constexpr int kRuns = 12;

struct Outputs {
  std::string csv, summary;
};
Outputs outputs(const fs::path& dir) { return {slurp(dir / "runs.csv"), slurp(dir / "summary.json")}; }

class SweepRunner : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    testing::write_text(root_ / "sweep.yaml", testing::small_sweep(kRuns));
    spec_ = load_sweep_file(root_ / "sweep.yaml");
  }
  SweepResult run(const std::string& out, int threads = 1, ShardInfo shard = {}, std::int64_t max_new = -1) {
    SweepOptions o;
    o.threads = threads;
    o.shard = shard;
    o.max_new_runs = max_new;
    return run_sweep(spec_, root_ / out, o);
  }
  fs::path root_;
  SweepSpec spec_;
};

TEST_F(SweepRunner, ThreadsAndMergedShardsGiveTheSameBytes) {
  const auto one = run("t1", 1);
  EXPECT_TRUE(one.complete);
  EXPECT_EQ(one.runs_executed, kRuns);
  const auto a = outputs(root_ / "t1");
  ASSERT_FALSE(a.csv.empty());
  EXPECT_EQ(std::count(a.csv.begin(), a.csv.end(), '\n'), kRuns + 1);
  EXPECT_TRUE(fs::exists(root_ / "t1" / "hist_time_to_enter.png"));

  run("t2", 2);
  const auto b = outputs(root_ / "t2");
  EXPECT_EQ(b.csv, a.csv);
  EXPECT_EQ(b.summary, a.summary);

  std::vector<fs::path> shards;
  for (int i = 0; i < 4; ++i) {
    const auto r = run("shard" + std::to_string(i), 1 + i % 2, {i, 4});
    EXPECT_EQ(r.runs_in_shard, 3);
    EXPECT_TRUE(r.complete);
    shards.push_back(root_ / ("shard" + std::to_string(i)));
  }
  EXPECT_NE(outputs(shards[1]).csv, a.csv);  // a shard holds only its runs
  merge_sweeps(shards, root_ / "merged", false);
  const auto m = outputs(root_ / "merged");
  EXPECT_EQ(m.csv, a.csv);
  EXPECT_EQ(m.summary, a.summary);
}

TEST_F(SweepRunner, InterruptedSweepResumesWithoutRedoingRuns) {
  run("full");
  const auto expected = outputs(root_ / "full");

  const auto first = run("resumed", 2, {}, 5);
  EXPECT_FALSE(first.complete);
  EXPECT_EQ(first.runs_executed, 5);
  EXPECT_FALSE(fs::exists(root_ / "resumed" / "summary.json"));
  EXPECT_FALSE(fs::exists(root_ / "resumed" / "runs.csv"));

  // A kill in the middle of a write leaves a torn last line.
  {
    std::ofstream log(root_ / "resumed" / "runs.log", std::ios::app | std::ios::binary);
    log << "{\"index\":7,\"seed\":1";
  }
  const auto second = run("resumed", 1, {}, 4);
  EXPECT_EQ(second.runs_reused, 5);
  EXPECT_EQ(second.runs_executed, 4);
  const auto third = run("resumed", 2);
  EXPECT_EQ(third.runs_reused, 9);
  EXPECT_EQ(third.runs_executed, kRuns - 9);
  EXPECT_TRUE(third.complete);
  const auto got = outputs(root_ / "resumed");
  EXPECT_EQ(got.csv, expected.csv);
  EXPECT_EQ(got.summary, expected.summary);
  // The log holds each run once: header + 12 records.
  const auto log = slurp(root_ / "resumed" / "runs.log");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), kRuns + 1);

  // A finished folder: nothing to redo, the same bytes.
  const auto again = run("resumed", 2);
  EXPECT_EQ(again.runs_executed, 0);
  EXPECT_EQ(again.runs_reused, kRuns);
  EXPECT_EQ(outputs(root_ / "resumed").summary, expected.summary);
}

TEST_F(SweepRunner, AnotherSweepsFolderIsRefusedUnlessForced) {
  run("a", 1, {}, 2);
  testing::write_text(root_ / "other.yaml", testing::small_sweep(kRuns, 99));
  const auto other = load_sweep_file(root_ / "other.yaml");
  try {
    run_sweep(other, root_ / "a", {});
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds another sweep's runs (sweep.yaml on fig4_elliptic.yaml, shard 0 of 1)"),
              std::string::npos)
        << e.what();
  }
  // Another shard of the same sweep is another sweep folder too.
  EXPECT_THROW(run("a", 1, {1, 2}), OutputError);
  SweepOptions forced;
  forced.force = true;
  const auto r = run_sweep(other, root_ / "a", forced);
  EXPECT_EQ(r.runs_reused, 0);
  EXPECT_TRUE(r.complete);
}

TEST_F(SweepRunner, ARunsFolderIsNoSweepsAndAResumeDeletesOnlyWhatTheSweepWrote) {
  // Before, a sweep and a run wrote the same marker, and a sweep (or a
  // merge) into a run's folder deleted the run's files without a word.
  const fs::path run_dir = root_ / "run";
  {
    auto dir = OutputDirectory::create(run_dir);
    dir.write_file("trajectory.csv", "the run's");
    dir.write_summary(nlohmann::json::object());
  }
  try {
    run("run");
    FAIL() << "a sweep took a run's folder";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds the output of a viabot run (trajectory.csv, summary.json), not of a "
                                         "sweep"),
              std::string::npos)
        << e.what();
  }
  run("s", 1, {}, kRuns);
  const std::vector<fs::path> shard = {root_ / "s"};
  EXPECT_THROW(merge_sweeps(shard, run_dir, false), OutputError);
  EXPECT_EQ(slurp(run_dir / "trajectory.csv"), "the run's");
  EXPECT_TRUE(fs::exists(run_dir / "summary.json"));
  // A resume keeps the log and a user's files, even one named like a plot
  // (before, every hist_*.png in the folder was deleted).
  run("part", 1, {}, 3);
  testing::write_text(root_ / "part" / "hist_mine.png", "the user's");
  testing::write_text(root_ / "part" / "notes.txt", "the user's");
  const auto resumed = run("part");
  EXPECT_EQ(resumed.runs_reused, 3);
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(slurp(root_ / "part" / "hist_mine.png"), "the user's");
  EXPECT_EQ(slurp(root_ / "part" / "notes.txt"), "the user's");
  EXPECT_EQ(outputs(root_ / "part").summary, outputs(root_ / "s").summary);
}

TEST_F(SweepRunner, MergeRefusesMissingRunsAndOtherSweeps) {
  for (int i = 0; i < 3; ++i) run("s" + std::to_string(i), 1, {i, 4});
  const std::vector<fs::path> three = {root_ / "s0", root_ / "s1", root_ / "s2"};
  try {
    merge_sweeps(three, root_ / "m", false);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hold 9 of 12 runs (run 3 is missing"), std::string::npos) << e.what();
  }
  testing::write_text(root_ / "other.yaml", testing::small_sweep(kRuns, 99));
  SweepOptions o;
  o.shard = {3, 4};
  run_sweep(load_sweep_file(root_ / "other.yaml"), root_ / "s3", o);
  const std::vector<fs::path> four = {root_ / "s0", root_ / "s1", root_ / "s2", root_ / "s3"};
  EXPECT_THROW(merge_sweeps(four, root_ / "m", false), InputError);
  // One folder given twice, under two spellings, is named as such (it read
  // as runs missing).
  const std::vector<fs::path> twice = {root_ / "s0", root_ / "s1", root_ / "s2", root_ / "." / "s1"};
  try {
    merge_sweeps(twice, root_ / "m", false);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "sweep merge: " + (root_ / "." / "s1").string() + " and " +
                                         (root_ / "s1").string() + " are the same folder; give each shard's folder once");
  }
  EXPECT_FALSE(fs::exists(root_ / "m"));
}

TEST_F(SweepRunner, FragileSweepRecordsFailuresPerRunAndCountsThem) {
  const auto fragile = load_sweep_file(VIABOT_SCENARIOS_DIR "/sweeps/fig4_fragile.yaml");
  SweepOptions o;
  o.threads = 2;
  const auto r = run_sweep(fragile, root_ / "fragile", o);
  ASSERT_TRUE(r.complete);
  const auto csv = slurp(root_ / "fragile" / "runs.csv");
  std::int64_t failed_rows = 0, completed_rows = 0;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    if (line.find(",failed,") != std::string::npos) {
      ++failed_rows;
      EXPECT_NE(line.find("fig4_two_sets.yaml [run "), std::string::npos) << line;
    } else {
      ASSERT_NE(line.find(",completed,"), std::string::npos) << line;
      ++completed_rows;
    }
  }
  EXPECT_GT(failed_rows, 0);
  EXPECT_GT(completed_rows, 0);
  EXPECT_EQ(failed_rows + completed_rows, fragile.runs);
  EXPECT_EQ(r.summary["runs_failed"], failed_rows);
  EXPECT_EQ(r.summary["outcomes"]["failed"]["count"], failed_rows);
  EXPECT_EQ(r.summary["failures"].size(), static_cast<std::size_t>(failed_rows));
  // Both kinds of fault occur: an invalid radius and an empty composition.
  EXPECT_NE(csv.find("radius"), std::string::npos);
  EXPECT_NE(csv.find("compose"), std::string::npos);
}

TEST_F(SweepRunner, ReplayReproducesTheRecordWithFullOutputs) {
  run("sweep");
  const auto contents = read_sweep_folder(root_ / "sweep");
  ASSERT_EQ(contents.records.size(), static_cast<std::size_t>(kRuns));
  RunRequest request;
  request.out = root_ / "replay";
  request.plot = true;
  const auto result = replay_run(root_ / "sweep", 4, request);
  EXPECT_TRUE(fs::exists(root_ / "replay" / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(root_ / "replay" / "plot.png"));
  EXPECT_TRUE(fs::exists(root_ / "replay" / "summary.json"));
  const auto& record = contents.records.at(4);
  ASSERT_EQ(result.stats.robots.size(), 1u);
  EXPECT_EQ(result.stats.robots[0].viability_violations, record.viability_violations);
  EXPECT_EQ(result.stats.robots[0].time_to_enter, record.time_to_enter);
  EXPECT_THROW(replay_run(root_ / "sweep", kRuns, request), InputError);
}

TEST(SweepOptions, BadOptionsAreRefused) {
  SweepOptions o;
  o.threads = 0;
  EXPECT_THROW(o.validate(), InputError);
  o.threads = 1;
  o.shard = {4, 4};
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "sweep: --shard-index must be in [0, shard-count) and --shard-count >= 1 (got index 4, count 4)");
  }
}

}  // namespace
}  // namespace viabot::sweep
