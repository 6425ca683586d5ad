// The planner core without DDS: targets + positions -> IterationPlan message.
#include "swarm/planner/iteration_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner_test_support.hpp"

namespace swarm::planner {
namespace {

using test::config_from;
using test::targets;
using test::with_starts;
using test::world_json;

Eigen::Vector2d goal(const swarm::msg::RobotPlan& p) { return {p.goal().x_mm(), p.goal().y_mm()}; }
Eigen::Vector2d first_waypoint(const swarm::msg::RobotPlan& p) {
  return {p.waypoints().front().x_mm(), p.waypoints().front().y_mm()};
}
std::string reason(const swarm::msg::RobotPlan& p) { return p.reason().to_string(); }

TEST(IterationPlanner, PointRobotsOnAnEmptyFloorGetTheirTargetsUnchanged) {
  const IterationPlanner planner(
      config_from("{" + world_json(false) + R"(, "collision_avoidance": false})"));
  ASSERT_TRUE(planner.pass_through());
  // Targets on the arena's edge too: the optimizer clamps to [min, max], and the in-process
  // experiment executes them exactly.
  const auto t =
      targets(4, {{1, {0.0, 5000.0}}, {2, {2500.123456789, 2500.0}}, {3, {5000.0, 0.0}}});
  const auto out = planner.plan(t, {{1, {1100.0, 400.0}}});
  ASSERT_EQ(out.message.plans().size(), 3u);
  EXPECT_EQ(out.message.iteration(), 4u);
  EXPECT_FALSE(out.message.sequential());
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& p = out.message.plans()[i];
    EXPECT_EQ(p.robot_id(), t.targets()[i].robot_id());
    EXPECT_EQ(p.goal().x_mm(), t.targets()[i].target().x_mm());  // bit for bit
    EXPECT_EQ(p.goal().y_mm(), t.targets()[i].target().y_mm());
    EXPECT_EQ(p.decision(), swarm::msg::DECISION_DIRECT);
    EXPECT_EQ(p.move_slot(), 0u);
    EXPECT_EQ(p.waypoints().size(), 2u);
    EXPECT_NEAR(p.path_length_mm(), (goal(p) - first_waypoint(p)).norm(), 1e-9);
  }
  EXPECT_EQ(first_waypoint(out.message.plans()[0]), Eigen::Vector2d(1100.0, 400.0));  // its pose
  EXPECT_EQ(first_waypoint(out.message.plans()[1]), Eigen::Vector2d(2500.0, 300.0));  // its start
  EXPECT_EQ(out.rejected, 0u);
}

TEST(IterationPlanner, ClearTargetsWithCollisionAvoidanceAreDirect) {
  const IterationPlanner planner(config_from("{" + world_json(false) + "}"));
  EXPECT_FALSE(planner.pass_through());
  const auto out =
      planner.plan(targets(1, {{1, {1000, 2000}}, {2, {2500, 2000}}, {3, {4000, 2000}}}), {});
  ASSERT_EQ(out.message.plans().size(), 3u);
  for (const auto& p : out.message.plans()) {
    EXPECT_EQ(p.decision(), swarm::msg::DECISION_DIRECT) << reason(p);
    EXPECT_NEAR(goal(p).x(), p.requested().x_mm(), 1e-9);
    EXPECT_NEAR(goal(p).y(), 2000.0, 1e-9);
    EXPECT_NEAR(p.path_length_mm(), 1700.0, 1e-6);
    EXPECT_EQ(reason(p), "");
  }
}

TEST(IterationPlanner, BadTargetsHoldTheirRobotWhereItIs) {
  const IterationPlanner planner(config_from("{" + world_json(false) + "}"));
  const auto t = targets(2, {{1, {-10.0, 2000.0}},     // outside the arena
                             {2, {NAN, 1000.0}},       // not finite
                             {3, {4000.0, 6000.0}},    // outside
                             {9, {2000.0, 2000.0}},    // not in the world, but seen
                             {8, {2000.0, 2000.0}},    // not in the world, never seen: dropped
                             {1, {1000.0, 1000.0}}});  // second target of robot 1: dropped
  const Positions poses{{1, {1010.0, 310.0}}, {9, {3000.0, 3000.0}}};
  const auto out = planner.plan(t, poses);
  EXPECT_EQ(out.rejected, 6u);
  EXPECT_EQ(out.problems.size(), 6u);
  ASSERT_EQ(out.message.plans().size(), 4u);
  const std::vector<Eigen::Vector2d> where{
      {1010.0, 310.0}, {2500.0, 300.0}, {4000.0, 300.0}, {3000.0, 3000.0}};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& p = out.message.plans()[i];
    EXPECT_EQ(goal(p), where[i]) << p.robot_id();
    EXPECT_EQ(p.decision(), swarm::msg::DECISION_DIRECT);
    EXPECT_EQ(reason(p).rfind("rejected: ", 0), 0u) << reason(p);
    EXPECT_EQ(p.path_length_mm(), 0.0);
  }
  EXPECT_NE(reason(out.message.plans()[0]).find("outside the arena"), std::string::npos);
  EXPECT_NE(reason(out.message.plans()[1]).find("not finite"), std::string::npos);
  EXPECT_NE(reason(out.message.plans()[3]).find("not in the world"), std::string::npos);
}

