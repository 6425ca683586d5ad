#include <gtest/gtest.h>

#include "support/process.hpp"
#include "swarm/core/error.hpp"
#include "swarm/launch/launch_file.hpp"

namespace {

std::string error_of(const std::string& text) {
  swarm::test::TempDir dir;
  const auto file = dir.write("launch.json", text);
  try {
    swarm::launch::load_launch_file(file, {});
  } catch (const swarm::InputError& e) {
    std::string what = e.what();
    return what.substr(what.find("launch.json"));
  }
  return "<no error>";
}

TEST(LaunchFile, TheDefaultLaunchFileLoads) {
  const auto launch = swarm::launch::load_launch_file(
      std::string(SWARM_SOURCE_DIR) + "/deploy/launch/sim.json", {});
  EXPECT_EQ(launch.name, "sim");
  EXPECT_EQ(launch.services.size(), 6u);
  EXPECT_EQ(launch.world.robots.size(), 5u);
  EXPECT_EQ(launch.world.clock.mode, swarm::world::ClockMode::Afap);
  ASSERT_NE(launch.find("gateway"), nullptr);
  EXPECT_EQ(launch.find("gateway")->backend, "sim");
}

TEST(LaunchFile, UnknownRoleIsNamed) {
  EXPECT_EQ(error_of(R"({"services": [{"role": "teleporter"}]})"),
            "launch.json: services[0].role: unknown service (known: recorder, localization, rssi, "
            "optimizer, planner, gateway) (got \"teleporter\")");
}

TEST(LaunchFile, UnknownBackendIsNamed) {
  EXPECT_EQ(error_of(R"({"services": [{"role": "gateway", "backend": "warp"}]})"),
            "launch.json: services[0].backend: unknown backend for gateway (known: sim, xbee) (got \"warp\")");
}

TEST(LaunchFile, TwoServicesClaimingOneRole) {
  EXPECT_EQ(error_of(R"({"services": [{"role": "planner"}, {"role": "planner"}]})"),
            "launch.json: services[1].role: this role is claimed by two services (got \"planner\")");
}

TEST(LaunchFile, RobotsOutsideTheArena) {
  const std::string e = error_of(
      R"({"world": {"robots": {"start": [{"id": 1, "x_mm": 7000, "y_mm": 100}]}}, "services": [{"role": "planner"}]})");
  EXPECT_EQ(e, "launch.json: world.robots.start[0].x_mm: must be in [0, 5000] (got 7000)");
}

TEST(LaunchFile, OverlappingStarts) {
  const std::string e = error_of(
      R"({"world": {"robots": {"radius_mm": 80, "start": [{"id": 1, "x_mm": 100, "y_mm": 100}, {"id": 2, "x_mm": 150, "y_mm": 100}]}}, "services": [{"role": "planner"}]})");
  EXPECT_NE(e.find("robots 1 and 2 start closer than 2 radii"), std::string::npos) << e;
}

TEST(LaunchFile, ServiceConfigMayNotSetWhatTheLauncherSets) {
  EXPECT_NE(error_of(R"({"services": [{"role": "planner", "config": {"world": {}}}]})").find(
                "must not set \"world\""),
            std::string::npos);
}

TEST(LaunchFile, SurveyOverrideMakesTheSurveyTheArena) {
  swarm::launch::LaunchOverrides o;
  o.survey = std::string(SWARM_SHARED_DIR) + "/data/surveys/flat-ble-a1.csv";
  o.seed = 7;
  const auto launch = swarm::launch::load_launch_file(
      std::string(SWARM_SOURCE_DIR) + "/deploy/launch/sim.json", o);
  EXPECT_EQ(launch.world.seed, 7u);
  EXPECT_GT(launch.world.arena.width_mm(), 8000.0);  // the flat is 8.3 m x 6.9 m
  for (const auto& r : launch.world.robots) EXPECT_TRUE(launch.world.arena.contains(r.start_mm));
}

TEST(LaunchFile, ServiceConfigCarriesWorldRunIdDomainAndBackend) {
  const auto launch = swarm::launch::load_launch_file(
      std::string(SWARM_SOURCE_DIR) + "/deploy/launch/sim.json", {});
  const auto c = swarm::launch::service_config(launch, *launch.find("rssi"), "run-1", 42);
  EXPECT_EQ(c["run_id"], "run-1");
  EXPECT_EQ(c["domain"], 42);
  EXPECT_EQ(c["backend"], "sim");
  EXPECT_EQ(c["world"]["robots"]["start"].size(), 5u);
}

}  // namespace
