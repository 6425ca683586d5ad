// Planning on floor maps: paths through a doorway and none through a wall, targets in walls moved
// to the nearest reachable point, and over hundreds of random scenarios on the flat's own map
// every segment keeps the clearance from every obstacle cell (checked every 4 mm with
// map::clearance_mm, the simulator's truth, not the planner's inflated grid) with the usual 2R
// between robots.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "swarm/core/error.hpp"
#include "swarm/map/map_file.hpp"
#include "swarm/planning/scenario.hpp"
#include "test_support.hpp"

namespace swarm::planning {
namespace {

using testing::V;
const std::string kFlat = std::string(SWARM_SHARED_DIR) + "/data/maps/flat.yaml";

Sampler flat_field() {
  return [](const V& p) {
    return -40.0 - 15.0 * std::log10(1.0 + (p - V(6000, 5500)).norm() / 1000.0);
  };
}

std::shared_ptr<const map::MapFile> in_code(map::OccupancyGrid grid) {
  return std::make_shared<const map::MapFile>(
      map::MapFile{"<code>.yaml", "<code>.pgm", std::move(grid), false, "fnv1a64:0"});
}

/// Two rooms of 2.4 m x 1.6 m side by side (40 mm cells), the wall between them at x = 2400 mm
/// with a door of `door` cells around y = 800 mm.
std::shared_ptr<const map::MapFile> two_rooms(int door) {
  const int w = 120, h = 40;
  std::vector<map::Cell> cells(static_cast<std::size_t>(w * h), map::Cell::kFree);
  for (int r = 0; r < h; ++r) {
    const bool open = door > 0 && r >= h / 2 - door / 2 && r < h / 2 - door / 2 + door;
    for (int c = 60; c < 62; ++c) {
      if (!open) cells[static_cast<std::size_t>(r * w + c)] = map::Cell::kOccupied;
    }
  }
  return in_code(map::OccupancyGrid(w, h, 40.0, V::Zero(), std::move(cells)));
}

/// The smallest distance from any point of the plan's segments (every 4 mm) to an obstacle cell
/// of the map (occupied, or unknown unless free) or to the map's edge, up to 200 mm.
double clearance_of_plan(const map::MapFile& file, const SwarmMoves& plan) {
  double worst = std::numeric_limits<double>::infinity();
  auto check = [&](const V& p) {
    worst = std::min(worst, map::clearance_mm(file.grid, p, 200.0, file.unknown_is_free));
  };
  for (const auto& rp : plan.robots) {
    const auto& w = rp.waypoints_mm;
    check(w.front());
    for (std::size_t k = 1; k < w.size(); ++k) {
      const int steps = static_cast<int>((w[k] - w[k - 1]).norm() / 4.0) + 1;
      for (int s = 1; s <= steps; ++s) check(w[k - 1] + (w[k] - w[k - 1]) * (double(s) / steps));
    }
  }
  return worst;
}

PlanningProblem problem_on(std::shared_ptr<const map::MapFile> file, StaticStrategy strategy,
                           bool collision_avoidance = true) {
  const V max = file->grid.max_mm();
  PlanningOptions o;
  o.strategy = strategy;
  o.collision_avoidance = collision_avoidance;
  o.robot_radius_mm = 80.0;
  return PlanningProblem(ObstacleMap(rectangle(0, 0, max.x(), max.y()), {}, "<code>", file), o);
}

TEST(FloorPlanning, ARobotGoesThroughTheDoorwayToTheOtherRoom) {
  const auto file = two_rooms(10);
  const PlanningProblem problem = problem_on(file, StaticStrategy::kNone);
  Rng rng(1);
  const V start(1000, 300), target(3800, 300);
  const SwarmMoves plan = plan_iteration(problem, {start}, {target}, flat_field(), rng);
  const auto& w = plan.robots[0].waypoints_mm;
  EXPECT_EQ(w.back(), target);
  EXPECT_GT(w.size(), 2u);  // it bends through the door
  EXPECT_GT(plan.robots[0].driven_mm, (target - start).norm() + 100.0);
  EXPECT_GE(clearance_of_plan(*file, plan), 80.0 - 1e-6);
  bool through_door = false;
  for (std::size_t k = 1; k < w.size(); ++k) {
    if ((w[k - 1].x() - 2440) * (w[k].x() - 2440) < 0) {
      const double y = w[k - 1].y() + (w[k].y() - w[k - 1].y()) * (2440 - w[k - 1].x()) /
                                          (w[k].x() - w[k - 1].x());
      through_door = y > 600 && y < 1000;
    }
  }
  EXPECT_TRUE(through_door);
}

TEST(FloorPlanning, WithoutADoorwayTheRobotStopsOnItsSideNearestTheTarget) {
  const auto file = two_rooms(0);
  const PlanningProblem problem = problem_on(file, StaticStrategy::kNone);
  Rng rng(1);
  const SwarmMoves plan =
      plan_iteration(problem, {V(1000, 300)}, {V(3800, 300)}, flat_field(), rng);
  const auto& rp = plan.robots[0];
  EXPECT_TRUE(rp.target_changed);
  EXPECT_LT(rp.final_target_mm.x(), 2400.0);
  EXPECT_GT(rp.final_target_mm.x(), 2200.0);  // at the wall, as near the target as it gets
  EXPECT_GE(clearance_of_plan(*file, plan), 80.0 - 1e-6);
}

TEST(FloorPlanning, ATargetInAWallMovesToTheNearestReachableFreePoint) {
  const auto file = two_rooms(10);
  const PlanningProblem problem = problem_on(file, StaticStrategy::kNone);
  Rng rng(1);
  const V target(2440, 200);  // inside the wall
  const SwarmMoves plan = plan_iteration(problem, {V(1000, 300)}, {target}, flat_field(), rng);
  const auto& rp = plan.robots[0];
  EXPECT_TRUE(rp.target_changed);
  EXPECT_TRUE(problem.point_is_free(rp.final_target_mm));
  EXPECT_LT((rp.final_target_mm - target).norm(), 200.0);
  EXPECT_GE(clearance_of_plan(*file, plan), 80.0 - 1e-6);
}

TEST(FloorPlanning, Strategy2IsRefusedOnAFloorMapWithAClearMessage) {
  const std::string message =
      testing::error_of([] { problem_on(two_rooms(10), StaticStrategy::kStrategy2); });
  EXPECT_NE(message.find("strategy: strategy2"), std::string::npos) << message;
  EXPECT_NE(message.find("on a floor map use none or strategy1"), std::string::npos) << message;
}

TEST(FloorPlanning, RandomScenariosOnTheFlatKeepClearOfEveryWallAndOfEachOther) {
  const auto file = std::make_shared<const map::MapFile>(map::load_map_file(kFlat));
  const V max = file->grid.max_mm();
  int scenarios = 0, bent = 0, sequential = 0, moved = 0;
  for (StaticStrategy strategy : {StaticStrategy::kNone, StaticStrategy::kStrategy1}) {
    for (bool avoid : {true, false}) {
      const PlanningProblem problem = problem_on(file, strategy, avoid);
      for (int s = 0; s < 40; ++s) {
        std::mt19937_64 rng(100 * static_cast<std::uint64_t>(strategy) + 7 * s + avoid);
        const int n = 1 + static_cast<int>(testing::u01(rng) * 6);
        const auto starts = testing::random_starts(rng, problem, n, max.x(), 2 * 80.0 + 1e-3);
        ASSERT_EQ(static_cast<int>(starts.size()), n);
        std::vector<V> targets;
        for (const auto& st : starts) {
          if (testing::u01(rng) < 0.6) {
            const double a = testing::uniform(rng, 0, 2 * testing::kPi);
            targets.push_back(st + testing::uniform(rng, 0, 900) * V(std::cos(a), std::sin(a)));
          } else {
            targets.emplace_back(testing::uniform(rng, 0, max.x()),
                                 testing::uniform(rng, 0, max.y()));
          }
        }
        const SwarmMoves plan = plan_iteration(problem, starts, targets, flat_field(), rng);
        SCOPED_TRACE("strategy " + to_string(strategy) + (avoid ? " robots" : " points") +
                     " scenario " + std::to_string(s));
        ASSERT_EQ(testing::check_plan(problem, starts, plan, 0.0, max.x()), "");
        ASSERT_GE(clearance_of_plan(*file, plan), problem.clearance_mm() - 1e-6);
        for (const auto& rp : plan.robots) {
          ASSERT_TRUE(problem.point_is_free(rp.final_target_mm));
          bent += rp.waypoints_mm.size() > 2;
          moved += rp.target_changed;
        }
        sequential += plan.mode == MoveMode::kSequential;
        ++scenarios;
      }
    }
  }
  EXPECT_EQ(scenarios, 160);
  EXPECT_GT(bent, 20);       // walls bend paths
  EXPECT_GT(moved, 20);      // targets in walls and furniture are moved
  EXPECT_GT(sequential, 5);  // robots meet
}

// A search stepping toward a goal in the other room (v_max per iteration) goes by the doorway: each
// step ends on free floor no farther than asked, and every point of every step keeps the robot's
// radius from the map's obstacle cells (map::clearance_mm, the simulator's truth); a step that
// fits on a free straight line is the straight step.
TEST(FloorPlanning, StepsTowardAGoalFollowThePathThroughTheDoorway) {
  const auto file = two_rooms(10);
  const PlanningProblem problem = problem_on(file, StaticStrategy::kNone);
  const V start(1000, 1400), goal(3800, 1400);  // the door is at y 600-1000 mm
  V at = start;
  double driven = 0.0, closest = std::numeric_limits<double>::infinity();
  bool through_door = false;
  for (int i = 0; i < 40 && (at - goal).norm() > 1e-6; ++i) {
    const V next = problem.step_along_path(at, goal, 500.0);
    EXPECT_TRUE(problem.point_is_free(next)) << next.transpose();
    EXPECT_LE((next - at).norm(), 500.0 + 1e-6);
    for (int k = 0; k <= 100; ++k) {
      closest = std::min(closest, map::clearance_mm(file->grid, at + (next - at) * (k / 100.0),
                                                    200.0, file->unknown_is_free));
    }
    through_door = through_door || (next.x() > 2300 && next.x() < 2600 && next.y() < 1000);
    driven += (next - at).norm();
    at = next;
  }
  EXPECT_NEAR((at - goal).norm(), 0.0, 1e-6);
  EXPECT_TRUE(through_door);
  EXPECT_GE(closest, 80.0) << "closest approach to a wall";
  EXPECT_GT(driven, (goal - start).norm() + 150.0);  // down to the door and back up: 2973 mm
  EXPECT_EQ(problem.step_along_path(V(500, 500), V(1500, 500), 300.0), V(800, 500));
}

// On a floor map "free" means where the robots can get to: the other room of a wall without a
// doorway is free floor in the map but not free for the planner.
TEST(FloorPlanning, TheOtherRoomIsFreeFloorButOutOfReachWithoutADoorway) {
  const auto file = two_rooms(0);
  const PlanningProblem problem = problem_on(file, StaticStrategy::kNone);
  const V mine(1000, 800), theirs(3800, 800);
  EXPECT_EQ(file->grid.at(*file->grid.cell_of(theirs)), map::Cell::kFree);
  EXPECT_TRUE(problem.point_is_free(mine));
  EXPECT_FALSE(problem.point_is_free(theirs));
  EXPECT_FALSE(problem.point_is_free(V(2420, 800)));  // in the wall
}

// A scenario names a floor map as its map_file (the arena is the map's extent): the plan goes round
// the walls, the picture draws the map, and the scenario written back names the map by path and
// digest and reads back to the same floor.
TEST(FloorPlanning, AScenarioOnTheFlatsMapPlansWritesAndReadsBack) {
  const std::string text = R"({"map_file": ")" + kFlat + R"(", "robot_radius_mm": 80,
      "strategy": "none", "collision_avoidance": true, "seed": 3,
      "robots": [{"id": 1, "position_mm": [1000, 1500], "target_mm": [6500, 6000]},
                 {"id": 2, "position_mm": [1600, 1500], "target_mm": [1600, 2500]}]})";
  const Scenario scenario = parse_scenario(ConfigNode::parse(text, "flat-scenario.json"), "/");
  ASSERT_TRUE(scenario.map.floor());
  EXPECT_EQ(scenario.map.arena().vertices_mm[2], scenario.map.floor()->grid.max_mm());
  const SwarmMoves plan = plan_scenario(scenario);
  ASSERT_EQ(plan.robots.size(), 2u);
  EXPECT_GT(plan.robots[0].waypoints_mm.size(), 2u);  // round the walls
  EXPECT_GT(clearance_of_plan(*scenario.map.floor(), plan), 80.0);
  const PlanningProblem problem(scenario.map, scenario.options);
  const std::string svg = render_svg(problem, &scenario, &plan);
  EXPECT_NE(svg.find("class=\"map-obstacles\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"inflation\""), std::string::npos);

  const nlohmann::json written = scenario_to_json(scenario);
  ASSERT_TRUE(written.contains("map_file")) << written.dump();
  EXPECT_EQ(written["map_file"]["digest"], scenario.map.floor()->digest);
  const Scenario back = parse_scenario(ConfigNode::from_json(written, "copy"), "/");
  ASSERT_TRUE(back.map.floor());
  EXPECT_EQ(back.map.floor()->digest, scenario.map.floor()->digest);
  EXPECT_EQ(plan_to_json(plan_scenario(back), {1, 2}), plan_to_json(plan, {1, 2}));

  auto error = [](const std::string& json) {
    try {
      parse_scenario(ConfigNode::parse(json, "bad.json"), "/");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(error(R"({"map_file": 5, "robots": []})").find("bad.json: map_file: must name"),
            std::string::npos);
  EXPECT_NE(
      error(R"({"map_file": "/no/such/floor.yaml", "robots": []})").find("/no/such/floor.yaml"),
      std::string::npos);
}

}  // namespace
}  // namespace swarm::planning
