// Good paths of the scenario loader: every documented key parses to the
// documented value, defaults included; limits and options behave as
// documented; random corruptions of good files are refused cleanly.
#include "viabot/io/scenario.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>

#include "support/test_seed.hpp"

namespace viabot::io {
namespace {

const std::string kGood = std::string(VIABOT_TEST_DATA_DIR) + "/good";

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kMinimal =
    "dt: 0.01\nduration: 1\nrobots:\n  - {name: r, model: {type: unicycle, v_max: 1, w_max: 1}, "
    "start: [0, 0, 0], behavior: {profile: forward}}\n";

TEST(ScenarioDesignExample, LoadsExactlyAsWritten) {
  const ScenarioSpec s = load_scenario_file(kGood + "/design_example.yaml");
  EXPECT_EQ(s.dt, 0.01);
  EXPECT_EQ(s.duration, 60.0);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.supervisor_period, 0.01);
  EXPECT_EQ(s.samples_per_robot, 6001);  // 60 / 0.01 is 6000.000000000001 in doubles
  ASSERT_EQ(s.sets.size(), 3u);
  EXPECT_EQ(s.sets[0].name, "arena");
  const auto& arena = std::get<PolygonShape>(s.sets[0].shape);
  EXPECT_EQ(arena.facets, 15);
  EXPECT_EQ(arena.radius, 0.3);
  EXPECT_EQ(arena.center, Vector2(0, 0));
  EXPECT_EQ(arena.rotation, 0.0);
  EXPECT_EQ(s.sets[0].polytope.num_facets(), 15);
  EXPECT_FALSE(s.sets[0].hard);
  EXPECT_EQ(std::get<VerticesShape>(s.sets[1].shape).points.size(), 4u);
  EXPECT_EQ(s.sets[1].polytope.num_facets(), 4);
  ASSERT_EQ(std::get<HalfplanesShape>(s.sets[2].shape).rows.size(), 1u);
  EXPECT_EQ(std::get<HalfplanesShape>(s.sets[2].shape).rows[0], Eigen::Vector3d(1, 0, 0.5));

  ASSERT_EQ(s.behaviors.size(), 10u);
  const char* names[] = {"forward", "left", "elliptic", "home", "drift", "avoid", "careful", "roam", "clear", "crowd"};
  for (int i = 0; i < 10; ++i) EXPECT_EQ(s.behaviors[i].name, names[i]);
  const auto& forward = std::get<BasicBehavior>(s.find_behavior("forward")->kind);
  ASSERT_TRUE(forward.set.has_value());
  EXPECT_EQ(forward.set->name, "arena");
  EXPECT_EQ(forward.profile.kind, ProfileSpec::Kind::kForward);
  EXPECT_FALSE(forward.window.has_value());
  const auto& home = std::get<BasicBehavior>(s.find_behavior("home")->kind);
  EXPECT_EQ(home.profile.kind, ProfileSpec::Kind::kGoto);
  EXPECT_EQ(home.profile.point, Vector2(1.5, 0.5));
  EXPECT_EQ(home.profile.speed, 0.2);
  EXPECT_EQ(home.profile.gain, 1.0);
  EXPECT_EQ(home.profile.slow_radius, 0.1);
  const auto& drift = std::get<BasicBehavior>(s.find_behavior("drift")->kind);
  EXPECT_EQ(drift.profile.constant, Eigen::Vector3d(0.1, 0.0, 0.2));
  const auto& avoid = std::get<ObstacleAvoidanceBehavior>(s.find_behavior("avoid")->kind);
  ASSERT_EQ(avoid.points.size(), 1u);
  EXPECT_EQ(avoid.safety_distance, 0.05);
  EXPECT_EQ(avoid.width, 0.1);
  const auto& roam = std::get<BasicBehavior>(s.find_behavior("roam")->kind);
  EXPECT_FALSE(roam.set.has_value());  // the whole plane
  const auto& clear = std::get<AvoidRobotsBehavior>(s.find_behavior("clear")->kind);
  EXPECT_EQ(clear.radius, 0.05);
  EXPECT_EQ(clear.range, 1.0);
  EXPECT_EQ(clear.pass_gain, 4.0);  // the task's defaults
  EXPECT_EQ(clear.yield_gain, 0.3);
  EXPECT_EQ(clear.slide_speed, 1.5);
  const auto& careful = std::get<ComposeBehavior>(s.find_behavior("careful")->kind);
  EXPECT_EQ(careful.names, (std::vector<std::string>{"elliptic", "avoid"}));
  ASSERT_EQ(careful.parts.size(), 2u);
  EXPECT_EQ(std::get<ComposeBehavior>(careful.parts[0].kind).parts[1].name, "left");

  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].name, "leader");
  const auto& m0 = std::get<UnicycleModelSpec>(s.robots[0].model);
  EXPECT_EQ(m0.v_max, 0.1);
  EXPECT_EQ(m0.w_max, 1.0);
  EXPECT_EQ(m0.w_scale, 0.5);
  EXPECT_EQ(s.robots[0].start, Eigen::Vector3d(0.6, 0.4, 0.0));
  EXPECT_EQ(s.robots[0].behavior.name, "careful");
  const auto& follow = std::get<FollowBehavior>(s.robots[1].behavior.kind);
  EXPECT_TRUE(s.robots[1].behavior.name.empty());
  EXPECT_EQ(follow.leader, "leader");
  EXPECT_EQ(follow.offset, Vector2(0, 0.1));
  EXPECT_EQ(std::get<PolygonShape>(follow.set.shape).facets, 8);
  EXPECT_EQ(follow.delay, 0.0);
  EXPECT_FALSE(follow.profile.has_value());
  // f1's v_max 0.2 exceeds the slot's top speed 0.1 + 0.5·1·0.1 = 0.15.
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_TRUE(s.intruders.empty());
  EXPECT_FALSE(s.remedy.enabled);
  EXPECT_EQ(s.remedy.stuck_time, 1.0);
  EXPECT_EQ(s.limits.max_samples, Limits::kDefaultMaxSamples);
}

