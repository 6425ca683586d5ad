// The plan executor on the sim backend: arrival, move slots, idempotence, rejection, faults, halts.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "swarm/gateway/plan_executor.hpp"
#include "swarm/gateway/sim_backend.hpp"

namespace {

using namespace swarm::gateway;
using swarm::devices::KinematicLimits;

const swarm::field::Bounds kArena{0, 0, 5000, 5000};

std::vector<SimRobotStart> three_robots() {
  return {{1, Pose2d{1000, 500, 0}}, {2, Pose2d{2000, 500, 0}}, {3, Pose2d{3000, 500, 0}}};
}

RobotPlanInput plan_for(std::uint32_t id, Eigen::Vector2d goal, std::uint32_t slot = 0) {
  RobotPlanInput p;
  p.robot_id = id;
  p.goal = goal;
  p.waypoints = {goal};
  p.move_slot = slot;
  return p;
}

struct Rig {
  explicit Rig(std::vector<InjectedFault> faults = {}, bool ideal = true)
      : backend(three_robots(), limits(ideal), std::move(faults)), executor(backend, kArena) {
    record(executor.take_updates());
  }
  static KinematicLimits limits(bool ideal) {
    KinematicLimits l;
    l.ideal = ideal;
    return l;
  }
  void record(const std::vector<StatusUpdate>& updates) {
    for (const auto& u : updates) log.push_back(u);
  }
  AcceptOutcome accept(const PlanInput& plan) {
    auto outcome = executor.accept(plan);
    record(executor.take_updates());
    return outcome;
  }
  /// Steps 10 ms at a time until nothing moves (or max_s of sim time).
  void run(double max_s = 120) {
    for (int k = 0; k < static_cast<int>(max_s * 100); ++k) {
      backend.step(0, 0.01);
      executor.update();
      record(executor.take_updates());
      if (!executor.any_moving() && k > 0) return;
    }
  }
  std::vector<StatusUpdate> of(std::uint32_t id) const {
    std::vector<StatusUpdate> out;
    for (const auto& u : log) {
      if (u.robot_id == id) out.push_back(u);
    }
    return out;
  }
  /// Index in the log of the first update of robot id in state s (iteration it), or -1.
  int first(std::uint32_t id, RobotState s, std::uint32_t it, std::size_t from = 0) const {
    for (std::size_t k = from; k < log.size(); ++k) {
      if (log[k].robot_id == id && log[k].state == s && log[k].iteration == it)
        return static_cast<int>(k);
    }
    return -1;
  }
  SimBackend backend;
  PlanExecutor executor;
  std::vector<StatusUpdate> log;
};

TEST(PlanExecutor, EveryRobotStartsIdle) {
  Rig rig;
  ASSERT_EQ(rig.log.size(), 3u);
  for (const auto& u : rig.log) EXPECT_EQ(u.state, RobotState::kIdle);
}

TEST(PlanExecutor, ExecutesAPlanMovingThenArrivedAtTheGoal) {
  Rig rig;
  const Eigen::Vector2d goal(1400.125, 900.0625);
  const auto outcome = rig.accept(PlanInput{0, {plan_for(1, goal)}});
  EXPECT_TRUE(outcome.started);
  EXPECT_TRUE(outcome.rejected.empty());
  rig.run();
  const auto moving = rig.first(1, RobotState::kMoving, 0);
  const auto arrived = rig.first(1, RobotState::kArrived, 0);
  ASSERT_GE(moving, 0);
  ASSERT_GT(arrived, moving);
  const auto& a = rig.log[arrived];
  EXPECT_EQ(a.position.x(), goal.x());
  EXPECT_EQ(a.position.y(), goal.y());
  const double straight = (goal - Eigen::Vector2d(1000, 500)).norm();
  EXPECT_NEAR(a.distance_mm, straight, 1e-6);
  EXPECT_NEAR(a.total_distance_mm, straight, 1e-6);
  // Robots without a plan do nothing.
  EXPECT_EQ(rig.of(2).size(), 1u);
}

TEST(PlanExecutor, SlotKStartsOnlyAfterEveryRobotOfSlotKMinus1Arrived) {
  Rig rig;
  rig.accept(PlanInput{
      4,
      {plan_for(1, {1000, 1500}, 0), plan_for(2, {2000, 1200}, 1), plan_for(3, {3000, 900}, 2)}});
  // Slot 0 moves at once; the others wait.
  EXPECT_GE(rig.first(1, RobotState::kMoving, 4), 0);
  EXPECT_GE(rig.first(2, RobotState::kWaiting, 4), 0);
  EXPECT_GE(rig.first(3, RobotState::kWaiting, 4), 0);
  EXPECT_LT(rig.first(2, RobotState::kMoving, 4), 0);
  rig.run();
  const int a1 = rig.first(1, RobotState::kArrived, 4), m2 = rig.first(2, RobotState::kMoving, 4);
  const int a2 = rig.first(2, RobotState::kArrived, 4), m3 = rig.first(3, RobotState::kMoving, 4);
  const int a3 = rig.first(3, RobotState::kArrived, 4);
  ASSERT_GE(a1, 0);
  EXPECT_GT(m2, a1);
  EXPECT_GT(a2, m2);
  EXPECT_GT(m3, a2);
  EXPECT_GT(a3, m3);
}

TEST(PlanExecutor, SeveralRobotsOfOneSlotMoveTogether) {
  Rig rig;
  rig.accept(PlanInput{
      1,
      {plan_for(1, {1000, 1500}, 0), plan_for(2, {2000, 1500}, 0), plan_for(3, {3000, 800}, 1)}});
  EXPECT_GE(rig.first(1, RobotState::kMoving, 1), 0);
  EXPECT_GE(rig.first(2, RobotState::kMoving, 1), 0);
  EXPECT_LT(rig.first(3, RobotState::kMoving, 1), 0);
  rig.run();
  EXPECT_GT(rig.first(3, RobotState::kMoving, 1), rig.first(1, RobotState::kArrived, 1));
  EXPECT_GT(rig.first(3, RobotState::kMoving, 1), rig.first(2, RobotState::kArrived, 1));
}

TEST(PlanExecutor, APlanOfAnIterationAlreadyStartedIsIgnored) {
  Rig rig;
  const PlanInput plan{3, {plan_for(1, {1000, 2000})}};
  EXPECT_TRUE(rig.accept(plan).started);
  rig.run();
  const Pose2d after = rig.backend.report(1).pose;
  const std::size_t updates = rig.log.size();
  // Re-sent by a restarted planner, and an older one: neither moves the robot again.
  EXPECT_FALSE(rig.accept(plan).started);
  EXPECT_FALSE(rig.accept(PlanInput{2, {plan_for(1, {4000, 4000})}}).started);
  PlanInput changed = plan;
  changed.plans[0].goal = {2500, 2500};
  changed.plans[0].waypoints = {{2500, 2500}};
  EXPECT_FALSE(rig.accept(changed).started);
  rig.run(2);
  EXPECT_EQ(rig.log.size(), updates);
  EXPECT_EQ(rig.backend.report(1).pose.x_mm, after.x_mm);
  EXPECT_EQ(rig.backend.report(1).pose.y_mm, after.y_mm);
  // The next iteration runs.
  EXPECT_TRUE(rig.accept(PlanInput{4, {plan_for(1, {1500, 2000})}}).started);
  rig.run();
  EXPECT_GE(rig.first(1, RobotState::kArrived, 4), 0);
}

TEST(PlanExecutor, OutOfArenaOrNonFiniteOrUnknownPlansAreRejectedAndTheRobotStays) {
  Rig rig;
  RobotPlanInput outside = plan_for(1, {1000, 1000});
  outside.waypoints = {{-50, 800}, {1000, 1000}};  // a detour through the wall
  RobotPlanInput not_finite = plan_for(2, {NAN, 1000});
  RobotPlanInput unknown = plan_for(9, {1000, 1000});
  const auto outcome =
      rig.accept(PlanInput{0, {outside, not_finite, unknown, plan_for(3, {3000, 1500}, 0)}});
  ASSERT_TRUE(outcome.started);
  ASSERT_EQ(outcome.rejected.size(), 3u);
  EXPECT_EQ(outcome.rejected[0].robot_id, 1u);
  EXPECT_NE(outcome.rejected[0].reason.find("outside the arena"), std::string::npos);
  EXPECT_EQ(outcome.rejected[1].robot_id, 2u);
  EXPECT_NE(outcome.rejected[1].reason.find("not finite"), std::string::npos);
  EXPECT_EQ(outcome.rejected[2].reason, "unknown robot");
  rig.run();
  for (std::uint32_t id : {1u, 2u}) {
    const int k = rig.first(id, RobotState::kArrived, 0);
    ASSERT_GE(k, 0) << id;
    EXPECT_EQ(rig.log[k].position, three_robots()[id - 1].pose.position()) << id;
    EXPECT_EQ(rig.log[k].distance_mm, 0.0);
    EXPECT_NE(rig.log[k].detail.find("plan rejected"), std::string::npos);
    EXPECT_LT(rig.first(id, RobotState::kMoving, 0), 0) << id;
    EXPECT_EQ(rig.backend.report(id).pose.position(), three_robots()[id - 1].pose.position());
  }
  EXPECT_TRUE(rig.of(9).empty());
  EXPECT_GE(rig.first(3, RobotState::kArrived, 0), 0);  // the valid one goes on
}

TEST(PlanExecutor, ARejectedRobotDoesNotHoldUpTheNextSlot) {
  Rig rig;
  rig.accept(PlanInput{0, {plan_for(1, {6000, 1000}, 0), plan_for(2, {2000, 1500}, 1)}});
  EXPECT_GE(rig.first(2, RobotState::kMoving, 0), 0);
}

TEST(PlanExecutor, InjectedFaultSilencesTheRobotFromItsIterationOn) {
  Rig rig({InjectedFault{3, 2}});
  for (std::uint32_t it = 0; it < 4; ++it) {
    const double y = 1000 + 200.0 * it;
    // The doomed robot is in slot 0: once dead it must not hold up slot 1.
    rig.accept(PlanInput{it, {plan_for(3, {3000, y}, 0), plan_for(1, {1000, y}, 1)}});
    rig.run();
    EXPECT_GE(rig.first(1, RobotState::kArrived, it), 0) << it;
    EXPECT_EQ(rig.first(3, RobotState::kArrived, it) >= 0, it < 2) << it;
  }
  for (const auto& u : rig.of(3)) EXPECT_LT(u.iteration, 2u);
  EXPECT_NEAR(rig.backend.report(3).pose.y_mm, 1200.0, 1e-9);  // where it died
  EXPECT_FALSE(rig.backend.report(3).alive);
  EXPECT_EQ(rig.executor.lost_robots(), std::vector<std::uint32_t>{3});
}

TEST(PlanExecutor, HaltStopsEveryMovingOrWaitingRobotAndReleaseResumes) {
  Rig rig;
  rig.accept(PlanInput{0, {plan_for(1, {1000, 3000}, 0), plan_for(2, {2000, 3000}, 1)}});
  for (int k = 0; k < 100; ++k) {
    rig.backend.step(0, 0.01);
    rig.executor.update();
  }
  rig.record(rig.executor.take_updates());
  rig.executor.set_halted(true, "stale poses: no pose of robot 2 for 300 ms");
  rig.record(rig.executor.take_updates());
  EXPECT_GE(rig.first(1, RobotState::kStopped, 0), 0);
  EXPECT_GE(rig.first(2, RobotState::kStopped, 0), 0);
  EXPECT_EQ(rig.log.back().detail, "stale poses: no pose of robot 2 for 300 ms");
  EXPECT_FALSE(rig.executor.any_moving());
  const Pose2d held = rig.backend.report(1).pose;
  for (int k = 0; k < 300; ++k) {
    rig.backend.step(0, 0.01);
    rig.executor.update();
  }
  rig.record(rig.executor.take_updates());
  EXPECT_EQ(rig.backend.report(1).pose.y_mm, held.y_mm);
  EXPECT_LT(rig.first(1, RobotState::kArrived, 0), 0);
  rig.executor.set_halted(false, "");
  rig.record(rig.executor.take_updates());
  const int stopped = rig.first(1, RobotState::kStopped, 0);
  EXPECT_GT(rig.first(1, RobotState::kMoving, 0, static_cast<std::size_t>(stopped)), stopped);
  rig.run();
  EXPECT_GE(rig.first(1, RobotState::kArrived, 0), 0);
  EXPECT_GE(rig.first(2, RobotState::kArrived, 0), 0);
}

TEST(PlanExecutor, NewerPlanReplacesAnUnfinishedOne) {
  Rig rig;
  rig.accept(PlanInput{0, {plan_for(1, {1000, 4000})}});
  for (int k = 0; k < 100; ++k) {
    rig.backend.step(0, 0.01);
    rig.executor.update();
  }
  rig.accept(PlanInput{1, {plan_for(1, {1500, 1000})}});
  rig.run();
  EXPECT_LT(rig.first(1, RobotState::kArrived, 0), 0);
  const int k = rig.first(1, RobotState::kArrived, 1);
  ASSERT_GE(k, 0);
  EXPECT_EQ(rig.log[k].position, Eigen::Vector2d(1500, 1000));
  EXPECT_GT(rig.log[k].total_distance_mm, rig.log[k].distance_mm);
}

}  // namespace