TEST(IterationPlanner, OneBadTargetDoesNotStopTheOthers) {
  const IterationPlanner planner(config_from("{" + world_json(false) + "}"));
  const auto out = planner.plan(targets(3, {{1, {NAN, NAN}}, {2, {2500, 1500}}}), {});
  ASSERT_EQ(out.message.plans().size(), 2u);
  EXPECT_EQ(goal(out.message.plans()[0]), Eigen::Vector2d(1000, 300));
  EXPECT_NEAR((goal(out.message.plans()[1]) - Eigen::Vector2d(2500, 1500)).norm(), 0.0, 1e-9);
  EXPECT_EQ(out.rejected, 1u);
}

TEST(IterationPlanner, RobotsStartWhereTheirTargetsSayNotAtTheirPoses) {
  // The poses lag (as localization's do under an afap clock): the targets' starts win; a target
  // without a finite start falls back to the pose, and a start outside the arena is clamped.
  const IterationPlanner planner(
      config_from("{" + world_json(false) + R"(, "collision_avoidance": false})"));
  auto t = with_starts(targets(5, {{1, {500, 4500}}, {2, {2500, 2500}}, {3, {4000, 4000}}}),
                       {{1, {1500, 1500}}, {2, {NAN, 1600}}, {3, {5003, 1700}}});
  const Positions poses{{1, {1100, 400}}, {2, {2600, 400}}, {3, {3900, 400}}};
  const auto out = planner.plan(t, poses);
  ASSERT_EQ(out.message.plans().size(), 3u);
  EXPECT_EQ(first_waypoint(out.message.plans()[0]), Eigen::Vector2d(1500, 1500));
  EXPECT_EQ(first_waypoint(out.message.plans()[1]), Eigen::Vector2d(2600, 400));  // its pose
  EXPECT_EQ(first_waypoint(out.message.plans()[2]), Eigen::Vector2d(5000, 1700));
  t.targets()[0].has_start(false);  // a start not marked as known is not used
  EXPECT_EQ(first_waypoint(planner.plan(t, poses).message.plans()[0]), Eigen::Vector2d(1100, 400));
  // With collision avoidance too: the plan is the same whatever the poses say.
  const IterationPlanner avoiding(config_from("{" + world_json(false) + "}"));
  const auto s = with_starts(targets(5, {{1, {1000, 2000}}, {2, {2500, 2000}}, {3, {4000, 2000}}}),
                             {{1, {1000, 900}}, {2, {2500, 900}}, {3, {4000, 900}}});
  const auto a = avoiding.plan(s, poses).message, b = avoiding.plan(s, {}).message;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(first_waypoint(a.plans()[i]), first_waypoint(b.plans()[i]));
    EXPECT_EQ(first_waypoint(a.plans()[i]).y(), 900.0);
    EXPECT_EQ(goal(a.plans()[i]), goal(b.plans()[i]));
  }
}

TEST(IterationPlanner, PosesOutsideTheArenaAreClampedSoPlansStayInside) {
  const IterationPlanner planner(
      config_from("{" + world_json(false) + R"(, "collision_avoidance": false})"));
  const auto out = planner.plan(targets(0, {{1, {500, 500}}}), {{1, {-3.0, 5002.0}}});
  ASSERT_EQ(out.message.plans().size(), 1u);
  EXPECT_EQ(first_waypoint(out.message.plans()[0]), Eigen::Vector2d(0.0, 5000.0));
}

TEST(IterationPlanner, CoincidentTargetsAreRepelledToTwoRadiiApart) {
  const IterationPlanner planner(config_from("{" + world_json(false) + "}"));
  const auto out =
      planner.plan(targets(5, {{1, {2500, 2500}}, {2, {2500, 2500}}, {3, {2500, 2500}}}), {});
  ASSERT_EQ(out.message.plans().size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(out.message.plans()[i].decision(), swarm::msg::DECISION_REPELLED);
    EXPECT_NE(reason(out.message.plans()[i]).find("end_point_arranged"), std::string::npos);
    for (std::size_t j = i + 1; j < 3; ++j) {
      EXPECT_GE((goal(out.message.plans()[i]) - goal(out.message.plans()[j])).norm(), 160.0 - 1e-6);
    }
  }
}