TEST(ScenarioGood, EveryKeyWithANonDefaultValue) {
  const ScenarioSpec s = load_scenario_file(kGood + "/all_keys.yaml");
  EXPECT_EQ(s.description, "every key, once");
  EXPECT_EQ(s.dt, 0.02);
  EXPECT_EQ(s.duration, 4.0);
  EXPECT_EQ(s.seed, 18446744073709551615u);
  EXPECT_EQ(s.supervisor_period, 0.1);
  EXPECT_EQ(s.samples_per_robot, 201);
  EXPECT_EQ(s.limits.max_samples, 1'000'000);
  EXPECT_EQ(s.limits.max_robots, 8);
  EXPECT_EQ(s.limits.max_facets, 64);
  EXPECT_EQ(s.limits.max_output_bytes, 500'000'000);

  const auto& arena = std::get<PolygonShape>(s.find_set("arena")->shape);
  EXPECT_EQ(arena.center, Vector2(1, -1));
  EXPECT_EQ(arena.rotation, 0.5);
  EXPECT_EQ(s.find_set("room")->polytope.num_facets(), 4);  // the interior point is dropped
  EXPECT_TRUE(s.find_set("plane")->polytope.is_whole_space());
  EXPECT_TRUE(s.find_set("wall")->hard);
  EXPECT_FALSE(s.find_set("lot")->hard);
  EXPECT_EQ(std::get<BoxShape>(s.find_set("lot")->shape).max, Vector2(3, 4));
  const auto& clear = std::get<AvoidRobotsBehavior>(s.find_behavior("clear")->kind);
  EXPECT_EQ(clear.pass_gain, 3.0);
  EXPECT_EQ(clear.yield_gain, 0.2);
  EXPECT_EQ(clear.slide_speed, 2.0);

  const auto& fwd = std::get<BasicBehavior>(s.find_behavior("fwd")->kind);
  ASSERT_TRUE(fwd.window.has_value());
  EXPECT_EQ(fwd.window->t0, 0.5);
  EXPECT_EQ(fwd.window->t1, 3.5);
  ASSERT_TRUE(fwd.hard_set.has_value());
  EXPECT_EQ(fwd.hard_set->name, "wall");
  EXPECT_TRUE(fwd.hard_set->hard);
  const auto& spin = std::get<BasicBehavior>(s.find_behavior("spin")->kind);
  EXPECT_TRUE(spin.set->name.empty());  // inline
  EXPECT_EQ(std::get<BasicBehavior>(s.find_behavior("still")->kind).profile.kind, ProfileSpec::Kind::kZero);
  const auto& ell = std::get<BasicBehavior>(s.find_behavior("ell")->kind).profile;
  ASSERT_EQ(ell.kind, ProfileSpec::Kind::kSum);
  ASSERT_EQ(ell.terms.size(), 2u);
  EXPECT_EQ(ell.terms[0].kind, ProfileSpec::Kind::kForward);
  EXPECT_EQ(ell.terms[1].kind, ProfileSpec::Kind::kTurnLeft);
  const auto& go = std::get<BasicBehavior>(s.find_behavior("go")->kind).profile;
  EXPECT_EQ(go.gain, 2.0);
  EXPECT_EQ(go.slow_radius, 0.2);
  const auto& mix = std::get<BasicBehavior>(s.find_behavior("mix")->kind).profile;
  ASSERT_EQ(mix.terms.size(), 3u);
  EXPECT_EQ(mix.terms[1].kind, ProfileSpec::Kind::kScale);
  EXPECT_EQ(mix.terms[1].factor, -0.5);
  EXPECT_EQ(mix.terms[1].terms[0].constant, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(mix.terms[2].kind, ProfileSpec::Kind::kZero);
  const auto& avoid = std::get<ObstacleAvoidanceBehavior>(s.find_behavior("avoid")->kind);
  ASSERT_EQ(avoid.polygons.size(), 1u);
  EXPECT_EQ(avoid.polygons[0].polytope.num_facets(), 3);
  const auto& tour = std::get<PatrolBehavior>(s.find_behavior("tour")->kind);
  EXPECT_FALSE(tour.closed);
  EXPECT_EQ(tour.tolerance, 0.05);
  const auto& loop = std::get<PatrolBehavior>(s.find_behavior("loop")->kind);
  EXPECT_TRUE(loop.closed);
  EXPECT_EQ(loop.tolerance, 0.2);  // width / 2
  const auto& c = std::get<InterceptBehavior>(s.find_behavior("catch")->kind);
  EXPECT_EQ(c.intruder, "thief");
  EXPECT_EQ(c.slots.size(), 2u);
  EXPECT_EQ(c.facets, 12);

  const auto& car = std::get<CarModelSpec>(s.find_robot("car")->model);
  EXPECT_EQ(car.v_max, 1.5);
  EXPECT_EQ(car.r_min, 0.5);
  EXPECT_EQ(std::get<UnicycleModelSpec>(s.find_robot("lead")->model).w_scale, 1.0);
  const auto& f = std::get<FollowBehavior>(s.find_robot("car")->behavior.kind);
  EXPECT_EQ(f.set.name, "arena");
  EXPECT_EQ(f.delay, 0.25);
  ASSERT_TRUE(f.profile.has_value());
  EXPECT_EQ(f.profile->kind, ProfileSpec::Kind::kTurnLeft);
  EXPECT_EQ(s.find_robot("car")->start, Eigen::Vector3d(1, 2, -3));

  // 'slow' (0.1 m/s) cannot outrun its slot behind the car: 1.5 + (1.5/0.5)·0.5 = 3 m/s.
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].message.find("robot 'slow'"), std::string::npos) << s.warnings[0].to_string();
  EXPECT_NE(s.warnings[0].to_string().find("all_keys.yaml:"), std::string::npos);

  ASSERT_EQ(s.intruders.size(), 3u);
  EXPECT_TRUE(s.intruders[0].loop);
  EXPECT_EQ(s.intruders[0].speed, 0.2);
  ASSERT_EQ(s.intruders[1].trajectory.size(), 3u);
  EXPECT_EQ(s.intruders[1].trajectory[1], Eigen::Vector3d(1, 0.5, 0.25));  // CRLF tolerated
  EXPECT_EQ(s.intruders[1].trajectory[2], Eigen::Vector3d(2.5, 1, -1));
  EXPECT_EQ(s.intruders[2].waypoints.size(), 1u);
  EXPECT_EQ(s.intruders[2].speed, 0.0);
  EXPECT_EQ(s.sensing.period, 0.2);
  EXPECT_EQ(s.sensing.noise, 0.01);
  EXPECT_DOUBLE_EQ(s.sensing.uncertainty_radius, 0.03);  // default 3·noise
  EXPECT_TRUE(s.remedy.enabled);
  EXPECT_EQ(s.remedy.stuck_time, 2.5);
}

