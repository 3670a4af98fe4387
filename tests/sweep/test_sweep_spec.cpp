#include "viabot/sweep/sweep_spec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/test_seed.hpp"
#include "sweep/sweep_test_support.hpp"
#include "viabot/core/counter_rng.hpp"

namespace viabot::sweep {
namespace {

using testing::fig4_path;
using testing::slurp;

SweepSpec parse(const std::string& sweep) {
  return parse_sweep(sweep, "s.yaml", slurp(fig4_path()), "fig4_elliptic.yaml", VIABOT_SCENARIOS_DIR "/paper");
}

std::string error_of(const std::string& sweep) {
  try {
    parse(sweep);
  } catch (const SweepError& e) {
    return e.what();
  }
  return "no error";
}

TEST(KeyPath, NamesAndIndices) {
  const auto s = parse_key_path("robots[0].start[2]");
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].key, "robots");
  EXPECT_EQ(s[1].index, 0);
  EXPECT_EQ(s[2].key, "start");
  EXPECT_EQ(s[3].index, 2);
  EXPECT_EQ(parse_key_path("a.b.c").size(), 3u);
  EXPECT_EQ(parse_key_path("m[1][2]").size(), 3u);
}

TEST(KeyPath, MalformedPathsAreRefused) {
  for (const char* bad : {"", "a.", ".a", "a..b", "a[", "a[x]", "a[-1]", "a[1]b"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parse_key_path(bad), SweepError);
  }
}

TEST(SweepSpec, LoadsTheShippedSweeps) {
  for (const char* name : {"fig4_random_start.yaml", "fig4_fragile.yaml", "fig4_grid.yaml"}) {
    SCOPED_TRACE(name);
    const auto s = load_sweep_file(std::string(VIABOT_SCENARIOS_DIR) + "/sweeps/" + name);
    EXPECT_GE(s.runs, 1);
    EXPECT_NO_THROW(run_scenario_text(s, 0));
  }
  EXPECT_EQ(load_sweep_file(VIABOT_SCENARIOS_DIR "/sweeps/fig4_random_start.yaml").runs, 10000);
}

TEST(SweepSpec, RunSeedIsTheDocumentedCounterFunction) {
  for (std::int64_t k : {0, 1, 7, 123456}) {
    EXPECT_EQ(run_seed(42, k), counter_draw(42, 0, static_cast<std::uint64_t>(k)));
  }
  EXPECT_NE(run_seed(42, 0), run_seed(43, 0));
}

TEST(SweepSpec, UniformDrawIsTheClosedFormOfTheCounter) {
  const auto s = parse(testing::small_sweep(50, 9));
  for (std::int64_t k = 0; k < 50; ++k) {
    SCOPED_TRACE(k);
    const auto v = draw_parameters(s, k);
    const double u = counter_unit(9, 1, static_cast<std::uint64_t>(k));
    EXPECT_EQ(std::stod(v[0]), -0.8 + 1.6 * u);
    double z0 = 0, z1 = 0;
    counter_normal_pair(9, 2, static_cast<std::uint64_t>(k), z0, z1);
    EXPECT_EQ(std::stod(v[1]), 0.3 + 0.2 * z0);
    EXPECT_TRUE(v[2] == "0" || v[2] == "1.5" || v[2] == "3") << v[2];
  }
}

TEST(SweepSpec, DrawsDoNotDependOnTheOrderOfAsking) {
  const auto s = parse(testing::small_sweep(200));
  std::vector<std::vector<std::string>> forward;
  for (std::int64_t k = 0; k < 200; ++k) forward.push_back(draw_parameters(s, k));
  std::mt19937_64 rng(viabot::test_support::test_seed(17));
  for (int i = 0; i < 100; ++i) {
    const auto k = static_cast<std::int64_t>(rng() % 200);
    SCOPED_TRACE(k);
    EXPECT_EQ(draw_parameters(s, k), forward[static_cast<std::size_t>(k)]);
  }
}

TEST(SweepSpec, ChoiceReachesEveryValue) {
  const auto s = parse(testing::small_sweep(300));
  std::set<std::string> seen;
  for (std::int64_t k = 0; k < 300; ++k) seen.insert(draw_parameters(s, k)[2]);
  EXPECT_EQ(seen, (std::set<std::string>{"0", "1.5", "3"}));
}

