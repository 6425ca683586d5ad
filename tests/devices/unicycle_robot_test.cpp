// The simulated robot: limits respected on every step, goals reached, ideal arrival exact.
#include "swarm/gateway/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "swarm/core/error.hpp"

namespace {

using swarm::gateway::KinematicLimits;
using swarm::gateway::Pose2d;
using swarm::gateway::UnicycleRobot;

double angle_between(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

double path_length(Eigen::Vector2d from, const std::vector<Eigen::Vector2d>& path) {
  double total = 0;
  for (const auto& p : path) {
    total += (p - from).norm();
    from = p;
  }
  return total;
}

TEST(Kinematics, EveryStepRespectsSpeedAndTurnLimitsAndTheGoalIsReached) {
  KinematicLimits limits;
  limits.max_speed_mm_s = 200;
  limits.max_turn_rate_rad_s = 3;
  limits.arrival_tolerance_mm = 5;
  UnicycleRobot robot(Pose2d{1000, 1000, 0}, limits);
  const std::vector<Eigen::Vector2d> path{{1500, 1000}, {1500, 1800}, {900, 1200}};
  robot.follow(path);
  const double dt = 0.01;
  int steps = 0;
  double max_speed = 0, max_turn = 0;
  while (robot.has_path() && steps < 10000) {
    const Pose2d before = robot.pose();
    robot.step(dt);
    ++steps;
    const Pose2d after = robot.pose();
    max_speed = std::max(max_speed, (after.position() - before.position()).norm() / dt);
    max_turn = std::max(max_turn, angle_between(after.heading_rad, before.heading_rad) / dt);
  }
  EXPECT_FALSE(robot.has_path());
  EXPECT_LE(max_speed, limits.max_speed_mm_s * (1 + 1e-9));
  EXPECT_LE(max_turn, limits.max_turn_rate_rad_s * (1 + 1e-9));
  EXPECT_GT(max_speed, 0.9 * limits.max_speed_mm_s);  // it does drive at full speed
  EXPECT_LE((robot.pose().position() - path.back()).norm(), limits.arrival_tolerance_mm);
  // Driving time alone is bounded below by length / speed.
  const double length = path_length({1000, 1000}, path);
  EXPECT_GE(steps * dt, (length - limits.arrival_tolerance_mm) / limits.max_speed_mm_s);
  // Turn in place, then straight: the odometer is the polyline length up to the stop.
  EXPECT_NEAR(robot.odometer_mm(), length, limits.arrival_tolerance_mm + 1e-6);
}

TEST(Kinematics, TurnsInPlaceBeforeDriving) {
  KinematicLimits limits;
  limits.max_turn_rate_rad_s = 1.0;
  UnicycleRobot robot(Pose2d{0, 0, 0}, limits);
  robot.follow({{0, 1000}});                       // straight to the left: a quarter turn first
  for (int k = 0; k < 100; ++k) robot.step(0.01);  // 1 s: 1 rad of the pi/2 turn
  EXPECT_EQ(robot.pose().x_mm, 0.0);
  EXPECT_EQ(robot.pose().y_mm, 0.0);
  EXPECT_NEAR(robot.pose().heading_rad, 1.0, 1e-9);
  for (int k = 0; k < 100; ++k) robot.step(0.01);
  EXPECT_NEAR(robot.pose().heading_rad, M_PI / 2, 1e-12);
  EXPECT_GT(robot.pose().y_mm, 0.0);
  EXPECT_NEAR(robot.pose().x_mm, 0.0, 1e-9);
}

TEST(Kinematics, WithoutIdealTheRobotStopsInsideTheTolerance) {
  KinematicLimits limits;
  limits.arrival_tolerance_mm = 30;
  UnicycleRobot robot(Pose2d{0, 0, 0}, limits);
  const Eigen::Vector2d goal(1003.3, 0);
  robot.follow({goal});
  for (int k = 0; k < 1000 && robot.has_path(); ++k) robot.step(0.01);
  ASSERT_FALSE(robot.has_path());
  const double miss = (robot.pose().position() - goal).norm();
  EXPECT_LE(miss, 30.0);
  EXPECT_GT(miss, 0.0);  // 2 mm steps from 0 never land on 1003.3
}

TEST(Kinematics, IdealArrivalIsExactlyTheGoal) {
  KinematicLimits limits;
  limits.ideal = true;
  limits.arrival_tolerance_mm = 5;
  UnicycleRobot robot(Pose2d{111.1, 222.2, 0.3}, limits);
  const Eigen::Vector2d goal(1234.5678901234, 987.6543210987);
  robot.follow({{600.25, 700.125}, goal});
  for (int k = 0; k < 10000 && robot.has_path(); ++k) robot.step(0.01);
  ASSERT_FALSE(robot.has_path());
  EXPECT_EQ(robot.pose().x_mm, goal.x());  // bit for bit
  EXPECT_EQ(robot.pose().y_mm, goal.y());
  EXPECT_NEAR(robot.odometer_mm(), path_length({111.1, 222.2}, {{600.25, 700.125}, goal}), 1e-6);
}

TEST(Kinematics, InstantRobotsAreOnTheGoalAfterOneStepAndCountThePath) {
  KinematicLimits limits;
  limits.instant = true;
  UnicycleRobot robot(Pose2d{1000, 1000, 0}, limits);
  const std::vector<Eigen::Vector2d> path{{1500, 1000}, {1500, 1800.25}};
  robot.follow(path);
  ASSERT_TRUE(robot.has_path());
  robot.step(0.001);
  EXPECT_FALSE(robot.has_path());
  EXPECT_EQ(robot.pose().x_mm, 1500.0);
  EXPECT_EQ(robot.pose().y_mm, 1800.25);
  EXPECT_DOUBLE_EQ(robot.odometer_mm(), path_length({1000, 1000}, path));
}

TEST(Kinematics, CancelStopsWhereTheRobotStands) {
  UnicycleRobot robot(Pose2d{0, 0, 0}, KinematicLimits{});
  robot.follow({{1000, 0}});
  robot.step(1.0);
  robot.cancel();
  const Pose2d stopped = robot.pose();
  robot.step(1.0);
  EXPECT_FALSE(robot.has_path());
  EXPECT_EQ(robot.pose().x_mm, stopped.x_mm);
  EXPECT_NEAR(stopped.x_mm, 200.0, 1e-9);
}

TEST(Kinematics, BadLimitsAreInputErrors) {
  KinematicLimits limits;
  limits.max_speed_mm_s = 0;
  EXPECT_THROW(UnicycleRobot(Pose2d{}, limits), swarm::InputError);
  limits = KinematicLimits{};
  limits.max_turn_rate_rad_s = NAN;
  EXPECT_THROW(swarm::gateway::validate(limits), swarm::InputError);
}

}  // namespace