TEST(ScenarioGood, DefaultsOfEveryOptionalKey) {
  const ScenarioSpec s = load_scenario_file(kGood + "/defaults.yaml");
  EXPECT_EQ(s.seed, 0u);
  EXPECT_EQ(s.supervisor_period, 0.05);
  EXPECT_EQ(s.samples_per_robot, 21);
  EXPECT_EQ(s.sensing.period, 0.05);
  EXPECT_EQ(s.sensing.noise, 0.0);
  EXPECT_EQ(s.sensing.uncertainty_radius, 0.0);
  EXPECT_FALSE(s.remedy.enabled);
  EXPECT_EQ(s.remedy.stuck_time, 1.0);
  EXPECT_EQ(s.limits.max_robots, Limits::kDefaultMaxRobots);
  EXPECT_EQ(s.limits.max_facets, Limits::kDefaultMaxFacets);
  EXPECT_EQ(s.limits.max_output_bytes, Limits::kDefaultMaxOutputBytes);
  EXPECT_TRUE(s.sets.empty());
  EXPECT_TRUE(s.behaviors.empty());
  const auto& b = std::get<BasicBehavior>(s.robots[0].behavior.kind);
  EXPECT_FALSE(b.set.has_value());
  EXPECT_EQ(b.profile.kind, ProfileSpec::Kind::kZero);
}

