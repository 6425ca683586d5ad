// The swarm repairs around plan_iteration (swarm/planning/repairs.hpp), each stage on its own:
// overlapping starts, standing robots, and plans cut to one turn per robot.
#include "swarm/planning/repairs.hpp"

#include <gtest/gtest.h>

#include "swarm/core/error.hpp"
#include "test_support.hpp"

namespace swarm::planning {
namespace {

using testing::V;
constexpr double kR = 80.0;

PlanningOptions options(bool avoidance = true) {
  PlanningOptions o;
  o.strategy = StaticStrategy::kNone;
  o.collision_avoidance = avoidance;
  o.robot_radius_mm = kR;
  o.arrangement_slack_mm = 20.0;
  o.arrangement_gap_mm = 12.0;
  return o;
}

PlanningProblem empty_floor(const PlanningOptions& o) {
  return PlanningProblem(ObstacleMap(rectangle(0, 0, 5000, 5000), {}), o);
}

const Sampler kFlat = [](const V&) { return -50.0; };

TEST(RelaxOverlappingStarts, StartsAFewMillimetresTooCloseArePlannedWithASmallerRadius) {
  const std::vector<V> starts{{1000, 1000}, {3000, 1000}, {3150, 1000}, {1000, 3000}};
  const auto overlap = relax_overlapping_starts(options(), starts, 20.0);
  ASSERT_TRUE(overlap.has_value());
  EXPECT_EQ(overlap->a, 1u);
  EXPECT_EQ(overlap->b, 2u);
  EXPECT_DOUBLE_EQ(overlap->distance_mm, 150.0);
  EXPECT_DOUBLE_EQ(overlap->options.robot_radius_mm, 74.99);
  EXPECT_DOUBLE_EQ(overlap->options.arrangement_slack_mm, 20.0);  // already below R
  EXPECT_DOUBLE_EQ(overlap->options.arrangement_gap_mm, 10.0);    // half the slack at most
  // The nominal options refuse these starts; the relaxed ones plan them.
  Rng rng(3);
  EXPECT_THROW(plan_iteration(empty_floor(options()), starts, starts, kFlat, rng), InputError);
  Rng again(3);
  EXPECT_NO_THROW(plan_iteration(empty_floor(overlap->options), starts, starts, kFlat, again));
}

TEST(RelaxOverlappingStarts, NothingWithoutOverlapBeyondTheToleranceOrForPointRobots) {
  EXPECT_FALSE(relax_overlapping_starts(options(), {{1000, 1000}, {1160, 1000}}, 20.0));
  EXPECT_FALSE(relax_overlapping_starts(options(), {{1000, 1000}, {1139, 1000}}, 20.0));
  EXPECT_TRUE(relax_overlapping_starts(options(), {{1000, 1000}, {1141, 1000}}, 20.0));
  EXPECT_FALSE(relax_overlapping_starts(options(false), {{1000, 1000}, {1150, 1000}}, 20.0));
  EXPECT_FALSE(relax_overlapping_starts(options(), {{1000, 1000}}, 20.0));
}

TEST(PlanClearOfStanding, AGoalOnAStandingRobotIsPushedOutAndPlannedAgain) {
  const auto o = options();
  const auto problem = empty_floor(o);
  // Robot 1 stands at (2500, 2500); robot 0 is sent right onto it.
  const std::vector<V> starts{{1000, 2500}, {2500, 2500}};
  const std::vector<V> goals{{2450, 2500}, {2500, 2500}};
  const auto out = plan_clear_of_standing(problem, o, starts, goals, {0, 1}, kFlat, 11);
  EXPECT_EQ(out.failure, "");
  ASSERT_EQ(out.pushed.size(), 2u);
  EXPECT_EQ(out.pushed[0], "kept 2R from a standing robot at (2500.0, 2500.0)");
  EXPECT_EQ(out.pushed[1], "");
  const V end = out.plan.robots[0].final_target_mm;
  EXPECT_GE((end - starts[1]).norm(), 2 * kR);
  EXPECT_LT(end.x(), 2500.0);  // pushed back the way it came
  EXPECT_EQ(out.plan.robots[1].final_target_mm, starts[1]);
  // Deterministic: the same seed gives the same plan.
  const auto again = plan_clear_of_standing(problem, o, starts, goals, {0, 1}, kFlat, 11);
  EXPECT_EQ(again.plan.robots[0].waypoints_mm, out.plan.robots[0].waypoints_mm);
}

TEST(PlanClearOfStanding, ClearGoalsAndPointRobotsAreLeftAsPlanned) {
  const std::vector<V> starts{{1000, 2500}, {2500, 2500}};
  const std::vector<V> goals{{1000, 4000}, {2500, 2500}};
  const auto o = options();
  const auto out = plan_clear_of_standing(empty_floor(o), o, starts, goals, {0, 1}, kFlat, 5);
  EXPECT_EQ(out.failure, "");
  EXPECT_EQ(out.pushed, (std::vector<std::string>{"", ""}));
  EXPECT_EQ(out.plan.robots[0].final_target_mm, goals[0]);
  // Point robots never interact: a goal on a standing robot stays.
  const auto p = options(false);
  const std::vector<V> onto{{2500, 2500}, {2500, 2500}};
  const auto points = plan_clear_of_standing(empty_floor(p), p, starts, onto, {0, 1}, kFlat, 5);
  EXPECT_EQ(points.failure, "");
  EXPECT_EQ(points.plan.robots[0].final_target_mm, V(2500, 2500));
}

TEST(PlanClearOfStanding, WhatPlanIterationRefusesIsThrown) {
  const auto o = options();
  EXPECT_THROW(plan_clear_of_standing(empty_floor(o), o, {{1000, 1000}, {1050, 1000}},
                                      {{1000, 1000}, {1050, 1000}}, {0, 0}, kFlat, 1),
               InputError);
}

/// A sequential plan by hand: robot 0 goes (0,0)->(1000,0) in its first turn and on to
/// (1000,1000) in a second; robot 1 drives its path in one turn; robot 2 stands.
SwarmMoves two_turn_plan(const std::vector<V>& path1) {
  SwarmMoves plan;
  plan.mode = MoveMode::kSequential;
  plan.turn_order = {0, 1, 0};
  plan.robots.resize(3);
  plan.robots[0].waypoints_mm = {{0, 0}, {1000, 0}, {1000, 1000}};
  plan.robots[0].turn_ends = {1, 2};
  plan.robots[1].waypoints_mm = path1;
  plan.robots[1].turn_ends = {path1.size() - 1};
  plan.robots[2].waypoints_mm = {{4000, 4000}};
  plan.robots[2].turn_ends = {0};
  return plan;
}

TEST(OneTurnPerRobot, ASecondTurnIsDroppedAndSlotsFollowTheTurnOrder) {
  const auto plan = two_turn_plan({{3000, 3000}, {3000, 2000}});
  const auto out = one_turn_per_robot(plan, {1, 1, 0}, 2 * kR);
  EXPECT_EQ(out.drive[0], (std::vector<V>{{0, 0}, {1000, 0}}));
  EXPECT_EQ(out.dropped[0],
            "second turn dropped (one move slot per robot): stops at (1000.0, 0.0)");
  EXPECT_EQ(out.drive[1], plan.robots[1].waypoints_mm);
  EXPECT_EQ(out.dropped[1], "");
  EXPECT_EQ(out.slot, (std::vector<std::uint32_t>{1, 2, 0}));
  EXPECT_FALSE(out.blocking.has_value());
}

TEST(OneTurnPerRobot, ALaterMoverPassingARobotCutShortBlocksThePlan) {
  // Robot 1 was planned to pass (1000, 0) after robot 0 had left it in its second turn.
  const auto plan = two_turn_plan({{1000, -500}, {1000, 500}});
  const auto out = one_turn_per_robot(plan, {1, 1, 0}, 2 * kR);
  ASSERT_TRUE(out.blocking.has_value());
  EXPECT_EQ(*out.blocking, 0u);
}

TEST(OneTurnPerRobot, SimultaneousPlansAreLeftWholeWithoutSlots) {
  auto plan = two_turn_plan({{1000, -500}, {1000, 500}});
  plan.mode = MoveMode::kSimultaneous;
  const auto out = one_turn_per_robot(plan, {1, 1, 0}, 2 * kR);
  EXPECT_EQ(out.drive[0], plan.robots[0].waypoints_mm);
  EXPECT_EQ(out.dropped[0], "");
  EXPECT_EQ(out.slot, (std::vector<std::uint32_t>{0, 0, 0}));
  EXPECT_FALSE(out.blocking.has_value());
}

/// Two pairs far apart: in each, the second robot starts where the first one's drive ends.
SwarmMoves two_pairs_plan() {
  SwarmMoves plan;
  plan.mode = MoveMode::kSequential;
  plan.turn_order = {0, 1, 2, 3};
  plan.robots.resize(4);
  plan.robots[0].waypoints_mm = {{0, 0}, {1000, 0}};
  plan.robots[1].waypoints_mm = {{1000, 100}, {2000, 100}};  // 100 mm from robot 0's end
  plan.robots[2].waypoints_mm = {{0, 3000}, {1000, 3000}};
  plan.robots[3].waypoints_mm = {{1000, 3100}, {2000, 3100}};
  for (auto& rp : plan.robots) rp.turn_ends = {1};
  return plan;
}

TEST(OneTurnPerRobot, ParallelSlotsLetDrivesThatKeep2RApartMoveAtOnce) {
  const auto plan = two_pairs_plan();
  const auto one_by_one = one_turn_per_robot(plan, {1, 1, 1, 1}, 2 * kR);
  EXPECT_EQ(one_by_one.slot, (std::vector<std::uint32_t>{1, 2, 3, 4}));
  const auto parallel = one_turn_per_robot(plan, {1, 1, 1, 1}, 2 * kR, SlotRule::kParallel);
  // Each pair's second robot waits for its first; the pairs do not wait for each other.
  EXPECT_EQ(parallel.slot, (std::vector<std::uint32_t>{1, 2, 1, 2}));
  EXPECT_EQ(parallel.drive, one_by_one.drive);  // the same drives, only the timing differs
  EXPECT_DOUBLE_EQ(slot_makespan_s(one_by_one, 100.0), 40.0);
  EXPECT_DOUBLE_EQ(slot_makespan_s(parallel, 100.0), 20.0);
}

TEST(OneTurnPerRobot, ParallelSlotsFollowTheTurnOrderOfCrossingDrivesAndSkipStandingRobots) {
  auto plan = two_pairs_plan();
  plan.turn_order = {3, 2, 1, 0};  // the later robots first: they must still go before
  const auto parallel = one_turn_per_robot(plan, {1, 1, 0, 1}, 2 * kR, SlotRule::kParallel);
  EXPECT_EQ(parallel.slot, (std::vector<std::uint32_t>{2, 1, 0, 1}));  // robot 2 stands
}

}  // namespace
}  // namespace swarm::planning
