#include "swarm/launch/launch_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "support/process.hpp"
#include "swarm/core/error.hpp"
#include "swarm/map/map_file.hpp"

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
  EXPECT_EQ(launch.world.clock.mode, swarm::world::ClockMode::kAfap);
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
            "launch.json: services[0].backend: unknown backend for gateway (known: sim, xbee) (got "
            "\"warp\")");
}

TEST(LaunchFile, TwoServicesClaimingOneRole) {
  EXPECT_EQ(
      error_of(R"({"services": [{"role": "planner"}, {"role": "planner"}]})"),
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

swarm::launch::LaunchFile load_text(const std::string& text) {
  swarm::test::TempDir dir;
  return swarm::launch::load_launch_file(dir.write("launch.json", text), {});
}

double closest_pair_mm(const std::vector<swarm::world::RobotSpec>& robots) {
  double closest = 1e300;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    for (std::size_t j = i + 1; j < robots.size(); ++j) {
      closest = std::min(closest, (robots[i].start_mm - robots[j].start_mm).norm());
    }
  }
  return closest;
}

TEST(LaunchFile, TheRowLayoutIsWhereTheDefaultSearchAlwaysStarted) {
  const auto launch = swarm::launch::load_launch_file(
      std::string(SWARM_SOURCE_DIR) + "/deploy/launch/sim.json", {});
  ASSERT_EQ(launch.world.robots.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(launch.world.robots[i].start_mm.x(), 5000.0 / 6 * static_cast<double>(i + 1));
    EXPECT_EQ(launch.world.robots[i].start_mm.y(), 200.0);
  }
}

TEST(LaunchFile, AGridHolds1024RobotsSpacedByTwoRadiiAndTheGap) {
  const auto launch = load_text(
      R"({"world": {"robots": {"count": 1024, "radius_mm": 20, "start": "grid", "gap_mm": 10}}, "services": [{"role": "planner"}]})");
  const auto& robots = launch.world.robots;
  ASSERT_EQ(robots.size(), 1024u);
  EXPECT_NEAR(closest_pair_mm(robots), 50.0, 1e-6);
  for (const auto& r : robots) {
    EXPECT_GE(r.start_mm.x(), 20.0);
    EXPECT_LE(r.start_mm.x(), 4980.0);
    EXPECT_GE(r.start_mm.y(), 20.0);
    EXPECT_LE(r.start_mm.y(), 4980.0);
  }
  EXPECT_EQ(robots.back().id, 1024u);
}

TEST(LaunchFile, AnArenaLargerThanTheFieldAndAStartAreaInIt) {
  const auto launch = load_text(R"({"world": {
      "field": {"type": "synthetic", "seed": 3, "width_mm": 8000, "height_mm": 8000, "source_x_mm": 6000, "source_y_mm": 6000},
      "arena": {"min_mm": [-1000, -1000], "max_mm": [9000, 9000]},
      "robots": {"count": 100, "start": "grid", "start_area": {"min_mm": [-1000, -1000], "max_mm": [1500, 1500]}}},
    "services": [{"role": "planner"}, {"role": "optimizer"}]})");
  EXPECT_EQ(launch.world.arena.min_x_mm, -1000.0);
  EXPECT_EQ(launch.world.arena.max_y_mm, 9000.0);
  ASSERT_EQ(launch.world.robots.size(), 100u);
  EXPECT_NEAR(closest_pair_mm(launch.world.robots), 2 * 80.0 + swarm::world::kDefaultStartGapMm,
              1e-6);
  for (const auto& r : launch.world.robots) {
    EXPECT_GE(r.start_mm.x(), -1000.0 + 80.0);
    EXPECT_LE(r.start_mm.x(), 1500.0 - 80.0);
    EXPECT_GE(r.start_mm.y(), -1000.0 + 80.0);
    EXPECT_LE(r.start_mm.y(), 1500.0 - 80.0);
  }
  // The services get the resolved world: the arena and every start, read back alike.
  const auto c = swarm::launch::service_config(launch, *launch.find("planner"), "run-1", 42);
  EXPECT_EQ(c["world"]["arena"]["min_mm"], nlohmann::json::array({-1000.0, -1000.0}));
  EXPECT_EQ(c["world"]["robots"]["start"].size(), 100u);
}