TEST(ScenarioGood, AnchorsAliasesAndUtf8) {
  const ScenarioSpec s = load_scenario_file(kGood + "/anchors.yaml");
  EXPECT_EQ(s.description, "Żółw — the tortoise");
  EXPECT_EQ(s.find_set("same")->polytope, s.find_set("arena")->polytope);
  EXPECT_EQ(s.robots[0].name, "a");
}

TEST(ScenarioGood, ErrorsCarryTheirLocation) {
  try {
    (void)parse_scenario("dt: 0.01\nduration: 1\nrobots: []\n", "mem.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "mem.yaml");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 9);
    EXPECT_EQ(e.message(), "robots is empty; a scenario needs at least one robot");
    EXPECT_EQ(std::string(e.what()), "mem.yaml:3:9: " + e.message());
  }
}

TEST(ScenarioLimits, OptionsOverrideTheFile) {
  // 2 robot-samples per... 101 samples for one robot.
  EXPECT_EQ(parse_scenario(kMinimal, "m.yaml").samples_per_robot, 101);
  LoadOptions tight;
  tight.max_samples = 100;
  try {
    (void)parse_scenario(kMinimal, "m.yaml", tight);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(e.message().find("the run needs 101 robot-samples"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("raise limits.max_samples"), std::string::npos) << e.what();
  }
  const std::string limited = kMinimal + "limits: {max_samples: 10}\n";
  EXPECT_THROW((void)parse_scenario(limited, "m.yaml"), ScenarioError);
  LoadOptions raised;
  raised.max_samples = 1000;
  EXPECT_EQ(parse_scenario(limited, "m.yaml", raised).limits.max_samples, 1000);
  LoadOptions absurd;
  absurd.max_robots = 0;
  EXPECT_THROW((void)parse_scenario(kMinimal, "m.yaml", absurd), InputError);
}

TEST(ScenarioOptions, ExternalFilesAndBaseDirectory) {
  const std::string text = kMinimal + "intruders:\n  - {name: g, trajectory_file: data/ghost.csv}\n";
  LoadOptions base;
  base.base_directory = kGood;
  EXPECT_EQ(parse_scenario(text, "mem.yaml", base).intruders[0].trajectory.size(), 3u);
  LoadOptions no_files = base;
  no_files.allow_external_files = false;
  EXPECT_THROW((void)parse_scenario(text, "mem.yaml", no_files), ScenarioError);
}

// Every number in every numeric key of all_keys.yaml, replaced in turn by
// .nan, .inf and -.inf, is refused at its own line with "finite".
TEST(ScenarioNonFinite, EveryNumericKeyRefusesNanAndInf) {
  const std::string text = read(kGood + "/all_keys.yaml");
  const auto delimiter = [](char c) { return c == ' ' || c == ',' || c == '[' || c == ']' || c == '{' || c == '}' || c == '\n'; };
  struct Token {
    std::size_t begin, end;
    int line;
  };
  std::vector<Token> numbers;
  int line = 1;
  bool comment = false;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] == '\n') {
      ++line;
      comment = false;
      ++i;
      continue;
    }
    if (text[i] == '#') comment = true;
    const bool starts = !comment && (i == 0 || delimiter(text[i - 1])) &&
                        (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '-' || text[i] == '.');
    if (!starts) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && !delimiter(text[j])) ++j;
    const std::string word = text.substr(i, j - i);
    if (word.find_first_of("0123456789") != std::string::npos &&
        word.find_first_not_of("0123456789.eE+-") == std::string::npos) {
      numbers.push_back({i, j, line});
    }
    i = j;
  }
  ASSERT_GT(numbers.size(), 80u);
  LoadOptions options;
  options.base_directory = kGood;
  int checked = 0;
  for (const Token& t : numbers) {
    for (const char* bad : {".nan", ".inf", "-.inf"}) {
      const std::string mutated = text.substr(0, t.begin) + bad + text.substr(t.end);
      SCOPED_TRACE("line " + std::to_string(t.line) + " '" + text.substr(t.begin, t.end - t.begin) + "' -> " + bad);
      try {
        (void)parse_scenario(mutated, "all_keys.yaml", options);
        ADD_FAILURE() << "accepted";
      } catch (const ScenarioError& e) {
        EXPECT_NE(e.message().find("finite"), std::string::npos) << e.what();
        EXPECT_EQ(e.line(), t.line) << e.what();
        ++checked;
      }
    }
  }
  std::printf("[ non-finite ] %d substitutions in %zu numbers refused\n", checked, numbers.size());
}