TEST(SweepSpec, GridsAreCrossedLastFastestWithRepeats) {
  const auto s = parse("scenario: x\nrepeats: 2\nparameters:\n"
                       "  sets.arena.polygon.radius: {grid: [0.2, 0.3, 0.4]}\n"
                       "  robots[0].start[2]: {grid: [0, 1]}\n");
  ASSERT_EQ(s.runs, 12);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"0.2", "0"}, {"0.2", "0"}, {"0.2", "1"}, {"0.2", "1"}, {"0.3", "0"}, {"0.3", "0"},
      {"0.3", "1"}, {"0.3", "1"}, {"0.4", "0"}, {"0.4", "0"}, {"0.4", "1"}, {"0.4", "1"}};
  for (std::int64_t k = 0; k < 12; ++k) {
    const auto v = draw_parameters(s, k);
    EXPECT_EQ(std::make_pair(v[0], v[1]), expected[static_cast<std::size_t>(k)]) << "run " << k;
  }
}

TEST(SweepSpec, RunScenarioCarriesTheDrawsFixedValuesAndSeed) {
  const auto s = parse(testing::small_sweep(5, 3));
  for (std::int64_t k = 0; k < 5; ++k) {
    SCOPED_TRACE(k);
    const auto v = draw_parameters(s, k);
    const auto spec = run_scenario_spec(s, k);
    EXPECT_EQ(spec.duration, 2.0);
    EXPECT_EQ(spec.seed, run_seed(3, k));
    EXPECT_EQ(spec.robots[0].start[0], std::stod(v[0]));
    EXPECT_EQ(spec.robots[0].start[1], std::stod(v[1]));
    EXPECT_EQ(spec.robots[0].start[2], std::stod(v[2]));
    EXPECT_EQ(spec.robots[0].model.index(), 0u);
  }
}

