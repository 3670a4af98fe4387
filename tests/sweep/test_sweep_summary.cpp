#include "viabot/sweep/sweep_summary.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sweep/sweep_test_support.hpp"

namespace viabot::sweep {
namespace {

TEST(Wilson, ClosedForms) {
  // k = 0: lo = 0, hi = z²/(n + z²).
  const double z = 1.959963984540054;
  for (std::int64_t n : {1, 10, 100, 10000}) {
    SCOPED_TRACE(n);
    const auto [lo, hi] = wilson_interval(0, n);
    EXPECT_EQ(lo, 0.0);
    EXPECT_NEAR(hi, z * z / (static_cast<double>(n) + z * z), 1e-15);
    const auto [lo2, hi2] = wilson_interval(n, n);  // symmetric: k = n
    EXPECT_NEAR(lo2, 1.0 - hi, 1e-15);
    EXPECT_EQ(hi2, 1.0);
  }
  // A textbook value: 5 of 50 → [0.0435, 0.2136].
  const auto [lo, hi] = wilson_interval(5, 50);
  EXPECT_NEAR(lo, 0.04347, 1e-4);
  EXPECT_NEAR(hi, 0.21360, 1e-4);
}

TEST(Quantile, Type7) {
  const std::vector<double> v = {1, 2, 3, 4, 10};
  EXPECT_EQ(quantile(v, 0.0), 1);
  EXPECT_EQ(quantile(v, 1.0), 10);
  EXPECT_EQ(quantile(v, 0.5), 3);
  EXPECT_EQ(quantile(v, 0.25), 2);
  EXPECT_DOUBLE_EQ(quantile(v, 0.9), 4 + 0.6 * 6);
  const std::vector<double> one = {7};
  EXPECT_EQ(quantile(one, 0.3), 7);
}

SweepSpec two_param_spec() {
  return parse_sweep(
      "scenario: x\nruns: 3\nparameters:\n  robots[0].start[0]: {uniform: [0, 1]}\n  description: {choice: [a, 'b,c']}\n",
      "s.yaml", testing::slurp(testing::fig4_path()), "fig4_elliptic.yaml", ".");
}

TEST(RunsCsv, CompletedFailedAndMissingValues) {
  const auto spec = two_param_spec();
  RunRecord ok;
  ok.index = 0;
  ok.seed = 11;
  ok.values = {"0.25", "b,c"};
  ok.completed = true;
  ok.viability_violations = 2;
  ok.time_to_enter = 1.5;
  ok.stuck_events = 1;
  RunRecord bad;
  bad.index = 1;
  bad.seed = 12;
  bad.values = {"0.5", "a"};
  bad.message = "f.yaml:1:2: radius must be > 0, \"got\" -1";
  const std::vector<RunRecord> records = {ok, bad};
  EXPECT_EQ(runs_csv(spec, records),
            "index,seed,robots[0].start[0],description,status,viability_violations,hard_violations,min_clearance,"
            "time_to_enter,stuck_events,deadlock_events,min_robot_distance,collision,message\n"
            "0,11,0.25,\"b,c\",completed,2,0,n/a,1.5,1,0,n/a,n/a,\n"
            "1,12,0.5,a,failed,n/a,n/a,n/a,n/a,n/a,n/a,n/a,n/a,\"f.yaml:1:2: radius must be > 0, \"\"got\"\" -1\"\n");
}

TEST(Summary, CountsFailuresAndAggregatesCompletedRuns) {
  const auto spec = two_param_spec();
  std::vector<RunRecord> records;
  for (int k = 0; k < 10; ++k) {
    RunRecord r;
    r.index = k;
    r.values = {"0", "a"};
    r.completed = k % 5 != 0;  // runs 0 and 5 fail
    if (!r.completed) r.message = "bad " + std::to_string(k);
    if (r.completed && k != 9) r.time_to_enter = k;  // run 9 never enters
    if (r.completed) r.stuck_events = k == 3 ? 2 : 0;
    records.push_back(r);
  }
  const auto s = sweep_summary(spec, records, {});
  EXPECT_EQ(s["runs"], 3);
  EXPECT_EQ(s["runs_in_folder"], 10);
  EXPECT_EQ(s["runs_failed"], 2);
  EXPECT_EQ(s["runs_completed"], 8);
  EXPECT_FALSE(s.contains("shard"));
  EXPECT_FALSE(s.contains("completed"));  // OutputDirectory adds it
  EXPECT_EQ(s["outcomes"]["failed"]["count"], 2);
  const auto [lo, hi] = wilson_interval(2, 10);
  EXPECT_EQ(s["outcomes"]["failed"]["wilson95"][0], lo);
  EXPECT_EQ(s["outcomes"]["failed"]["wilson95"][1], hi);
  EXPECT_EQ(s["outcomes"]["never_entered"]["count"], 1);
  EXPECT_EQ(s["outcomes"]["never_entered"]["of"], 8);
  EXPECT_EQ(s["outcomes"]["stuck"]["count"], 1);
  EXPECT_EQ(s["outcomes"]["collision"]["of"], 0);
  EXPECT_TRUE(s["outcomes"]["collision"]["rate"].is_null());
  // time_to_enter over 1,2,3,4,6,7,8.
  const auto& t = s["metrics"]["time_to_enter"];
  EXPECT_EQ(t["count"], 7);
  EXPECT_EQ(t["mean"], 31.0 / 7.0);
  EXPECT_EQ(t["median"], 4.0);
  EXPECT_EQ(t["min"], 1.0);
  EXPECT_EQ(t["max"], 8.0);
  EXPECT_EQ(s["metrics"]["min_clearance"]["count"], 0);
  EXPECT_FALSE(s["metrics"]["min_clearance"].contains("mean"));
  ASSERT_EQ(s["failures"].size(), 2u);
  EXPECT_EQ(s["failures"][1]["index"], 5);
  EXPECT_EQ(s["failures"][1]["message"], "bad 5");
  EXPECT_EQ(sweep_summary(spec, records, {1, 4})["shard"]["count"], 4);
}

}  // namespace
}  // namespace viabot::sweep
