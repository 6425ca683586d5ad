// Hand-made cases from the issue: the concave "U" trap, a target inside an obstacle, a start
// touching an obstacle, two robots swapping places in a corridor; plus Algorithm 1's cap and
// Algorithm 2 on coincident end points.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace swarm::planning {
namespace {

using testing::V;
constexpr double kR = 80.0;

using testing::u_trap;

PlanningProblem make(std::vector<Polygon> obstacles, StaticStrategy strategy, bool avoidance = true,
                     int tries = 100) {
  PlanningOptions o;
  o.strategy = strategy;
  o.collision_avoidance = avoidance;
  o.robot_radius_mm = kR;
  o.strategy1_max_tries = tries;
  return PlanningProblem(ObstacleMap(rectangle(0, 0, 5000, 5000), std::move(obstacles)), o);
}

const Sampler kTowardBelow = [](const V& p) { return -(p - V(2500, 1000)).norm() / 100.0; };

bool has_reason(const RobotMove& rp, ChangeReason r) {
  for (const auto& c : rp.changes) {
    if (c.reason == r) return true;
  }
  return false;
}

TEST(UTrap, StrategyNoneLeavesThroughTheOpening) {
  const auto problem = make({u_trap()}, StaticStrategy::kNone);
  Rng rng(1);
  const std::vector<V> starts{{2500, 2500}};
  const auto plan = plan_iteration(problem, starts, {{2500, 1500}}, kTowardBelow, rng);
  ASSERT_EQ(testing::check_plan(problem, starts, plan, 0, 5000), "");
  const auto& rp = plan.robots[0];
  EXPECT_EQ(rp.decision, StaticDecision::kRouted);
  EXPECT_FALSE(rp.target_changed);
  double top = 0;
  for (const auto& w : rp.waypoints_mm) top = std::max(top, w.y());
  EXPECT_GT(top, 3000 + kR);            // climbed out over the arms
  EXPECT_GT(rp.driven_mm, 2 * 1000.0);  // far longer than the 1 m straight line
}

TEST(UTrap, Strategy1TakesARandomStepOfTheDiameter) {
  const auto problem = make({u_trap()}, StaticStrategy::kStrategy1);
  Rng rng(3);
  const std::vector<V> starts{{2500, 2500}};
  const auto plan = plan_iteration(problem, starts, {{2500, 1500}}, kTowardBelow, rng);
  ASSERT_EQ(testing::check_plan(problem, starts, plan, 0, 5000), "");
  const auto& rp = plan.robots[0];
  EXPECT_EQ(rp.decision, StaticDecision::kStrategy1);
  EXPECT_EQ(rp.hit_obstacle, 0);
  EXPECT_GE(rp.strategy1_tries, 1);
  ASSERT_EQ(rp.waypoints_mm.size(), 2u);
  EXPECT_NEAR((rp.final_target_mm - starts[0]).norm(), problem.expanded_diameter_mm(0), 1e-6);
  EXPECT_TRUE(has_reason(rp, ChangeReason::kStrategy1RandomStep));
  EXPECT_TRUE(problem.segment_is_free(starts[0], rp.final_target_mm));
}

TEST(UTrap, Strategy2CircumnavigatesAndTakesTheShorterWayToTheStrongestSample) {
  const auto problem = make({u_trap()}, StaticStrategy::kStrategy2);
  Rng rng(1);
  const std::vector<V> starts{{2500, 2500}};
  const auto plan = plan_iteration(problem, starts, {{2500, 1500}}, kTowardBelow, rng);
  ASSERT_EQ(testing::check_plan(problem, starts, plan, 0, 5000), "");
  const auto& rp = plan.robots[0];
  EXPECT_EQ(rp.decision, StaticDecision::kStrategy2);
  ASSERT_GT(rp.boundary_samples.size(), 20u);
  const auto best =
      std::max_element(rp.boundary_samples.begin(), rp.boundary_samples.end(),
                       [](const auto& a, const auto& b) { return a.value_dbm < b.value_dbm; });
  EXPECT_EQ(rp.final_target_mm, best->position_mm);
  ASSERT_TRUE(rp.final_value_dbm.has_value());
  EXPECT_EQ(*rp.final_value_dbm, best->value_dbm);
  EXPECT_LT(rp.final_target_mm.y(), 2000 - kR);  // the strongest point is under the U
  EXPECT_NEAR(rp.final_target_mm.x(), 2500, 100);
  // Hit point at arc 0: driven = approach + full loop + the shorter way round.
  const double hit_to_start = (rp.boundary_samples.front().position_mm - starts[0]).norm();
  double perimeter = 0;
  for (std::size_t i = 0; i + 1 < rp.boundary_samples.size(); ++i)
    perimeter = rp.boundary_samples[i + 1].arc_mm;
  const double spacing = rp.boundary_samples[1].arc_mm;
  EXPECT_NEAR(spacing, problem.options().boundary_sample_spacing_mm, 1e-9);
  const double shorter = std::min(best->arc_mm, (perimeter + spacing) - best->arc_mm);
  EXPECT_GT(rp.driven_mm, hit_to_start + perimeter + shorter - spacing);
  EXPECT_LT(rp.driven_mm, hit_to_start + perimeter + spacing + shorter + spacing);
}

TEST(TargetInsideObstacle, EachStrategyEndsOutsideIt) {
  for (StaticStrategy s :
       {StaticStrategy::kNone, StaticStrategy::kStrategy1, StaticStrategy::kStrategy2}) {
    const auto problem = make({rectangle(2000, 2000, 2600, 2600, "block")}, s);
    Rng rng(5);
    const std::vector<V> starts{{1000, 2300}};
    const auto plan = plan_iteration(problem, starts, {{2200, 2300}}, kTowardBelow, rng);
    ASSERT_EQ(testing::check_plan(problem, starts, plan, 0, 5000), "") << to_string(s);
    const auto& rp = plan.robots[0];
    EXPECT_TRUE(rp.target_changed);
    EXPECT_TRUE(problem.point_is_free(rp.final_target_mm)) << to_string(s);
    if (s == StaticStrategy::kNone) {
      EXPECT_TRUE(has_reason(rp, ChangeReason::kTargetInObstacle));
      EXPECT_NEAR(rp.final_target_mm.x(), 2000 - kR, 1.0);  // nearest free point, west face
    }
  }
}

TEST(EnclosedTarget, NearestReachablePointIsReported) {
  // A closed room of four walls; the target is inside, the robot outside.
  const auto problem =
      make({rectangle(2000, 2000, 3000, 2100, "s"), rectangle(2000, 2900, 3000, 3000, "n"),
            rectangle(2000, 2000, 2100, 3000, "w"), rectangle(2900, 2000, 3000, 3000, "e")},
           StaticStrategy::kNone);
  Rng rng(1);
  const std::vector<V> starts{{1000, 2500}};
  const auto plan = plan_iteration(problem, starts, {{2500, 2500}}, kTowardBelow, rng);
  ASSERT_EQ(testing::check_plan(problem, starts, plan, 0, 5000), "");
  const auto& rp = plan.robots[0];
  EXPECT_TRUE(has_reason(rp, ChangeReason::kUnreachable));
  EXPECT_NEAR(rp.final_target_mm.x(), 2000 - kR, 2.0);
}

TEST(Strategy1, CapReachedFallsBackToStoppingShort) {
  // Inside the closed room every random step of D_j hits a wall: the cap ends the loop.
  const auto problem =
      make({rectangle(2000, 2000, 3000, 2100, "s"), rectangle(2000, 2900, 3000, 3000, "n"),
            rectangle(2000, 2000, 2100, 3000, "w"), rectangle(2900, 2000, 3000, 3000, "e")},
           StaticStrategy::kStrategy1, true, 25);
  Rng rng(1);
  const std::vector<V> starts{{2500, 2500}};
  const auto plan = plan_iteration(problem, starts, {{2500, 1000}}, kTowardBelow, rng);
  ASSERT_EQ(testing::check_plan(problem, starts, plan, 0, 5000), "");
  const auto& rp = plan.robots[0];
  EXPECT_EQ(rp.strategy1_tries, 25);
  EXPECT_TRUE(has_reason(rp, ChangeReason::kStrategy1Fallback));
  EXPECT_NEAR(rp.final_target_mm.y(), 2100 + kR, 1.0);  // stopped short of the south wall
}

TEST(StartTouchingObstacle, BodyTouchingPlansNormally) {
  const auto problem =
      make({rectangle(2000, 2000, 2600, 2600, "block")}, StaticStrategy::kStrategy1);
  Rng rng(1);
  const std::vector<V> starts{{2000 - kR, 2300}};  // body touches the west face
  const auto plan = plan_iteration(problem, starts, {{1500, 2300}}, kTowardBelow, rng);
  ASSERT_EQ(testing::check_plan(problem, starts, plan, 0, 5000), "");
  EXPECT_FALSE(plan.robots[0].target_changed);
  EXPECT_EQ(plan.robots[0].decision, StaticDecision::kClear);
}

TEST(StartTouchingObstacle, BodyOverlappingGetsAnEscapeLeg) {
  const auto problem =
      make({rectangle(2000, 2000, 2600, 2600, "block")}, StaticStrategy::kStrategy1);
  Rng rng(1);
  const std::vector<V> starts{{2000 - kR / 2, 2300}};
  const auto plan = plan_iteration(problem, starts, {{1500, 2300}}, kTowardBelow, rng);
  const auto& rp = plan.robots[0];
  ASSERT_TRUE(has_reason(rp, ChangeReason::kStartRepaired));
  ASSERT_GE(rp.waypoints_mm.size(), 2u);
  EXPECT_TRUE(problem.point_is_free(rp.waypoints_mm[1]));
  EXPECT_NEAR(rp.waypoints_mm[1].x(), 2000 - kR, 2.0);
  EXPECT_EQ(rp.final_target_mm, V(1500, 2300));
}

TEST(StartTouchingObstacle, PointRobotOnTheBoundary) {
  const auto problem =
      make({rectangle(2000, 2000, 2600, 2600, "block")}, StaticStrategy::kStrategy2, false);
  Rng rng(1);
  const std::vector<V> starts{{2000, 2300}};
  const auto plan = plan_iteration(problem, starts, {{3000, 2300}}, kTowardBelow, rng);
  const auto& rp = plan.robots[0];
  EXPECT_TRUE(has_reason(rp, ChangeReason::kStartRepaired));
  EXPECT_EQ(rp.decision, StaticDecision::kStrategy2);
  EXPECT_FALSE(rp.boundary_samples.empty());
  for (std::size_t k = 1; k + 1 < rp.waypoints_mm.size(); ++k) {
    EXPECT_TRUE(problem.segment_is_free(rp.waypoints_mm[k], rp.waypoints_mm[k + 1]));
  }
}

// A corridor along x between two walls; gap = free width between the walls.
std::vector<Polygon> corridor(double gap) {
  return {rectangle(1000, 2000, 4000, 2400, "south wall"),
          rectangle(1000, 2400 + gap, 4000, 2800 + gap, "north wall")};
}

TEST(CorridorSwap, WideCorridorBothArriveInSequence) {
  const double gap = 8 * kR;
  const auto problem = make(corridor(gap), StaticStrategy::kNone);
  Rng rng(1);
  const double mid = 2400 + gap / 2;
  const std::vector<V> starts{{1500, mid}, {3500, mid}};
  const auto plan = plan_iteration(problem, starts, {starts[1], starts[0]}, kTowardBelow, rng);
  ASSERT_EQ(testing::check_plan(problem, starts, plan, 0, 5000), "");
  EXPECT_EQ(plan.mode, MoveMode::kSequential);
  EXPECT_EQ(plan.robots[0].final_target_mm, starts[1]);
  EXPECT_EQ(plan.robots[1].final_target_mm, starts[0]);
  EXPECT_EQ(plan.turn_order.size(), 3u);  // one robot parks, the other passes, the first finishes
}

TEST(CorridorSwap, NarrowCorridorCannotPassButStaysSafe) {
  const double gap = 3 * kR;
  const auto problem = make(corridor(gap), StaticStrategy::kNone);
  Rng rng(1);
  const double mid = 2400 + gap / 2;
  const std::vector<V> starts{{1500, mid}, {3500, mid}};
  const auto plan = plan_iteration(problem, starts, {starts[1], starts[0]}, kTowardBelow, rng);
  ASSERT_EQ(testing::check_plan(problem, starts, plan, 0, 5000), "");
  EXPECT_EQ(plan.mode, MoveMode::kSequential);
  int unreachable = 0;
  for (const auto& rp : plan.robots) unreachable += has_reason(rp, ChangeReason::kUnreachable);
  EXPECT_GE(unreachable, 1);
}

// Two robots that cannot pass in a corridor: the one that is blocked stops as close as its path
// lets it, which is exactly 2R from the other. Robots stop only within a tolerance of their goals,
// so with Algorithm 2's gap (the default launch's 12 mm) the stop keeps 2R + gap as well, and the
// next iteration never starts from robots closer than 2R. Gap 0 (the paper) keeps exactly 2R.
double blocked_stop_clearance(double gap_mm) {
  PlanningOptions o = make(corridor(3 * kR), StaticStrategy::kNone).options();
  o.arrangement_slack_mm = 20.0;
  o.arrangement_gap_mm = gap_mm;
  const PlanningProblem problem(ObstacleMap(rectangle(0, 0, 5000, 5000), corridor(3 * kR)), o);
  Rng rng(1);
  const double mid = 2400 + 1.5 * kR;
  const std::vector<V> starts{{1500, mid}, {3500, mid}};
  const auto plan = plan_iteration(problem, starts, {starts[1], starts[0]}, kTowardBelow, rng);
  EXPECT_EQ(testing::check_plan(problem, starts, plan, 0, 5000), "");
  EXPECT_EQ(plan.mode, MoveMode::kSequential);
  return (plan.robots[0].waypoints_mm.back() - plan.robots[1].waypoints_mm.back()).norm();
}

TEST(CorridorSwap, ABlockedRobotStopsTheArrangementGapBeyondTwoRadii) {
  const double paper = blocked_stop_clearance(0.0);
  EXPECT_NEAR(paper, 2 * kR, 1.0);  // as far as the path goes: touching
  const double with_gap = blocked_stop_clearance(12.0);
  EXPECT_GE(with_gap, 2 * kR + 12.0 - 1e-6);
  EXPECT_LT(with_gap, 2 * kR + 12.0 + 1.0);  // backed off no farther than it has to
}

TEST(Arrangement, CoincidentTargetsEndTwoRadiiApart) {
  const auto problem = make({}, StaticStrategy::kStrategy1);
  Rng rng(1);
  const std::vector<V> starts{{1000, 1000}, {4000, 1000}, {2500, 4000}};
  const auto plan = plan_iteration(problem, starts, {{2500, 2500}, {2500, 2500}, {2500, 2500}},
                                   kTowardBelow, rng);
  ASSERT_EQ(testing::check_plan(problem, starts, plan, 0, 5000), "");
  EXPECT_GT(plan.arrangement_sweeps, 0);
  int arranged = 0;
  for (const auto& rp : plan.robots) arranged += has_reason(rp, ChangeReason::kEndPointArranged);
  EXPECT_EQ(arranged, 3);
}

TEST(Arrangement, AGapKeepsEndPointsThatFarBeyondTwoRadii) {
  // Targets 161 mm apart are no conflict for the paper's 2R; robots that stop within 5 mm of
  // their goals could then end 151 mm apart. With a 12 mm gap every pair ends >= 2R + 12.
  for (double gap : {0.0, 12.0}) {
    PlanningOptions o;
    o.robot_radius_mm = kR;
    o.arrangement_slack_mm = 20.0;
    o.arrangement_gap_mm = gap;
    const PlanningProblem problem(ObstacleMap(rectangle(0, 0, 5000, 5000), {}), o);
    Rng rng(3);
    const std::vector<V> starts{{1000, 1000}, {4000, 1000}, {2500, 4000}};
    const std::vector<V> goals{{2500, 2500}, {2661, 2500}, {2580, 2640}};
    const auto plan = plan_iteration(problem, starts, goals, kTowardBelow, rng);
    ASSERT_EQ(testing::check_plan(problem, starts, plan, 0, 5000), "");
    double closest = 1e300;
    for (std::size_t p = 0; p < plan.robots.size(); ++p) {
      for (std::size_t q = p + 1; q < plan.robots.size(); ++q) {
        closest = std::min(
            closest, (plan.robots[p].final_target_mm - plan.robots[q].final_target_mm).norm());
      }
    }
    EXPECT_GE(closest, 2 * kR + gap) << "gap " << gap;
    if (gap == 0.0) {
      EXPECT_LT(closest, 2 * kR + 12.0);  // the case the gap is for
    }
  }
}

TEST(Arrangement, AGapNotBelowTheSlackIsRefused) {
  PlanningOptions o;
  o.arrangement_slack_mm = 10.0;
  o.arrangement_gap_mm = 10.0;
  try {
    const PlanningProblem problem(ObstacleMap(rectangle(0, 0, 5000, 5000), {}), o);
    FAIL() << "accepted a gap equal to the slack";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("arrangement_gap_mm"), std::string::npos) << e.what();
  }
}

TEST(Arrangement, PointRobotsAreNotRearranged) {
  const auto problem = make({}, StaticStrategy::kStrategy1, false);
  Rng rng(1);
  const std::vector<V> starts{{1000, 1000}, {4000, 1000}};
  const auto plan =
      plan_iteration(problem, starts, {{2500, 2500}, {2500, 2500}}, kTowardBelow, rng);
  EXPECT_EQ(plan.mode, MoveMode::kSimultaneous);
  EXPECT_EQ(plan.robots[0].final_target_mm, plan.robots[1].final_target_mm);
}

}  // namespace
}  // namespace swarm::planning
