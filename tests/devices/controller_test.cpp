// The waypoint controller on a kinematic unicycle, and the firmware's behaviour (deadman, go-to)
// on the simulated Shield-Bot. The pose-stale guard has its own file.
#include <gtest/gtest.h>

#include <cmath>

#include "swarm/core/error.hpp"
#include "swarm/devices/simulated_shieldbot.hpp"
#include "swarm/devices/waypoint_controller.hpp"

namespace swarm::devices {
namespace {
namespace robot = codecs::robot;

struct RunResult {
  bool finished = false;
  double seconds = 0;
  Pose2d pose;
  double max_v = 0, max_w = 0, max_wheel = 0;
  std::size_t waypoints_reached = 0;
};

// Closes the loop: controller -> wheel speeds -> unicycle, 50 Hz, up to max_s seconds.
RunResult drive(Pose2d pose, const std::vector<Eigen::Vector2d>& plan, const ControllerLimits& lim,
                double max_s = 120.0) {
  RunResult r;
  std::size_t idx = 0;
  const double dt = 0.02;
  for (double t = 0; t < max_s; t += dt) {
    const auto out = control_step(pose, plan, idx, lim);
    idx = out.waypoint_index;
    r.waypoints_reached = idx;
    if (out.finished) {
      r.finished = true;
      r.seconds = t;
      break;
    }
    r.max_v = std::max(r.max_v, std::fabs(out.v_mm_s));
    r.max_w = std::max(r.max_w, std::fabs(out.omega_rad_s));
    r.max_wheel = std::max({r.max_wheel, std::fabs(out.left_mm_s), std::fabs(out.right_mm_s)});
    // The reported twist is the one the wheels produce.
    const auto tw = drive::wheels_to_twist(
        drive::WheelSpeeds<double>{out.left_mm_s, out.right_mm_s}, lim.track_width_mm);
    EXPECT_NEAR(tw.v_mm_s, out.v_mm_s, 1e-9);
    const auto p = drive::integrate_unicycle(
        drive::Pose2<double>{pose.x_mm, pose.y_mm, pose.heading_rad}, tw, dt);
    pose = {p.x_mm, p.y_mm, p.heading_rad};
  }
  r.pose = pose;
  return r;
}

TEST(WaypointController, ReachesEveryWaypointOfASquareWithinLimits) {
  ControllerLimits lim;
  lim.max_speed_mm_s = 120;
  lim.max_turn_rate_rad_s = 1.5;
  lim.max_wheel_mm_s = 140;
  const std::vector<Eigen::Vector2d> plan = {{1000, 0}, {1000, 1000}, {0, 1000}, {0, 0}};
  const auto r = drive({0, 0, M_PI}, plan, lim);  // starts facing away from the first waypoint
  ASSERT_TRUE(r.finished);
  EXPECT_EQ(r.waypoints_reached, plan.size());
  EXPECT_LE(std::hypot(r.pose.x_mm, r.pose.y_mm), lim.goal_tolerance_mm);
  EXPECT_LE(r.max_v, lim.max_speed_mm_s + 1e-9);
  EXPECT_LE(r.max_w, lim.max_turn_rate_rad_s + 1e-9);
  EXPECT_LE(r.max_wheel, lim.max_wheel_mm_s + 1e-9);
  // 4 m of path at <= 120 mm/s: at least 33 s; a sane controller needs well under twice that.
  EXPECT_GT(r.seconds, 4000.0 / 120.0);
  EXPECT_LT(r.seconds, 70.0);
}

TEST(WaypointController, WheelLimitBindsBeforeSpeedLimitWhenTurning) {
  ControllerLimits lim;
  lim.max_speed_mm_s = 150;
  lim.max_wheel_mm_s = 150;
  lim.max_turn_rate_rad_s = 3.0;
  const auto out = control_step({0, 0, 0}, {{1000, 300}}, 0, lim);
  EXPECT_LE(std::max(std::fabs(out.left_mm_s), std::fabs(out.right_mm_s)), 150 + 1e-9);
  EXPECT_GT(out.omega_rad_s, 0);  // target to the left: turn counter-clockwise
  EXPECT_LT(out.v_mm_s, 150);
}

TEST(WaypointController, TurnsInPlaceForATargetBehindAndFinishesOnEmptyPlan) {
  ControllerLimits lim;
  const auto out = control_step({0, 0, 0}, {{-500, 0}}, 0, lim);
  EXPECT_EQ(out.v_mm_s, 0.0);
  EXPECT_NEAR(std::fabs(out.omega_rad_s), lim.max_turn_rate_rad_s, 1e-9);
  EXPECT_NEAR(out.left_mm_s, -out.right_mm_s, 1e-9);
  const auto done = control_step({0, 0, 0}, {}, 0, lim);
  EXPECT_TRUE(done.finished);
  EXPECT_EQ(done.left_mm_s, 0.0);
  lim.max_speed_mm_s = -1;
  EXPECT_THROW(validate(lim), InputError);
}

TEST(WaypointController, PassesIntermediateWaypointsWithoutStopping) {
  ControllerLimits lim;
  const std::vector<Eigen::Vector2d> plan = {{500, 0}, {1000, 0}};
  // Just inside the first waypoint's tolerance: it is skipped, and driving on is at full speed.
  const auto out = control_step({465, 0, 0}, plan, 0, lim);
  EXPECT_EQ(out.waypoint_index, 1u);
  EXPECT_NEAR(out.v_mm_s, lim.max_speed_mm_s, 1e-9);
}

TEST(ShieldBotBehaviour, DeadmanStopsTheRobotWhenCommandsStop) {
  SimulatedShieldBot bot({0, 0, 0});
  robot::Message w = robot::make_message(robot::MessageType::kSetWheels, 1);
  w.wheels = {100, 100};
  bot.on_message(w, 1000);
  EXPECT_EQ(bot.behaviour().mode(), robot::RobotMode::kWheels);
  bot.advance(1499);
  EXPECT_EQ(bot.behaviour().wheels().left_mm_s, 100.0f);
  const double x_at_499 = bot.pose().x_mm;
  EXPECT_NEAR(x_at_499, 49.9, 0.5);
  bot.advance(1500);  // 500 ms since the command: the deadman trips
  EXPECT_EQ(bot.behaviour().mode(), robot::RobotMode::kDeadmanStopped);
  EXPECT_EQ(bot.behaviour().wheels().left_mm_s, 0.0f);
  bot.advance(3000);
  EXPECT_NEAR(bot.pose().x_mm, 50.0, 0.5);  // it stayed where it stopped
  // The body is the project's robot model: its odometer is the straight path driven.
  EXPECT_NEAR(bot.odometer_mm(), bot.pose().x_mm, 1e-9);
}

TEST(ShieldBotBehaviour, HeartbeatsKeepItGoingAndSetTheTimeout) {
  SimulatedShieldBot bot({0, 0, 0});
  robot::Message hb = robot::make_message(robot::MessageType::kHeartbeat, 1);
  hb.heartbeat.deadman_ms = 200;
  EXPECT_TRUE(bot.on_message(hb, 0));  // asks for a status reply
  robot::Message w = robot::make_message(robot::MessageType::kSetWheels, 2);
  w.wheels = {50, 50};
  bot.on_message(w, 0);
  for (std::uint32_t t = 150; t <= 1500; t += 150) {
    hb.sequence = static_cast<std::uint8_t>(t / 150 + 2);
    bot.on_message(hb, t);
  }
  EXPECT_EQ(bot.behaviour().mode(), robot::RobotMode::kWheels);
  bot.advance(1699);
  EXPECT_EQ(bot.behaviour().mode(), robot::RobotMode::kWheels);
  bot.advance(1700);
  EXPECT_EQ(bot.behaviour().mode(), robot::RobotMode::kDeadmanStopped);
  const auto status = bot.behaviour().status_message();
  EXPECT_EQ(status.status.mode, robot::RobotMode::kDeadmanStopped);
}

TEST(ShieldBotBehaviour, GarbageNeverDrivesOrFeedsTheDeadmanAndRetriesApplyOnce) {
  SimulatedShieldBot bot({0, 0, 0});
  const std::uint8_t junk[] = {1, 1, 0, 100, 0, 100, 0, 0};  // wheels 100/100 with a wrong CRC
  bot.on_payload(junk, sizeof(junk), 0);
  EXPECT_EQ(bot.behaviour().mode(), robot::RobotMode::kIdle);
  EXPECT_EQ(bot.behaviour().bad_received(), 1);
  robot::Message w = robot::make_message(robot::MessageType::kSetWheels, 7);
  w.wheels = {5000 / 10, 80};  // 500 mm/s is valid on the wire but above this robot's 150
  bot.on_message(w, 10);
  EXPECT_EQ(bot.behaviour().wheels().left_mm_s, 150.0f);
  bot.on_message(w, 20);  // the same sequence again: a retry, not applied twice
  EXPECT_EQ(bot.behaviour().commands_received(), 1);
  bot.on_payload(junk, sizeof(junk), 400);  // garbage does not keep it alive
  bot.advance(519);                         // 499 ms after the retry (which did feed the deadman)
  EXPECT_EQ(bot.behaviour().mode(), robot::RobotMode::kWheels);
  bot.advance(520);
  EXPECT_EQ(bot.behaviour().mode(), robot::RobotMode::kDeadmanStopped);
}

TEST(ShieldBotBehaviour, GoToArrivesByDeadReckoningFromTheCommandedPose) {
  SimulatedShieldBot bot({200, 100, 0.3});
  robot::Message g = robot::make_message(robot::MessageType::kGoTo, 1);
  g.go_to = {600, 400, 200, 100, 300, 120, 15};
  std::uint32_t t = 0;
  bot.on_message(g, t);
  // The host refreshes the command with the true pose every 200 ms, as a gateway would.
  for (std::uint8_t seq = 2; t < 20000 && bot.behaviour().mode() == robot::RobotMode::kGoTo;
       ++seq) {
    t += 200;
    bot.advance(t);
    const auto p = bot.pose();
    g.sequence = seq;
    g.go_to.pose_x_mm = static_cast<std::int16_t>(std::lround(p.x_mm));
    g.go_to.pose_y_mm = static_cast<std::int16_t>(std::lround(p.y_mm));
    g.go_to.pose_heading_mrad = static_cast<std::int16_t>(std::lround(p.heading_rad * 1000));
    if (bot.behaviour().mode() == robot::RobotMode::kGoTo) bot.on_message(g, t);
    const auto& w = bot.behaviour().wheels();
    EXPECT_LE(std::fabs(w.left_mm_s + w.right_mm_s) / 2, 120.0f + 1e-3f);  // commanded max speed
    EXPECT_LE(std::fmax(std::fabs(w.left_mm_s), std::fabs(w.right_mm_s)), 150.0f + 1e-3f);
  }
  EXPECT_EQ(bot.behaviour().mode(), robot::RobotMode::kArrived);
  EXPECT_LT(std::hypot(bot.pose().x_mm - 600, bot.pose().y_mm - 400), 25.0);
  EXPECT_LT(t, 10000u);
}

}  // namespace
}  // namespace swarm::devices