TEST(SweepSpec, InvalidDrawIsAScenarioErrorNamingTheRun) {
  const auto s = parse("scenario: x\nruns: 3\nparameters:\n  sets.arena.polygon.radius: {uniform: [-2, -1]}\n");
  try {
    run_scenario_spec(s, 2);
    FAIL() << "no error";
  } catch (const io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("fig4_elliptic.yaml [run 2]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos) << e.what();
  }
}

TEST(SweepSpec, ErrorsNameTheFileLineAndWhatIsAllowed) {
  EXPECT_EQ(error_of("scenario: x\nparameters: {}\n"), "s.yaml: the sweep has no 'runs' key (an integer in [1, 1000000000])");
  EXPECT_EQ(error_of("scenario: x\nruns: 0\n"), "s.yaml:2:7: runs must be an integer in [1, 1000000000] (got '0')");
  EXPECT_EQ(error_of("scenario: x\nruns: 2\nwhat: 1\n").rfind("s.yaml:3:1: sweep: unknown key 'what'; allowed:", 0),
            0u);
  EXPECT_EQ(error_of("scenario: x\nruns: 2\nparameters:\n  robots[3].start[0]: {uniform: [0, 1]}\n"),
            "s.yaml:4:3: key path 'robots[3].start[0]': index [3] is not in a list of that length");
  EXPECT_EQ(error_of("scenario: x\nruns: 2\nparameters:\n  nope.x: {uniform: [0, 1]}\n"),
            "s.yaml:4:3: key path 'nope.x': the scenario has no key 'nope' there");
  EXPECT_EQ(error_of("scenario: x\nruns: 2\nparameters:\n  robots: {uniform: [0, 1]}\n"),
            "s.yaml:4:3: key path 'robots' names a list or mapping, not a value");
  EXPECT_EQ(error_of("scenario: x\nruns: 2\nparameters:\n  dt: {beta: [0, 1]}\n"),
            "s.yaml:4:8: parameters.dt: unknown distribution 'beta'; allowed: uniform, normal, choice, grid");
  EXPECT_EQ(error_of("scenario: x\nruns: 2\nparameters:\n  dt: {uniform: [1, 0]}\n"),
            "s.yaml:4:17: parameters.dt.uniform: lo must not exceed hi");
  EXPECT_EQ(error_of("scenario: x\nruns: 2\nparameters:\n  dt: {normal: {mean: 1, std: -1}}\n"),
            "s.yaml:4:31: parameters.dt.normal.std must be >= 0");
  EXPECT_EQ(error_of("scenario: x\nruns: 2\nparameters:\n  dt: {uniform: [0, nan]}\n"),
            "s.yaml:4:21: parameters.dt.uniform[1] must be a finite number (got 'nan')");
  EXPECT_EQ(error_of("scenario: x\nruns: 2\nparameters:\n  seed: {uniform: [0, 1]}\n"),
            "s.yaml:4:3: the scenario's seed is derived per run from base_seed; do not sweep it");
  EXPECT_EQ(error_of("scenario: x\nruns: 5\nparameters:\n  dt: {grid: [0.01, 0.02]}\n"),
            "s.yaml:2:7: runs is 5 but the grids give 2 cells x 1 repeats = 2 (leave runs out, or match it)");
  EXPECT_EQ(error_of("scenario: x\nruns: 2\nrepeats: 2\n"),
            "s.yaml:3:10: repeats needs at least one grid parameter (without grids, use runs)");
  EXPECT_EQ(error_of("scenario: x\nruns: 2\nparameters:\n  dt: {uniform: [0, 1]}\n  dt: {uniform: [0, 1]}\n"),
            "s.yaml:5:3: parameters: duplicate key 'dt'");
  // Distributions whose draws could overflow (they wrote inf into runs.csv).
  EXPECT_EQ(error_of("scenario: x\nruns: 2\nparameters:\n  dt: {uniform: [-1e308, 1e308]}\n"),
            "s.yaml:4:17: parameters.dt.uniform: hi - lo overflows (lo -1e+308, hi 1e+308); allowed: a range whose "
            "width is a finite number");
  EXPECT_EQ(error_of("scenario: x\nruns: 2\nparameters:\n  dt: {normal: {mean: 0, std: 1e308}}\n"),
            "s.yaml:4:16: parameters.dt.normal: a draw could overflow (mean 0, std 1e+308); allowed: |mean| + 9 std "
            "finite");
  EXPECT_EQ(error_of("scenario: x\nruns: 2\nparameters:\n  dt: {uniform: [-1e307, 1e307]}\n"), "no error");
}

// A key path through a node that an alias shares is refused: a value written
// there changed every robot that shares the anchor, while runs.csv named one.
TEST(SweepSpec, APathThroughANodeThatAnAliasSharesIsRefused) {
  const std::string scenario =
      "dt: 0.1\nduration: 1\nrobots:\n"
      "  - {name: a, model: &m {type: unicycle, v_max: 0.1, w_max: 1}, start: [0, 0, 0], behavior: {profile: "
      "forward}}\n"
      "  - {name: b, model: *m, start: &s [0, 1, 0], behavior: {profile: forward}}\n";
  const auto error = [&](const std::string& path) -> std::string {
    try {
      parse_sweep("scenario: x\nruns: 2\nparameters:\n  " + path + ": {choice: [0.5]}\n", "s.yaml", scenario,
                  "al.yaml", ".");
    } catch (const SweepError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error("robots[0].model.v_max"),
            "s.yaml:4:3: key path 'robots[0].model.v_max' runs through 'robots[0].model', which an alias shares with "
            "another place of the scenario (a value written there would change both); allowed: a path through values "
            "written out where they are used (no anchor or alias)");
  EXPECT_NE(error("robots[1].model.w_max").find("runs through 'robots[1].model', which an alias shares"),
            std::string::npos);
  EXPECT_EQ(error("robots[1].start[0]"), "no error");  // anchored, but used once
  EXPECT_EQ(error("robots[0].start[0]"), "no error");
  EXPECT_EQ(error("dt"), "no error");
}

// A scenario edited from Fig. 4's, and a sweep of it, in a folder of their
// own; what loading the sweep throws ("no error" when it loads).
std::string load_error(const std::string& name, const std::string& from, const std::string& to,
                       const std::string& sweep_body) {
  const auto dir = testing::fresh_dir(name);
  std::string scenario = slurp(fig4_path());
  const auto at = scenario.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  scenario.replace(at, from.size(), to);
  testing::write_text(dir / "scenario.yaml", scenario);
  testing::write_text(dir / "sweep.yaml", "scenario: scenario.yaml\nruns: 8\nbase_seed: 3\n" + sweep_body);
  try {
    load_sweep_file(dir / "sweep.yaml");
  } catch (const SweepError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepSpec, AScenarioThatNoRunCanLoadIsRefusedAtItsOwnLine) {
  const std::string starts = "parameters:\n  robots[0].start[0]: {uniform: [-0.8, 0.8]}\n";
  // An unknown behavior, on a line no value replaces: every run would fail.
  const auto misspelt = load_error("misspelt", "behavior: elliptic", "behavior: eliptic", starts);
  EXPECT_NE(misspelt.find("scenario.yaml:24:15: "), std::string::npos) << misspelt;
  EXPECT_NE(misspelt.find("eliptic"), std::string::npos) << misspelt;
  EXPECT_NE(misspelt.find("every run would fail"), std::string::npos) << misspelt;
  // Invalid as written, but at a value that every run replaces: a drawn one,
  // a fixed one, the seed. Those sweeps load (their runs may still fail).
  EXPECT_EQ(load_error("swept", "radius: 0.3", "radius: -0.3",
                       "parameters:\n  sets.arena.polygon.radius: {uniform: [0.2, 0.4]}\n"),
            "no error");
  EXPECT_EQ(load_error("fixed", "duration: 40", "duration: 40.005", "fixed:\n  duration: 2\n" + starts),
            "no error");
  EXPECT_EQ(load_error("seed", "seed: 1", "seed: -1", starts), "no error");
  // Run 0 (grid cell 0) keeps the file's invalid value, and fails as the
  // file does; the other cells run.
  EXPECT_EQ(load_error("grid", "w_max: 1.0", "w_max: -1",
                       "repeats: 4\nparameters:\n  robots[0].model.w_max: {grid: [-1, 1]}\n"),
            "no error");
  // Invalid as written, and valid once a value elsewhere is drawn: the
  // error does not depend on the draws only where run 0 repeats it.
  EXPECT_EQ(load_error("elsewhere", "duration: 40", "duration: 40.005",
                       "parameters:\n  dt: {choice: [0.005]}\n"),
            "no error");
  EXPECT_EQ(load_error("differently", "duration: 40", "duration: 40.005",
                       "parameters:\n  dt: {choice: [0.03, 0.005]}\n"),
            "no error");  // run 0 draws dt = 0.03: it fails, but not as the file does
  // A misspelt last key: the path check takes it for a default the scenario
  // leaves out, and every run failed on it; the right spelling loads.
  const auto misspelt_key =
      load_error("misspelt_key", "seed: 1", "seed: 1", "parameters:\n  robots[0].model.wscale: {uniform: [0.1, 0.2]}\n");
  EXPECT_EQ(misspelt_key.rfind("sweep.yaml: a key path ends in 'wscale', which the scenario ", 0), 0u) << misspelt_key;
  EXPECT_NE(misspelt_key.find("unknown key 'wscale'"), std::string::npos) << misspelt_key;
  EXPECT_EQ(load_error("spelt_key", "seed: 1", "seed: 1", "parameters:\n  robots[0].model.w_scale: {uniform: [0.1, 0.2]}\n"),
            "no error");
  // The check itself: with the sweep writing the misspelt line, it loads.
  EXPECT_EQ(load_error("repaired", "behavior: elliptic", "behavior: eliptic",
                       "fixed:\n  robots[0].behavior: elliptic\n"),
            "no error");
}

TEST(SweepSpec, IdentityChangesWithEitherText) {
  const auto a = parse(testing::small_sweep(4));
  const auto b = parse(testing::small_sweep(5));
  EXPECT_NE(a.identity, b.identity);
  const auto c = parse_sweep(testing::small_sweep(4), "s.yaml", slurp(fig4_path()) + "\n", "f.yaml", ".");
  EXPECT_NE(a.identity, c.identity);
  EXPECT_EQ(a.identity, parse(testing::small_sweep(4)).identity);
}

}  // namespace
}  // namespace viabot::sweep
