// Bad input: every malformed map, option or robot gives an InputError that names the culprit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "swarm/core/error.hpp"
#include "swarm/planning/plan.hpp"
#include "test_support.hpp"

namespace swarm::planning {
namespace {

using testing::error_of;
using V = Eigen::Vector2d;

Polygon square(double cx, double cy, double half, std::string name = "box") {
  return rectangle(cx - half, cy - half, cx + half, cy + half, std::move(name));
}

const Polygon kArena = rectangle(0, 0, 5000, 5000);

TEST(ObstacleMap, AcceptsConvexAndConcaveInEitherOrientation) {
  Polygon ccw = square(1000, 1000, 200);
  Polygon cw = ccw;
  std::reverse(cw.vertices_mm.begin(), cw.vertices_mm.end());
  Polygon l{"L",
            {{3000, 3000}, {3600, 3000}, {3600, 3200}, {3200, 3200}, {3200, 3600}, {3000, 3600}}};
  const ObstacleMap map(kArena, {ccw, cw, l});
  EXPECT_EQ(map.obstacles().size(), 3u);
  EXPECT_TRUE(map.repairs().empty());
  EXPECT_TRUE(map.arena_is_rectangle());
}

TEST(ObstacleMap, TooFewVerticesNamesTheObstacle) {
  const std::string e = error_of([] {
    ObstacleMap(kArena, {square(1000, 1000, 100), Polygon{"stick", {{1, 1}, {2, 2}}}}, "map.json");
  });
  EXPECT_NE(e.find("map.json"), std::string::npos) << e;
  EXPECT_NE(e.find("obstacles[1] \"stick\""), std::string::npos) << e;
  EXPECT_NE(e.find("at least 3"), std::string::npos) << e;
}

TEST(ObstacleMap, NonFiniteCoordinateNamesTheVertex) {
  Polygon p = square(1000, 1000, 100, "nan");
  p.vertices_mm[2].x() = std::numeric_limits<double>::quiet_NaN();
  const std::string e = error_of([&] { ObstacleMap(kArena, {p}); });
  EXPECT_NE(e.find("obstacles[0] \"nan\".vertices_mm[2]"), std::string::npos) << e;
  EXPECT_NE(e.find("finite"), std::string::npos) << e;
}

TEST(ObstacleMap, SelfIntersectingBowtieIsRejected) {
  const Polygon bowtie{"bowtie", {{0 + 1000, 1000}, {1400, 1400}, {1400, 1000}, {1000, 1400}}};
  const std::string e = error_of([&] { ObstacleMap(kArena, {bowtie}); });
  EXPECT_NE(e.find("obstacles[0] \"bowtie\""), std::string::npos) << e;
  EXPECT_NE(e.find("self-intersecting"), std::string::npos) << e;
}

TEST(ObstacleMap, CollinearPolygonHasZeroArea) {
  const std::string e = error_of([] {
    ObstacleMap(kArena, {Polygon{"flat", {{0, 0}, {100, 100}, {200, 200}}}});
  });
  EXPECT_NE(e.find("zero area"), std::string::npos) << e;
}

TEST(ObstacleMap, ObstacleOutsideTheArenaIsRejected) {
  const std::string e = error_of([] {
    ObstacleMap(kArena, {square(1000, 1000, 100), square(7000, 1000, 100, "far")});
  });
  EXPECT_NE(e.find("obstacles[1] \"far\""), std::string::npos) << e;
  EXPECT_NE(e.find("outside the arena"), std::string::npos) << e;
  // Partly outside is fine: only the part inside matters.
  EXPECT_NO_THROW(ObstacleMap(kArena, {square(5000, 2500, 300)}));
}

TEST(ObstacleMap, RepeatedAndClosingVerticesAreNormalised) {
  Polygon p = square(1000, 1000, 100, "dup");
  p.vertices_mm.insert(p.vertices_mm.begin() + 1, p.vertices_mm[1]);
  p.vertices_mm.push_back(p.vertices_mm.front());  // explicitly closed: part of the format
  const ObstacleMap map(kArena, {p});
  EXPECT_EQ(map.obstacles()[0].vertices_mm.size(), 4u);
  ASSERT_EQ(map.repairs().size(), 1u);
  EXPECT_NE(map.repairs()[0].find("obstacles[0] \"dup\""), std::string::npos);
}

TEST(ObstacleMap, BadArenaIsNamed) {
  const std::string e = error_of([] { ObstacleMap(Polygon{"", {{0, 0}, {10, 0}}}, {}); });
  EXPECT_NE(e.find("arena"), std::string::npos) << e;
}

TEST(PlanningProblem, RejectsBadOptionsNamingThem) {
  const ObstacleMap map(kArena, {});
  PlanningOptions o;
  o.repulsion_scale = 0.0;
  EXPECT_NE(error_of([&] { PlanningProblem(map, o); }).find("repulsion_scale"), std::string::npos);
  o = PlanningOptions{};
  o.robot_radius_mm = -5;
  EXPECT_NE(error_of([&] { PlanningProblem(map, o); }).find("robot_radius_mm"), std::string::npos);
  o = PlanningOptions{};
  o.strategy1_max_tries = 0;
  EXPECT_NE(error_of([&] { PlanningProblem(map, o); }).find("strategy1_max_tries"),
            std::string::npos);
}

TEST(PlanningProblem, ObstaclesLeavingNoFreeSpaceAreRejected) {
  const ObstacleMap map(kArena, {rectangle(-10, -10, 5010, 5010, "everything")});
  const std::string e = error_of([&] { PlanningProblem(map, PlanningOptions{}); });
  EXPECT_NE(e.find("no free space"), std::string::npos) << e;
}

class BadRobots : public ::testing::Test {
 protected:
  PlanningProblem problem{ObstacleMap(kArena, {square(1000, 1000, 200, "pillar")}),
                          PlanningOptions{}};
  Rng rng{1};
  Sampler sample = [](const V&) { return 0.0; };
  std::string plan(const std::vector<V>& starts, const std::vector<V>& targets) {
    return error_of([&] { plan_iteration(problem, starts, targets, sample, rng); });
  }
};

TEST_F(BadRobots, StartInsideAnObstacleNamesRobotAndObstacle) {
  const std::string e = plan({{3000, 3000}, {1000, 1050}}, {{3000, 3100}, {0, 0}});
  EXPECT_NE(e.find("robots[1].position_mm"), std::string::npos) << e;
  EXPECT_NE(e.find("obstacles[0] \"pillar\""), std::string::npos) << e;
}

TEST_F(BadRobots, OverlappingStartsNameBothRobots) {
  const std::string e =
      plan({{3000, 3000}, {4000, 4000}, {3100, 3000}}, {{3000, 3100}, {4000, 4000}, {0, 0}});
  EXPECT_NE(e.find("robots[0], robots[2]"), std::string::npos) << e;
  EXPECT_NE(e.find("overlapping"), std::string::npos) << e;
}

TEST_F(BadRobots, NonFiniteTargetAndSizeMismatch) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(plan({{3000, 3000}}, {{nan, 1}}).find("robots[0].target_mm"), std::string::npos);
  EXPECT_NE(plan({{3000, 3000}}, {}).find("one entry per robot"), std::string::npos);
  EXPECT_NE(plan({{-50, 3000}}, {{1, 1}}).find("outside the arena"), std::string::npos);
}

}  // namespace
}  // namespace swarm::planning
