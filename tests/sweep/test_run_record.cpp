#include "viabot/sweep/run_record.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <random>

#include "support/test_seed.hpp"
#include "sweep/sweep_test_support.hpp"

namespace viabot::sweep {
namespace {

double raw_double(std::mt19937_64& rng) {
  // Any finite bit pattern, so the round trip is tested on every exponent.
  for (;;) {
    const double d = std::bit_cast<double>(rng());
    if (std::isfinite(d)) return d;
  }
}

TEST(RunRecord, LogLineRoundTripsBitForBit) {
  std::mt19937_64 rng(viabot::test_support::test_seed(20240607));
  for (int i = 0; i < 300; ++i) {
    SCOPED_TRACE(i);
    RunRecord r;
    r.index = static_cast<std::int64_t>(rng() >> 2);
    r.seed = rng();
    r.values = {"0.5", "a,b", "tab\there", "new\nline", "\"q\"", "é"};
    r.completed = (rng() & 1) != 0;
    r.message = r.completed ? "" : "file:1:2: bad \t value\n";
    r.viability_violations = static_cast<std::int64_t>(rng() % 1000);
    r.hard_violations = static_cast<std::int64_t>(rng() % 10);
    if (rng() & 1) r.min_clearance = raw_double(rng);
    if (rng() & 1) r.time_to_enter = raw_double(rng);
    r.stuck_events = static_cast<std::int64_t>(rng() % 5);
    r.deadlock_events = static_cast<std::int64_t>(rng() % 5);
    if (rng() & 1) r.min_robot_distance = raw_double(rng);
    if (rng() & 1) r.collision = (rng() & 1) != 0;
    const auto line = to_log_line(r);
    ASSERT_EQ(line.back(), '\n');
    EXPECT_EQ(line.find('\n'), line.size() - 1);
    const auto back = from_log_line(line);
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(*back, r);
  }
}

TEST(RunRecord, TornOrCorruptLinesAreRejected) {
  RunRecord r;
  r.index = 3;
  r.completed = true;
  r.time_to_enter = 1.25;
  const auto line = to_log_line(r);
  for (std::size_t cut = 0; cut + 1 < line.size(); ++cut) {
    SCOPED_TRACE(cut);
    EXPECT_FALSE(from_log_line(std::string_view(line).substr(0, cut)).has_value());
  }
  std::string flipped = line;
  flipped[10] = flipped[10] == '1' ? '2' : '1';
  EXPECT_FALSE(from_log_line(flipped).has_value());
  EXPECT_FALSE(from_log_line("{}\t0000000000000000\n").has_value());
}

TEST(RunRecord, Fig4RunCompletesAndEnters) {
  const auto spec = parse_sweep(testing::small_sweep(3), "s.yaml", testing::slurp(testing::fig4_path()),
                                "fig4_elliptic.yaml", VIABOT_SCENARIOS_DIR "/paper");
  const auto r = evaluate_run(spec, 0);
  EXPECT_TRUE(r.completed) << r.message;
  EXPECT_EQ(r.index, 0);
  EXPECT_EQ(r.seed, run_seed(5, 0));
  EXPECT_EQ(r.values, draw_parameters(spec, 0));
  EXPECT_EQ(r.viability_violations, 0);
  EXPECT_FALSE(r.min_clearance.has_value());       // no obstacles
  EXPECT_FALSE(r.min_robot_distance.has_value());  // one robot
  EXPECT_FALSE(r.collision.has_value());           // no avoid_robots
  EXPECT_EQ(evaluate_run(spec, 0), r);             // a pure function of the index
}

TEST(RunRecord, InvalidDrawIsAFailedRecordWithTheLoadersMessage) {
  const auto spec = parse_sweep(
      "scenario: x\nruns: 2\nfixed: {duration: 2}\nparameters:\n  sets.arena.polygon.radius: {uniform: [-2, -1]}\n",
      "s.yaml", testing::slurp(testing::fig4_path()), "fig4_elliptic.yaml", VIABOT_SCENARIOS_DIR "/paper");
  const auto r = evaluate_run(spec, 1);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.message.rfind("fig4_elliptic.yaml [run 1]:", 0), 0u) << r.message;
  EXPECT_NE(r.message.find("radius"), std::string::npos) << r.message;
  EXPECT_EQ(r.values, draw_parameters(spec, 1));
}

TEST(RunRecord, EmptyCompositionIsAFailedRecord) {
  // The two behaviors' sets, of radius 0.3, 2 m apart: Def. 6's
  // intersection is empty.
  const auto spec = load_sweep_file(VIABOT_SCENARIOS_DIR "/sweeps/fig4_fragile.yaml");
  auto s = spec;
  s.parameters.erase(s.parameters.begin());  // keep the radius at 0.3
  s.fixed.push_back({"sets.shifted.polygon.center[0]", parse_key_path("sets.shifted.polygon.center[0]"), "2"});
  s.parameters.erase(s.parameters.begin());  // the centre is now fixed
  const auto r = evaluate_run(s, 0);
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.message.find("compose"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace viabot::sweep