TEST(IterationPlanner, ReplanningAnIterationGivesTheSamePlanAndIterationsDiffer) {
  const IterationPlanner planner(config_from("{" + world_json(false) + "}"));
  const auto t = targets(11, {{1, {2500, 2500}}, {2, {2500, 2500}}, {3, {2500, 2500}}});
  const auto a = planner.plan(t, {});
  const IterationPlanner restarted(config_from("{" + world_json(false) + "}"));
  const auto b = restarted.plan(t, {});
  ASSERT_EQ(a.message.plans().size(), b.message.plans().size());
  for (std::size_t i = 0; i < a.message.plans().size(); ++i) {
    EXPECT_EQ(goal(a.message.plans()[i]), goal(b.message.plans()[i]));
  }
  EXPECT_NE(planner.iteration_seed(11), planner.iteration_seed(12));
  const IterationPlanner other_world(config_from("{" + world_json(false, 8) + "}"));
  EXPECT_NE(planner.iteration_seed(11), other_world.iteration_seed(11));
  // Coincident points get random directions: another iteration's seed arranges them differently.
  auto t12 = t;
  t12.iteration(12);
  const auto c = planner.plan(t12, {});
  EXPECT_NE(goal(a.message.plans()[0]), goal(c.message.plans()[0]));
}

TEST(IterationPlanner, TargetInsideAnObstacleGetsAGoalOutsideIt) {
  // (2500, 1100) is inside the default map's south triangle.
  for (const char* strategy : {"none", "strategy1", "strategy2"}) {
    const IterationPlanner planner(
        config_from("{" + world_json(true) + R"(, "strategy": ")" + strategy + "\"}"));
    const auto out = planner.plan(targets(1, {{2, {2500, 1100}}}), {});
    ASSERT_EQ(out.message.plans().size(), 1u) << strategy;
    const auto& p = out.message.plans()[0];
    EXPECT_GT((goal(p) - Eigen::Vector2d(2500, 1100)).norm(), 1.0) << strategy;
    EXPECT_TRUE(planner.problem().point_is_free(goal(p))) << strategy << " " << goal(p).transpose();
    EXPECT_NE(reason(p), "") << strategy;
    for (std::size_t k = 1; k < p.waypoints().size(); ++k) {
      const Eigen::Vector2d a{p.waypoints()[k - 1].x_mm(), p.waypoints()[k - 1].y_mm()};
      const Eigen::Vector2d b{p.waypoints()[k].x_mm(), p.waypoints()[k].y_mm()};
      EXPECT_TRUE(planner.problem().segment_is_free(a, b)) << strategy << " leg " << k;
    }
    if (std::string(strategy) == "strategy1") {
      EXPECT_EQ(p.decision(), swarm::msg::DECISION_RANDOM_STEP);
    }
    if (std::string(strategy) == "strategy2") {
      EXPECT_EQ(p.decision(), swarm::msg::DECISION_CIRCUMNAVIGATE);
      EXPECT_GT(p.sample_points().size(), 10u);
    }
  }
}

TEST(IterationPlanner, PathsThroughAnotherRobotsStartMoveInSlots) {
  const IterationPlanner planner(config_from("{" + world_json(false) + "}"));
  // Robot 1 drives right through robot 2's start; robot 2 moves up out of the way.
  const auto out =
      planner.plan(targets(1, {{1, {4000, 300}}, {2, {2500, 1500}}}), {{3, {4000, 1500}}});
  ASSERT_TRUE(out.message.sequential());
  ASSERT_EQ(out.message.plans().size(), 2u);
  const auto& p1 = out.message.plans()[0];
  const auto& p2 = out.message.plans()[1];
  EXPECT_EQ(p2.move_slot(), 1u);  // robot 2 must get out of the way first
  EXPECT_EQ(p1.move_slot(), 2u);
  EXPECT_NEAR((goal(p1) - Eigen::Vector2d(4000, 300)).norm(), 0.0, 1e-6);
}