// Random corruptions of good files (a byte changed, dropped or duplicated;
// a line dropped) either load or throw ScenarioError with a location; never
// anything else.
TEST(ScenarioRobustness, CorruptedGoodFilesAreRefusedCleanly) {
  const std::string files[] = {"design_example.yaml", "all_keys.yaml", "anchors.yaml"};
  const char alphabet[] = "-:[]{},#&*!|>'\"%@`\t\n 0123456789.eE+-abcnxyz\xff";
  std::mt19937_64 rng(viabot::test_support::test_seed(20240611));
  int refused = 0;
  int accepted = 0;
  for (const auto& f : files) {
    const std::string original = read(kGood + "/" + f);
    for (int k = 0; k < 300; ++k) {
      SCOPED_TRACE(f + " case " + std::to_string(k));
      std::string text = original;
      const std::size_t pos = static_cast<std::size_t>(rng() % text.size());
      switch (rng() % 4) {
        case 0:
          text[pos] = alphabet[rng() % (sizeof alphabet - 1)];
          break;
        case 1:
          text.erase(pos, 1);
          break;
        case 2:
          text.insert(pos, text.substr(pos, 1 + rng() % 8));
          break;
        default: {
          const std::size_t start = text.rfind('\n', pos);
          const std::size_t end = text.find('\n', pos);
          if (start != std::string::npos && end != std::string::npos) text.erase(start, end - start);
        }
      }
      LoadOptions options;
      options.base_directory = kGood;
      try {
        (void)parse_scenario(text, f, options);
        ++accepted;
      } catch (const ScenarioError& e) {
        EXPECT_GE(e.line(), 1) << e.what();
        ++refused;
      } catch (const std::exception& e) {
        ADD_FAILURE() << "not a ScenarioError: " << e.what();
      }
    }
  }
  EXPECT_GT(refused, 100);
  std::printf("[ corrupt ] %d refused, %d still valid\n", refused, accepted);
}

