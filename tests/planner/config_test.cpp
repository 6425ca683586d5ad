// swarm-planner configuration: defaults, the keys of the launcher's contract, bad fields.
#include <gtest/gtest.h>

#include "planner_test_support.hpp"
#include "swarm/core/error.hpp"

namespace swarm::planner {
namespace {

using test::config_from;

TEST(PlannerConfig, DefaultsAreStrategy1WithCollisionAvoidanceOnTheDefaultWorld) {
  const PlannerConfig c = config_from("{}");
  EXPECT_EQ(c.options.strategy, planning::StaticStrategy::kStrategy1);
  EXPECT_TRUE(c.options.collision_avoidance);
  EXPECT_EQ(c.pose_wait_ms, 1000);
  EXPECT_EQ(c.world.robots.size(), 5u);
  EXPECT_TRUE(c.world.obstacles->obstacles().empty());
}

TEST(PlannerConfig, AcceptsTheLauncherKeysAndTakesTheRadiusFromTheWorld) {
  const PlannerConfig c = config_from(R"({"strategy": "strategy2", "collision_avoidance": false,
      "repulsion_scale": 0.25, "pose_wait_ms": 50, "seed": 3, "run_id": "r1", "domain": 7,
      "world": {"robots": {"count": 3, "radius_mm": 120},
                "obstacles": "deploy/maps/default-obstacles.json"}})");
  EXPECT_EQ(c.options.strategy, planning::StaticStrategy::kStrategy2);
  EXPECT_FALSE(c.options.collision_avoidance);
  EXPECT_DOUBLE_EQ(c.options.repulsion_scale, 0.25);
  EXPECT_DOUBLE_EQ(c.options.robot_radius_mm, 120.0);
  EXPECT_EQ(c.pose_wait_ms, 50);
  EXPECT_EQ(c.seed, 3u);
  EXPECT_EQ(c.run_id, "r1");
  EXPECT_EQ(c.domain, 7);
  EXPECT_EQ(c.world.obstacles->obstacles().size(), 7u);
}

TEST(PlannerConfig, BadFieldsAreInputErrorsNamingTheField) {
  try {
    config_from(R"({"strategy": "bug2"})");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("strategy"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bug2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(config_from(R"({"stratgy": "none"})"), InputError);
  EXPECT_THROW(config_from(R"({"pose_wait_ms": -1})"), InputError);
  EXPECT_THROW(config_from(R"({"repulsion_scale": 2})"), InputError);
  EXPECT_THROW(config_from(R"({"backend": "sim"})"), InputError);  // the planner has no backend
}

TEST(PlannerConfig, PlanningNumbersAreCheckedByThePlanningLibrarysTable) {
  // Values the planner's own ranges once let through, and the planning library then refused when
  // the service started: now refused by the configuration, naming file, field and value.
  for (const auto& [json, words] : std::vector<std::pair<std::string, std::string>>{
           {R"({"point_clearance_mm": 0})", "point_clearance_mm: must be in (0, 1000] (got 0)"},
           {R"({"arrangement_slack_mm": 90})",
            "arrangement_slack_mm: must be in (0, robot_radius_mm = 80] (got 90)"},
           {R"({"arrangement_slack_mm": 20, "arrangement_gap_mm": 25})",
            "arrangement_gap_mm: must be in [0, arrangement_slack_mm = 20) (got 25)"},
           {R"({"boundary_max_samples": 2})",
            "boundary_max_samples: must be in [3, 1e+06] (got 2)"}}) {
    try {
      config_from(json);
      ADD_FAILURE() << "no error for " << json;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("test-config.json: " + words), std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(config_from(R"({"arrangement_slack_mm": 20, "arrangement_gap_mm": 12})"));
}

TEST(PlannerConfig, TheRemovedArrivalWaitIsAnUnknownFieldNamedInTheError) {
  // The targets carry each robot's start now; an old config naming the timeout of the former
  // arrival join is refused like every unknown field, naming it.
  try {
    config_from(R"({"arrival_wait_ms": 1000})");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test-config.json: arrival_wait_ms: unknown field"), std::string::npos)
        << what;
  }
}

TEST(PlannerConfig, TheRetiredFieldModelSwitchIsAnUnknownKey) {
  // Strategy 2 measures on the robots' walk now: the planner has no field model to switch off.
  try {
    config_from(R"({"strategy": "strategy2", "strategy2_field_model": false})");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("strategy2_field_model"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(config_from(R"({"strategy": "strategy2"})"));
}

}  // namespace
}  // namespace swarm::planner