TEST(IterationPlanner, RobotsWithoutATargetAreObstaclesForTheOthers) {
  const IterationPlanner planner(config_from("{" + world_json(false) + "}"));
  // Robot 2 is lost (no target) and stands at (2500, 300): robot 1's target is on top of it.
  const auto out = planner.plan(targets(1, {{1, {2500, 300}}}), {});
  ASSERT_EQ(out.message.plans().size(), 1u);
  EXPECT_GE((goal(out.message.plans()[0]) - Eigen::Vector2d(2500, 300)).norm(), 160.0 - 1e-6);
  EXPECT_NE(out.message.plans()[0].decision(), swarm::msg::DECISION_DIRECT);
  EXPECT_NE(reason(out.message.plans()[0]).find("standing robot"), std::string::npos)
      << reason(out.message.plans()[0]);
}

TEST(IterationPlanner, RobotsHeldForABadTargetAreObstaclesToo) {
  const IterationPlanner planner(config_from("{" + world_json(false) + "}"));
  // Robot 2's target is bad, so it holds at (2500, 300); robot 3 aims 50 mm from it.
  const auto out = planner.plan(targets(1, {{2, {NAN, 0}}, {3, {2550, 300}}}), {});
  ASSERT_EQ(out.message.plans().size(), 2u);
  EXPECT_EQ(goal(out.message.plans()[0]), Eigen::Vector2d(2500, 300));
  EXPECT_GE((goal(out.message.plans()[1]) - Eigen::Vector2d(2500, 300)).norm(), 160.0 - 1e-6);
  EXPECT_FALSE(out.fallback);
}

TEST(IterationPlanner, OverlappingStartsHoldEveryRobot) {
  const IterationPlanner planner(config_from("{" + world_json(false) + "}"));
  const auto out = planner.plan(targets(1, {{1, {1000, 2000}}, {2, {2500, 2000}}}),
                                {{1, {2450, 300}}});  // 50 mm from robot 2: overlapping
  EXPECT_TRUE(out.fallback);
  ASSERT_EQ(out.message.plans().size(), 2u);
  EXPECT_EQ(goal(out.message.plans()[0]), Eigen::Vector2d(2450, 300));
  EXPECT_EQ(goal(out.message.plans()[1]), Eigen::Vector2d(2500, 300));
  EXPECT_NE(reason(out.message.plans()[0]).find("rejected: planning failed"), std::string::npos);
}

TEST(IterationGate, PlansEachIterationOncePerRun) {
  IterationGate gate;
  EXPECT_EQ(gate.check("a", 0), IterationGate::Verdict::kPlan);
  gate.mark_planned("a", 0);
  EXPECT_EQ(gate.check("a", 0), IterationGate::Verdict::kAlreadyPlanned);
  EXPECT_EQ(gate.check("a", 1), IterationGate::Verdict::kPlan);
  gate.mark_planned("a", 3);
  EXPECT_EQ(gate.check("a", 2), IterationGate::Verdict::kStale);
  EXPECT_EQ(gate.check("b", 0), IterationGate::Verdict::kPlan);
}

TEST(IterationPlanner, StartsOverlappingByAFewMillimetresArePlannedWithASmallerRadius) {
  // Two robots that stopped within their arrival tolerance 159.6 mm apart (2R = 160): the library
  // refuses such starts; holding every robot would repeat every iteration until the run stalls.
  const IterationPlanner planner(config_from("{" + world_json(false) + "}"));
  const auto t = targets(5, {{1, {1000, 3000}}, {2, {4000, 3000}}, {3, {2500, 4000}}});
  const auto out =
      planner.plan(t, {{1, {2000.0, 2000.0}}, {2, {2159.6, 2000.0}}, {3, {2500, 1000}}});
  EXPECT_FALSE(out.fallback);
  ASSERT_EQ(out.message.plans().size(), 3u);
  for (const auto& p : out.message.plans())
    EXPECT_NE(p.decision(), swarm::msg::DECISION_UNREACHABLE);
  bool said = false;
  for (const auto& line : out.problems)
    said |= line.find("planned with R = 79.79") != std::string::npos;
  EXPECT_TRUE(said);
  EXPECT_EQ(out.rejected, 0u);
}

TEST(IterationPlanner, StartsOverlappingByMoreThanTheToleranceHoldEveryRobot) {
  const IterationPlanner planner(
      config_from("{" + world_json(false) + R"(, "start_overlap_tolerance_mm": 20})"));
  const auto t = targets(5, {{1, {1000, 3000}}, {2, {4000, 3000}}, {3, {2500, 4000}}});
  const auto out =
      planner.plan(t, {{1, {2000.0, 2000.0}}, {2, {2130.0, 2000.0}}, {3, {2500, 1000}}});
  EXPECT_TRUE(out.fallback);
}

}  // namespace
}  // namespace swarm::planner
