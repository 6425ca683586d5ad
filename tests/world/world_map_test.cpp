// A world on a floor map: "obstacles" naming a map_server YAML alone or with polygons, robots laid
// out on its free floor, listed starts in walls refused, and the world's JSON reading back the
// same.
#include <gtest/gtest.h>

#include "support/process.hpp"
#include "swarm/core/error.hpp"
#include "swarm/map/map_file.hpp"
#include "swarm/planning/problem.hpp"
#include "swarm/world/world.hpp"

namespace swarm::world {
namespace {

const std::string kShared = SWARM_SHARED_DIR;
const std::string kFlatMap = kShared + "/data/maps/flat.yaml";
const std::string kSurvey = kShared + "/data/surveys/flat-ble-a1.csv";

World world_from(const nlohmann::json& j, const std::string& source = "test.json") {
  const ConfigNode root = ConfigNode::from_json(nlohmann::json{{"world", j}}, source);
  return parse_world(root.child("world"), "/");
}

std::string error_of(const nlohmann::json& j) {
  try {
    world_from(j);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

nlohmann::json flat_world() {
  return {{"field", {{"type", "survey"}, {"file", kSurvey}}},
          {"robots", {{"count", 5}, {"radius_mm", 80}}},
          {"obstacles", kFlatMap}};
}

TEST(WorldOnAMap, AYamlFileIsAFloorMapAndTheRobotsStartOnItsFreeFloor) {
  const World w = world_from(flat_world());
  ASSERT_NE(w.obstacles->floor(), nullptr);
  EXPECT_EQ(w.obstacles->floor()->grid.width(), 212);
  ASSERT_EQ(w.robots.size(), 5u);
  planning::PlanningOptions o;
  o.robot_radius_mm = 80.0;
  const planning::PlanningProblem problem(*w.obstacles, o);
  for (const auto& r : w.robots) {
    EXPECT_TRUE(problem.point_is_free(r.start_mm)) << r.id << " " << r.start_mm.transpose();
  }
  // The default row along the survey's lower edge would stand in walls; on the map the layout
  // keeps 2R + 20 mm between robots.
  for (std::size_t i = 1; i < w.robots.size(); ++i) {
    EXPECT_GE((w.robots[i].start_mm - w.robots[i - 1].start_mm).norm(), 180.0 - 1e-9);
  }
}

TEST(WorldOnAMap, MapAndPolygonsTogetherAndTheJsonReadsBackTheSameWorld) {
  nlohmann::json j = flat_world();
  j["obstacles"] = {
      {"map", kFlatMap},
      {"polygons",
       {{"arena", {{"min_mm", {0, 0}}, {"max_mm", {8480, 7080}}}},
        {"obstacles",
         {{{"name", "box"},
           {"vertices_mm", {{4000, 3000}, {4300, 3000}, {4300, 3300}, {4000, 3300}}}}}}}}};
  const World w = world_from(j);
  ASSERT_NE(w.obstacles->floor(), nullptr);
  ASSERT_EQ(w.obstacles->obstacles().size(), 1u);
  planning::PlanningOptions o;
  const planning::PlanningProblem problem(*w.obstacles, o);
  EXPECT_FALSE(problem.point_is_free({4150, 3150}));  // the polygon
  const nlohmann::json out = world_to_json(w);
  EXPECT_EQ(out["obstacles"]["map"],
            std::filesystem::absolute(kFlatMap).lexically_normal().string());
  const World back = parse_world(
      ConfigNode::from_json(nlohmann::json{{"world", out}}, "back").child("world"), "/");
  ASSERT_NE(back.obstacles->floor(), nullptr);
  EXPECT_EQ(back.obstacles->floor()->digest, w.obstacles->floor()->digest);
  EXPECT_EQ(back.obstacles->obstacles().size(), 1u);
  ASSERT_EQ(back.robots.size(), w.robots.size());
  for (std::size_t i = 0; i < w.robots.size(); ++i)
    EXPECT_EQ(back.robots[i].start_mm, w.robots[i].start_mm);
}

TEST(WorldOnAMap, RelativeMapPathsResolveFromTheFileThatNamesThem) {
  swarm::test::TempDir dir;
  std::filesystem::copy(kFlatMap, dir.file("flat.yaml"));
  std::filesystem::copy(kShared + "/data/maps/flat.pgm", dir.file("flat.pgm"));
  nlohmann::json j = flat_world();
  j["obstacles"] = "flat.yaml";
  const World w = parse_world(
      ConfigNode::from_json(nlohmann::json{{"world", j}}, "x").child("world"), dir.path());
  ASSERT_NE(w.obstacles->floor(), nullptr);
  EXPECT_EQ(w.obstacles->floor()->yaml_path, std::filesystem::path(dir.file("flat.yaml")));
}

TEST(WorldOnAMap, BadMapsAndStartsInWallsAreOneLineNamingWhatIsWrong) {
  nlohmann::json listed = flat_world();
  listed["robots"] = {
      {"radius_mm", 80},
      {"start",
       {{{"id", 1}, {"x_mm", 3000}, {"y_mm", 600}}, {{"id", 2}, {"x_mm", 200}, {"y_mm", 3000}}}}};
  const std::string wall = error_of(listed);
  EXPECT_NE(wall.find("world.robots.start[1]"), std::string::npos) << wall;
  EXPECT_NE(wall.find("robot 2 at (200, 3000) mm is not on the free floor of flat.yaml"),
            std::string::npos)
      << wall;

  nlohmann::json changed = flat_world();
  changed["obstacles"] = {{"map", kFlatMap}, {"digest", "fnv1a64:0000000000000000"}};
  EXPECT_NE(error_of(changed).find(
                "world.obstacles.digest: the map's files changed since this world was written"),
            std::string::npos)
      << error_of(changed);

  nlohmann::json missing = flat_world();
  missing["obstacles"] = "/nonexistent/floor.yaml";
  EXPECT_NE(error_of(missing).find("/nonexistent/floor.yaml"), std::string::npos);

  nlohmann::json not_yaml = flat_world();
  not_yaml["obstacles"] = {{"map", "floor.json"}};
  EXPECT_NE(error_of(not_yaml).find("world.obstacles.map: must name a map_server YAML file"),
            std::string::npos)
      << error_of(not_yaml);

  nlohmann::json crowded = flat_world();
  // A start area inside the block of wardrobes and unknown cells west of the hall.
  crowded["robots"] = {{"count", 2},
                       {"radius_mm", 80},
                       {"start_area", {{"min_mm", {600, 4400}}, {"max_mm", {1400, 5200}}}}};
  const std::string full = error_of(crowded);
  EXPECT_NE(
      full.find("world.robots.start_area: the start area (800 x 800 mm) holds 0 of the 2 robots of "
                "radius 80 mm on the free floor of flat.yaml"),
      std::string::npos)
      << full;
}

}  // namespace
}  // namespace swarm::world
