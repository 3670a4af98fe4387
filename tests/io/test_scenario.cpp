// Good paths of the scenario loader: every documented key parses to the
// documented value, defaults included.
#include "viabot/io/scenario.hpp"

#include <gtest/gtest.h>

#include <string>

namespace viabot::io {
namespace {

const std::string kData = VIABOT_TEST_DATA_DIR;

TEST(ScenarioDesignExample, LoadsExactlyAsWritten) {
  const ScenarioSpec s = load_scenario_file(kData + "/good/design_example.yaml");
  EXPECT_EQ(s.dt, 0.01);
  EXPECT_EQ(s.duration, 60.0);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.supervisor_period, 0.01);
  EXPECT_EQ(s.samples_per_robot, 6001);
  ASSERT_EQ(s.sets.size(), 3u);
  EXPECT_EQ(s.sets[0].name, "arena");
  const auto& arena = std::get<PolygonShape>(s.sets[0].shape);
  EXPECT_EQ(arena.facets, 15);
  EXPECT_EQ(arena.radius, 0.3);
  EXPECT_EQ(s.sets[0].polytope.num_facets(), 15);
  ASSERT_EQ(s.behaviors.size(), 10u);
  EXPECT_EQ(s.behaviors[0].name, "forward");
  EXPECT_EQ(s.behaviors[9].name, "crowd");
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].behavior.name, "careful");
  const auto& follow = std::get<FollowBehavior>(s.robots[1].behavior.kind);
  EXPECT_EQ(follow.leader, "leader");
  EXPECT_TRUE(s.warnings.empty());
}

}  // namespace
}  // namespace viabot::io