// Named behaviors come out in file order, each with its own content,
// whatever order the references resolved them in (a composition resolves
// its parts first, so a part written after it is resolved before it): 300
// random files of up to 12 behaviors, each a constant profile that names it
// or a composition of one or two behaviors further down a random ranking
// (so that there is no cycle), written in a random order.
std::string behavior_name(int k) {
  std::string name = "b";
  name += std::to_string(k);
  return name;
}

TEST(ScenarioGood, NamedBehaviorsKeepFileOrderWhateverOrderTheyResolveIn) {
  std::mt19937 rng(viabot::test_support::test_seed(20261218));
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 12);
    // rank[k]: behavior k may compose only behaviors of a lower rank.
    std::vector<int> rank(static_cast<std::size_t>(n)), order(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) rank[static_cast<std::size_t>(k)] = order[static_cast<std::size_t>(k)] = k;
    std::shuffle(rank.begin(), rank.end(), rng);
    std::shuffle(order.begin(), order.end(), rng);  // file order
    std::vector<std::vector<int>> parts(static_cast<std::size_t>(n));
    std::ostringstream yaml;
    yaml << "dt: 0.1\nduration: 1\nbehaviors:\n";
    for (const int k : order) {
      std::vector<int> lower;
      for (int j = 0; j < n; ++j) {
        if (rank[static_cast<std::size_t>(j)] < rank[static_cast<std::size_t>(k)]) lower.push_back(j);
      }
      auto& p = parts[static_cast<std::size_t>(k)];
      if (!lower.empty() && rng() % 3 != 0) {
        p.push_back(lower[rng() % lower.size()]);
        if (rng() % 2) p.push_back(lower[rng() % lower.size()]);
      }
      yaml << "  b" << k << ": ";
      if (p.empty()) {
        yaml << "{profile: {constant: [" << k << ", 0, 0]}}\n";
      } else {
        yaml << "{compose: [";
        for (std::size_t i = 0; i < p.size(); ++i) yaml << (i ? ", " : "") << "b" << p[i];
        yaml << "]}\n";
      }
    }
    yaml << "robots:\n  - {name: r, model: {type: unicycle, v_max: 1, w_max: 1}, start: [0, 0, 0], behavior: b"
         << order[rng() % order.size()] << "}\n";
    const ScenarioSpec s = parse_scenario(yaml.str(), "order.yaml");
    ASSERT_EQ(s.behaviors.size(), static_cast<std::size_t>(n)) << yaml.str();
    // Every behavior, and every part within it, is the one its name says.
    std::function<void(const BehaviorSpec&)> check = [&](const BehaviorSpec& b) {
      ASSERT_EQ(b.name.front(), 'b');
      const int k = std::stoi(b.name.substr(1));
      const auto& p = parts[static_cast<std::size_t>(k)];
      if (p.empty()) {
        ASSERT_TRUE(std::holds_alternative<BasicBehavior>(b.kind)) << b.name << "\n" << yaml.str();
        EXPECT_EQ(std::get<BasicBehavior>(b.kind).profile.constant.x(), k) << yaml.str();
        return;
      }
      ASSERT_TRUE(std::holds_alternative<ComposeBehavior>(b.kind)) << b.name << "\n" << yaml.str();
      const auto& c = std::get<ComposeBehavior>(b.kind);
      ASSERT_EQ(c.parts.size(), p.size()) << yaml.str();
      for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_EQ(c.names[i], behavior_name(p[i]));
        EXPECT_EQ(c.parts[i].name, c.names[i]);
        check(c.parts[i]);
      }
    };
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(s.behaviors[static_cast<std::size_t>(i)].name, behavior_name(order[static_cast<std::size_t>(i)]))
          << yaml.str();
      check(s.behaviors[static_cast<std::size_t>(i)]);
      EXPECT_EQ(s.find_behavior(behavior_name(i))->name, behavior_name(i));
    }
    check(s.robots[0].behavior);
  }
}

}  // namespace
}  // namespace viabot::io
