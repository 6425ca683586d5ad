// The robot model: on a path, limits respected on every step, goals reached, ideal arrival exact;
// on wheel speeds, the firmware's exact arc and an odometer of the arc length.
#include "swarm/devices/unicycle_robot.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "swarm/core/error.hpp"

namespace {

using swarm::devices::KinematicLimits;
using swarm::devices::UnicycleRobot;
using Pose = swarm::devices::drive::Pose2<double>;

Eigen::Vector2d position(const Pose& p) { return {p.x_mm, p.y_mm}; }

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
  UnicycleRobot robot(Pose{1000, 1000, 0}, limits);
  const std::vector<Eigen::Vector2d> path{{1500, 1000}, {1500, 1800}, {900, 1200}};
  robot.follow(path);
  const double dt = 0.01;
  int steps = 0;
  double max_speed = 0, max_turn = 0;
  while (robot.has_path() && steps < 10000) {
    const Pose before = robot.pose();
    robot.step(dt);
    ++steps;
    const Pose after = robot.pose();
    max_speed = std::max(max_speed, (position(after) - position(before)).norm() / dt);
    max_turn = std::max(max_turn, angle_between(after.heading_rad, before.heading_rad) / dt);
  }
  EXPECT_FALSE(robot.has_path());
  EXPECT_LE(max_speed, limits.max_speed_mm_s * (1 + 1e-9));
  EXPECT_LE(max_turn, limits.max_turn_rate_rad_s * (1 + 1e-9));
  EXPECT_GT(max_speed, 0.9 * limits.max_speed_mm_s);  // it does drive at full speed
  EXPECT_LE((robot.position() - path.back()).norm(), limits.arrival_tolerance_mm);
  // Driving time alone is bounded below by length / speed.
  const double length = path_length({1000, 1000}, path);
  EXPECT_GE(steps * dt, (length - limits.arrival_tolerance_mm) / limits.max_speed_mm_s);
  // Turn in place, then straight: the odometer is the polyline length up to the stop.
  EXPECT_NEAR(robot.odometer_mm(), length, limits.arrival_tolerance_mm + 1e-6);
}

TEST(Kinematics, TurnsInPlaceBeforeDriving) {
  KinematicLimits limits;
  limits.max_turn_rate_rad_s = 1.0;
  UnicycleRobot robot(Pose{0, 0, 0}, limits);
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
  UnicycleRobot robot(Pose{0, 0, 0}, limits);
  const Eigen::Vector2d goal(1003.3, 0);
  robot.follow({goal});
  for (int k = 0; k < 1000 && robot.has_path(); ++k) robot.step(0.01);
  ASSERT_FALSE(robot.has_path());
  const double miss = (robot.position() - goal).norm();
  EXPECT_LE(miss, 30.0);
  EXPECT_GT(miss, 0.0);  // 2 mm steps from 0 never land on 1003.3
}

TEST(Kinematics, IdealArrivalIsExactlyTheGoal) {
  KinematicLimits limits;
  limits.ideal = true;
  limits.arrival_tolerance_mm = 5;
  UnicycleRobot robot(Pose{111.1, 222.2, 0.3}, limits);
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
  UnicycleRobot robot(Pose{1000, 1000, 0}, limits);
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
  UnicycleRobot robot(Pose{0, 0, 0}, KinematicLimits{});
  robot.follow({{1000, 0}});
  robot.step(1.0);
  robot.cancel();
  const Pose stopped = robot.pose();
  robot.step(1.0);
  EXPECT_FALSE(robot.has_path());
  EXPECT_EQ(robot.pose().x_mm, stopped.x_mm);
  EXPECT_NEAR(stopped.x_mm, 200.0, 1e-9);
}

TEST(Kinematics, BadLimitsAreInputErrors) {
  KinematicLimits limits;
  limits.max_speed_mm_s = 0;
  EXPECT_THROW(UnicycleRobot(Pose{0, 0, 0}, limits), swarm::InputError);
  limits = KinematicLimits{};
  limits.max_turn_rate_rad_s = NAN;
  EXPECT_THROW(swarm::devices::validate(limits), swarm::InputError);
}

TEST(Kinematics, WheelSpeedsMoveAlongTheExactArcAndTheOdometerCountsItsLength) {
  UnicycleRobot robot(Pose{0, 0, 0});
  robot.follow({{1000, 0}});
  robot.drive_wheels({100, 100}, 105, 1.0);  // straight at 100 mm/s; a wheel command drops the path
  EXPECT_FALSE(robot.has_path());
  EXPECT_DOUBLE_EQ(robot.pose().x_mm, 100.0);
  EXPECT_DOUBLE_EQ(robot.odometer_mm(), 100.0);
  robot.drive_wheels({-52.5, 52.5}, 105, M_PI / 2);  // in place at 1 rad/s: a quarter turn
  EXPECT_NEAR(robot.pose().heading_rad, M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(robot.odometer_mm(), 100.0);  // turning on the spot drives no distance
  const Pose before = robot.pose();
  robot.drive_wheels({50, 150}, 100, 0.5);  // v = 100 mm/s, omega = 1 rad/s: r = 100 mm
  const auto expected = swarm::devices::drive::integrate_unicycle(before, {100.0, 1.0}, 0.5);
  EXPECT_DOUBLE_EQ(robot.pose().x_mm, expected.x_mm);
  EXPECT_DOUBLE_EQ(robot.pose().y_mm, expected.y_mm);
  EXPECT_DOUBLE_EQ(robot.odometer_mm(), 150.0);
}

}  // namespace