TEST(LaunchFile, ALayoutThatCannotHoldTheRobotsIsNamed) {
  EXPECT_EQ(error_of(R"({"world": {"robots": {"count": 40}}, "services": [{"role": "planner"}]})"),
            "launch.json: world.robots.count: a row of 40 robots of radius 80 mm does not fit in "
            "the start area (5000 x 5000 mm): neighbours would be 122.0 mm apart (at least 2R = "
            "160 mm; give a grid layout or a larger area) (got 40)");
  EXPECT_EQ(
      error_of(
          R"({"world": {"robots": {"count": 30, "start": "grid", "start_area": {"min_mm": [0, 0], "max_mm": [1000, 1000]}}}, "services": [{"role": "planner"}]})"),
      "launch.json: world.robots.count: a grid of spacing 180 mm (2R + gap_mm) holds at most "
      "25 robots of radius 80 mm in the start area (1000 x 1000 mm) (got 30)");
  EXPECT_EQ(
      error_of(
          R"({"world": {"robots": {"count": 5, "start": "grid", "start_area": {"min_mm": [0, 0], "max_mm": [6000, 1000]}}}, "services": [{"role": "planner"}]})"),
      "launch.json: world.robots.start_area: must lie within the arena, [0, 0] to [5000, "
      "5000] mm (got {\"max_mm\":[6000,1000],\"min_mm\":[0,0]})");
}

TEST(LaunchFile, ArenaCountAndGapOutOfRangeAreNamed) {
  EXPECT_EQ(
      error_of(
          R"({"world": {"robots": {"count": 1025, "start": "grid"}}, "services": [{"role": "planner"}]})"),
      "launch.json: world.robots.count: must be in [1, 1024] (got 1025)");
  EXPECT_EQ(
      error_of(
          R"({"world": {"arena": {"min_mm": [0, 0], "max_mm": [4000, 6000]}}, "services": [{"role": "planner"}]})"),
      "launch.json: world.arena: is smaller than the field, whose bounds are [0, 0] to [5000, "
      "5000] mm (the arena must hold the whole field) (got "
      "{\"max_mm\":[4000,6000],\"min_mm\":[0,0]})");
  EXPECT_EQ(
      error_of(
          R"({"world": {"robots": {"start": "grid", "gap_mm": 0}}, "services": [{"role": "planner"}]})"),
      "launch.json: world.robots.gap_mm: must be positive (the grid's spacing is 2R + gap_mm) (got "
      "0)");
  EXPECT_EQ(
      error_of(R"({"services": [{"role": "optimizer", "config": {"barrier_timeout_s": 0}}]})"),
      "launch.json: services[0].config.barrier_timeout_s: must be in [0.001, 86400] (got 0)");
}

TEST(LaunchFile, ServiceConfigMayNotSetWhatTheLauncherSets) {
  EXPECT_NE(error_of(R"({"services": [{"role": "planner", "config": {"world": {}}}]})")
                .find("must not set \"world\""),
            std::string::npos);
}

TEST(LaunchFile, SurveyOverrideMakesTheSurveyTheArena) {
  swarm::launch::LaunchOverrides o;
  o.survey = std::string(SWARM_SHARED_DIR) + "/data/surveys/flat-ble-a1.csv";
  o.seed = 7;
  const auto launch =
      swarm::launch::load_launch_file(std::string(SWARM_SOURCE_DIR) + "/deploy/launch/sim.json", o);
  EXPECT_EQ(launch.world.seed, 7u);
  EXPECT_GT(launch.world.arena.width_mm(), 8000.0);  // the flat is 8.3 m x 6.9 m
  for (const auto& r : launch.world.robots) EXPECT_TRUE(launch.world.arena.contains(r.start_mm));
}

TEST(LaunchFile, MapOverridePutsTheSurveyOnItsFloorAndTheServicesGetTheMap) {
  swarm::launch::LaunchOverrides o;
  o.survey = std::string(SWARM_SHARED_DIR) + "/data/surveys/flat-ble-a2.csv";
  o.map = std::string(SWARM_SHARED_DIR) + "/data/maps/flat.yaml";
  const auto launch =
      swarm::launch::load_launch_file(std::string(SWARM_SOURCE_DIR) + "/deploy/launch/sim.json", o);
  ASSERT_NE(launch.world.obstacles->floor(), nullptr);
  EXPECT_EQ(launch.world.obstacles->floor()->grid.width(), 212);
  // Every service reads the same map, by absolute path and digest.
  const auto c = swarm::launch::service_config(launch, *launch.find("planner"), "run-1", 42);
  EXPECT_EQ(c["world"]["obstacles"]["map"],
            std::filesystem::absolute(*o.map).lexically_normal().string());
  EXPECT_EQ(c["world"]["obstacles"]["digest"], launch.world.obstacles->floor()->digest);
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
