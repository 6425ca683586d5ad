// The plan executor driving Strategy 2's measured walk on the sim backend: a stop at every sample
// point (SAMPLING, with its walk point), readings that move the robot on, the leave at the
// strongest reading, a timeout that goes on without one, and readings that are not awaited.
#include <gtest/gtest.h>

#include "swarm/gateway/plan_executor.hpp"
#include "swarm/gateway/sim_backend.hpp"

namespace {

using namespace swarm::gateway;
using V = Eigen::Vector2d;

const swarm::field::Bounds kArena{0, 0, 5000, 5000};

/// Robot 1 at (500, 500) drives to (1000, 1000) and round a 1000 mm square there, sampling at
/// its four corners; robot 2 waits for slot 2.
PlanInput walk_plan() {
  RobotPlanInput p;
  p.robot_id = 1;
  p.waypoints = {{500, 500}, {1000, 1000}, {2000, 1000}, {2000, 2000}, {1000, 2000}, {1000, 1000}};
  p.goal = p.waypoints.back();
  p.move_slot = 1;
  p.loop_start = 1;
  swarm::planning::LoopWalk w;
  w.loop.assign(p.waypoints.begin() + 1, p.waypoints.end());
  w.sample_points = {{1000, 1000}, {2000, 1000}, {2000, 2000}, {1000, 2000}};
  w.sample_arcs_mm = {0, 1000, 2000, 3000};
  w.length_mm = 4000;
  p.walk = w;
  RobotPlanInput other;
  other.robot_id = 2;
  other.goal = {4000, 4000};
  other.waypoints = {other.goal};
  other.move_slot = 2;
  return {7, {p, other}};
}

struct Rig {
  Rig()
      : backend({{1, Pose2d{500, 500, 0}}, {2, Pose2d{4000, 500, 0}}}, ideal(), {}),
        executor(backend, kArena, 1'000'000'000) {
    executor.take_updates();
  }
  static swarm::devices::KinematicLimits ideal() {
    swarm::devices::KinematicLimits l;
    l.ideal = true;
    return l;
  }
  /// Steps until robot 1 stands still (arrived or sampling); returns its newest status.
  StatusUpdate settle() {
    for (int k = 0; k < 100000; ++k) {
      backend.step(0, 0.01);
      executor.update();
      for (auto& u : executor.take_updates()) {
        if (u.robot_id == 1) last = u;
      }
      if (last.state == RobotState::kSampling || last.state == RobotState::kArrived) break;
    }
    return last;
  }
  StatusUpdate reading(std::uint16_t point, double dbm) {
    EXPECT_TRUE(executor.on_reading({1, 7, point, dbm})) << "point " << point;
    return settle();
  }
  SimBackend backend;
  PlanExecutor executor;
  StatusUpdate last;
};

TEST(WalkExecutor, StopsAtEverySamplePointAndLeavesAtTheStrongestReading) {
  Rig rig;
  rig.executor.accept(walk_plan());
  auto s = rig.settle();
  ASSERT_EQ(s.state, RobotState::kSampling);
  EXPECT_EQ(s.walk_point, 1);
  EXPECT_EQ(s.position, V(1000, 1000));
  s = rig.reading(1, -50);
  ASSERT_EQ(s.state, RobotState::kSampling);
  EXPECT_EQ(s.walk_point, 2);
  EXPECT_EQ(s.position, V(2000, 1000));
  s = rig.reading(2, -55);
  EXPECT_EQ(s.walk_point, 3);
  EXPECT_EQ(s.position, V(2000, 2000));
  s = rig.reading(3, -45);  // the strongest: 2000 mm either way, forward on a tie
  EXPECT_EQ(s.walk_point, 4);
  EXPECT_EQ(s.position, V(1000, 2000));
  s = rig.reading(4, -60);
  ASSERT_EQ(s.state, RobotState::kArrived);
  EXPECT_EQ(s.position, V(2000, 2000));
  EXPECT_NE(s.detail.find("sample point 3 of 4"), std::string::npos) << s.detail;
  // Approach 707 mm + loop 4000 mm + leave 2000 mm.
  EXPECT_NEAR(s.distance_mm, std::sqrt(2.0) * 500 + 4000 + 2000, 1e-6);
}

TEST(WalkExecutor, LaterSlotsWaitForTheWholeWalk) {
  Rig rig;
  rig.executor.accept(walk_plan());
  rig.settle();
  EXPECT_FALSE(rig.backend.report(2).has_path) << "robot 2 started while robot 1 was sampling";
  for (std::uint16_t k = 1; k <= 4; ++k) rig.reading(k, -50.0 - k);
  EXPECT_TRUE(rig.backend.report(2).has_path);
}

TEST(WalkExecutor, ReadingsNotAwaitedAreIgnored) {
  Rig rig;
  rig.executor.accept(walk_plan());
  rig.settle();
  EXPECT_FALSE(rig.executor.on_reading({1, 7, 2, -40}));  // not the point it stands at
  EXPECT_FALSE(rig.executor.on_reading({1, 6, 1, -40}));  // an older iteration
  EXPECT_FALSE(rig.executor.on_reading({2, 7, 1, -40}));  // a robot that is not sampling
  EXPECT_FALSE(rig.executor.on_reading({1, 7, 1, std::nan("")}));
  EXPECT_TRUE(rig.executor.on_reading({1, 7, 1, -40}));
  EXPECT_FALSE(rig.executor.on_reading({1, 7, 1, -40}));  // a repeat
}

TEST(WalkExecutor, WithoutReadingsTheRobotGoesOnAfterTheTimeoutAndLeavesWhereItMetTheLoop) {
  Rig rig;
  rig.executor.accept(walk_plan());
  StatusUpdate s = rig.settle();
  std::int64_t now = 0;
  for (int point = 1; point <= 4; ++point) {
    ASSERT_EQ(s.state, RobotState::kSampling);
    EXPECT_TRUE(rig.executor.expire_readings(now).empty());  // starts the point's clock
    EXPECT_TRUE(rig.executor.expire_readings(now + 999'000'000).empty());
    EXPECT_EQ(rig.executor.expire_readings(now + 1'000'000'000), std::vector<std::uint32_t>{1});
    now += 2'000'000'000;
    s = rig.settle();
  }
  ASSERT_EQ(s.state, RobotState::kArrived);
  EXPECT_EQ(s.position, V(1000, 1000));
  EXPECT_NE(s.detail.find("no reading"), std::string::npos) << s.detail;
}

TEST(WalkExecutor, ASamplePointOutsideTheArenaRejectsThePlan) {
  Rig rig;
  PlanInput plan = walk_plan();
  plan.plans[0].walk->sample_points[2] = {6000, 2000};
  const auto outcome = rig.executor.accept(plan);
  ASSERT_EQ(outcome.rejected.size(), 1u);
  EXPECT_NE(outcome.rejected[0].reason.find("sample point 2"), std::string::npos);
}

}  // namespace
