// The gateway's xbee backend against emulated Shield-Bots (the firmware's own behaviour) behind an
// emulated XBee on a pseudo-terminal: paths driven on pose feedback within the speed limits,
// paths outside the arena refused, give-up -> faulty, stale poses and halts stop the robots, the
// robot-side deadman stops a robot whose gateway went silent, and a mixed swarm says which robot
// runs where.
#include "swarm/gateway/xbee_backend.hpp"

#include <gtest/gtest.h>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <chrono>
#include <cmath>
#include <functional>
#include <thread>

#include "swarm/devices/shieldbot_fleet_emulator.hpp"
#include "swarm/gateway/config.hpp"
#include "swarm/gateway/mixed_backend.hpp"

namespace swarm::gateway {
namespace {

namespace asio = boost::asio;
using namespace std::chrono_literals;
using devices::FleetSnapshot;

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

constexpr std::uint64_t kAddress1 = 0x0013A20040AD1001ull, kAddress2 = 0x0013A20040AD1002ull;
const field::Bounds kArena{0, 0, 3000, 3000};

/// Two Shield-Bots on their own io thread.
class Robots {
 public:
  explicit Robots(codecs::ApiMode mode = codecs::ApiMode::kEscaped)
      : work_(asio::make_work_guard(io_)) {
    fleet_ = std::make_unique<devices::ShieldBotFleetEmulator>(
        io_, mode,
        std::vector<devices::EmulatedShieldBot>{{1, kAddress1, {500, 500, 0}},
                                                {2, kAddress2, {500, 1500, 0}}});
    thread_ = std::thread([this] { io_.run(); });
  }
  ~Robots() {
    asio::post(io_, [this] { fleet_->stop(); });
    work_.reset();
    thread_.join();
  }
  const std::string& device() const { return fleet_->device_path(); }
  FleetSnapshot robot(int id) const {
    for (const auto& s : fleet_->snapshot()) {
      if (s.robot_id == id) return s;
    }
    return {};
  }
  void fail_next(int id, int n) {
    asio::post(io_, [this, id, n] { fleet_->fail_next(id, n); });
  }
  void send_raw(codecs::Bytes bytes) {
    asio::post(io_, [this, bytes] { fleet_->send_raw(bytes); });
  }

 private:
  asio::io_context io_;
  asio::executor_work_guard<asio::io_context::executor_type> work_;
  std::unique_ptr<devices::ShieldBotFleetEmulator> fleet_;
  std::thread thread_;
};

XbeeBackendConfig config(const std::string& device) {
  XbeeBackendConfig c;
  c.serial.device = device;
  c.serial.api_mode = codecs::ApiMode::kEscaped;
  c.serial.baud = 115200;
  c.link.robots = {{1, kAddress1}, {2, kAddress2}};
  c.link.status_timeout_s = 0.2;
  c.link.deadman_ms = 400;
  c.limits.goal_tolerance_mm = 10.0;
  c.limits.max_speed_mm_s = 120.0;
  c.limits.max_wheel_mm_s = 130.0;
  c.control_rate_hz = 20.0;
  c.heartbeat_period_s = 0.1;
  return c;
}

const std::vector<XbeeRobotStart> kStarts{{1, {500, 500, 0}}, {2, {500, 1500, 0}}};

/// Plays the gateway loop and localization: poses from the emulated robots (unless `blind`
/// says otherwise for that robot) then one step, every 5 ms, until done() or the timeout.
template <typename Done>
bool run_loop(RobotBackend& backend, const Robots& robots, Done done,
              std::chrono::milliseconds timeout, std::function<bool(std::uint32_t)> blind = {}) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    for (const std::uint32_t id : {1u, 2u}) {
      if (blind && blind(id)) continue;
      const auto s = robots.robot(static_cast<int>(id));
      backend.on_pose(id, {s.pose.x_mm, s.pose.y_mm, s.pose.heading_rad}, now_ns());
    }
    backend.step(now_ns(), 0.005);
    if (done()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return done();
}

TEST(XbeeBackend, DrivesEachRobotAlongItsPathToTheGoalWithinTheLimits) {
  Robots robots;
  XbeeBackend backend(config(robots.device()), kStarts, kArena, {});
  backend.drive(1, {{700, 700}, {800, 500}});
  backend.drive(2, {{750, 1400}});
  ASSERT_TRUE(run_loop(
      backend, robots, [&] { return !backend.report(1).has_path && !backend.report(2).has_path; },
      30s));
  // Within the goal tolerance (+ the distance driven in one control period at low speed).
  const auto r1 = robots.robot(1), r2 = robots.robot(2);
  EXPECT_LT(std::hypot(r1.pose.x_mm - 800, r1.pose.y_mm - 500), 25.0);
  EXPECT_LT(std::hypot(r2.pose.x_mm - 750, r2.pose.y_mm - 1400), 25.0);
  EXPECT_LE(r1.max_wheel_commanded, 130.0);
  EXPECT_GT(r1.max_wheel_commanded, 50.0);
  EXPECT_GT(backend.report(1).odometer_mm, 400.0);
  EXPECT_FALSE(backend.report(1).fault);
  // Stopped on arrival: the wheels are at zero after the stop was delivered.
  ASSERT_TRUE(run_loop(
      backend, robots,
      [&] { return robots.robot(1).left_mm_s == 0 && robots.robot(2).right_mm_s == 0; }, 5s));
  EXPECT_GT(backend.fleet().commander().state(1).delivered, 5u);
}

TEST(XbeeBackend, GarbageOnTheLineIsCountedAndDroppedAndDrivesNothing) {
  Robots robots;
  XbeeBackend backend(config(robots.device()), kStarts, kArena, {});
  // Bytes outside frames, a frame with a bad checksum, a truncated frame cut by a new start byte.
  robots.send_raw({0x00, 0x13, 0xFF, 0x7E, 0x00, 0x02, 0x8B, 0x01, 0x00, 0x7E, 0x00, 0x05, 0x90});
  ASSERT_TRUE(run_loop(
      backend, robots,
      [&] { return backend.line_stats().garbage_bytes > 0 && backend.line_stats().rejected() > 0; },
      10s));
  EXPECT_EQ(robots.robot(1).max_wheel_commanded, 0.0);
  EXPECT_FALSE(backend.report(1).fault);
  // What the gateway adds to its health's rejected count.
  EXPECT_EQ(backend.rejected_input(),
            std::uint64_t{backend.line_stats().garbage_bytes} + backend.line_stats().rejected());
  EXPECT_GE(backend.rejected_input(), 2u);
  // The link still works afterwards.
  backend.drive(1, {{650, 500}});
  ASSERT_TRUE(run_loop(
      backend, robots, [&] { return !backend.report(1).has_path; }, 20s));
  EXPECT_NE(backend.summary().find("garbage byte(s)"), std::string::npos) << backend.summary();
}

TEST(XbeeBackend, APathLeavingTheArenaIsRefusedAndTheRobotStaysPut) {
  Robots robots;
  XbeeBackend backend(config(robots.device()), kStarts, kArena, {});
  backend.drive(1, {{700, 700}, {3500, 700}});
  EXPECT_FALSE(backend.report(1).has_path);
  EXPECT_EQ(backend.fleet().refused_paths(), 1u);
  backend.drive(2, {{600, 1500}});  // meanwhile robot 2 goes, so the loop has something to wait for
  ASSERT_TRUE(run_loop(
      backend, robots, [&] { return !backend.report(2).has_path; }, 20s));
  const auto r1 = robots.robot(1);
  EXPECT_EQ(r1.max_wheel_commanded, 0.0);
  EXPECT_NEAR(r1.pose.x_mm, 500.0, 1e-9);
}

TEST(XbeeBackend, ARobotWhoseDeliveriesKeepFailingIsFaultyAndTheOtherGoesOn) {
  Robots robots;
  XbeeBackend backend(config(robots.device()), kStarts, kArena, {});
  robots.fail_next(1, 1000);
  backend.drive(1, {{900, 500}});
  backend.drive(2, {{800, 1500}});
  ASSERT_TRUE(run_loop(
      backend, robots, [&] { return backend.report(1).fault && !backend.report(2).has_path; },
      30s));
  EXPECT_NE(backend.report(1).fault_detail.find("gave up"), std::string::npos)
      << backend.report(1).fault_detail;
  EXPECT_FALSE(backend.report(1).has_path);
  EXPECT_TRUE(backend.fleet().commander().state(1).faulty);
  EXPECT_FALSE(backend.report(2).fault);
  EXPECT_LT(std::hypot(robots.robot(2).pose.x_mm - 800, robots.robot(2).pose.y_mm - 1500), 25.0);
  // A faulty robot gets no motion afterwards.
  backend.drive(1, {{600, 600}});
  EXPECT_FALSE(backend.report(1).has_path);
}

TEST(XbeeBackend, StalePosesStopTheRobotUntilTheyComeBack) {
  Robots robots;
  XbeeBackend backend(config(robots.device()), kStarts, kArena, {});
  backend.drive(1, {{1500, 500}});
  ASSERT_TRUE(run_loop(
      backend, robots, [&] { return robots.robot(1).left_mm_s > 50; }, 10s));
  // Localization loses robot 1: after pose_timeout_s (0.5 s) the gateway stops it.
  ASSERT_TRUE(run_loop(
      backend, robots,
      [&] { return robots.robot(1).left_mm_s == 0 && robots.robot(1).right_mm_s == 0; }, 10s,
      [](std::uint32_t id) { return id == 1; }));
  EXPECT_TRUE(backend.report(1).has_path);  // the path is kept
  const double x_stopped = robots.robot(1).pose.x_mm;
  EXPECT_LT(x_stopped, 1400.0);
  // Poses again: it drives on to the goal.
  ASSERT_TRUE(run_loop(
      backend, robots, [&] { return !backend.report(1).has_path; }, 30s));
  EXPECT_LT(std::abs(robots.robot(1).pose.x_mm - 1500), 25.0);
}

TEST(XbeeBackend, HaltingStopsEveryRobotAndReleasingResumesThePaths) {
  Robots robots;
  XbeeBackend backend(config(robots.device()), kStarts, kArena, {});
  backend.drive(1, {{1500, 500}});
  backend.drive(2, {{1500, 1500}});
  ASSERT_TRUE(run_loop(
      backend, robots,
      [&] { return robots.robot(1).left_mm_s > 50 && robots.robot(2).left_mm_s > 50; }, 10s));
  backend.set_halted(true);
  ASSERT_TRUE(run_loop(
      backend, robots,
      [&] {
        const auto a = robots.robot(1), b = robots.robot(2);
        return a.left_mm_s == 0 && a.right_mm_s == 0 && b.left_mm_s == 0 && b.right_mm_s == 0;
      },
      5s));
  // Halted for a while: no robot moves (heartbeats keep the link checked but drive nothing).
  const auto before = robots.robot(1).pose;
  run_loop(
      backend, robots, [] { return false; }, 600ms);
  EXPECT_NEAR(robots.robot(1).pose.x_mm, before.x_mm, 1e-6);
  backend.set_halted(false);
  ASSERT_TRUE(run_loop(
      backend, robots, [&] { return !backend.report(1).has_path && !backend.report(2).has_path; },
      40s));
}

TEST(XbeeBackend, TheRobotStopsOnItsOwnWhenTheGatewayGoesSilent) {
  Robots robots;
  XbeeBackend backend(config(robots.device()), kStarts, kArena, {});
  backend.drive(1, {{2500, 500}});
  ASSERT_TRUE(run_loop(
      backend, robots, [&] { return robots.robot(1).left_mm_s > 50; }, 10s));
  // The gateway hangs (no more steps): the firmware's deadman (400 ms) stops the robot.
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (robots.robot(1).mode != codecs::robot::RobotMode::kDeadmanStopped &&
         std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_EQ(robots.robot(1).mode, codecs::robot::RobotMode::kDeadmanStopped);
  EXPECT_EQ(robots.robot(1).left_mm_s, 0.0);
}

TEST(XbeeBackend, AMixedSwarmSaysWhichRobotRunsWhere) {
  Robots robots;
  auto cfg = config(robots.device());
  cfg.link.robots = {{1, kAddress1}};
  auto xbee = std::make_unique<XbeeBackend>(cfg, std::vector<XbeeRobotStart>{{1, {500, 500, 0}}},
                                            kArena, devices::LogFn{});
  swarm::devices::KinematicLimits limits;
  auto sim = std::make_unique<SimBackend>(std::vector<SimRobotStart>{{2, {500, 1500, 0}}}, limits);
  MixedBackend mixed(std::move(xbee), std::move(sim));
  EXPECT_EQ(mixed.name(), "mixed");
  EXPECT_EQ(mixed.robot_ids(), (std::vector<std::uint32_t>{1, 2}));
  EXPECT_EQ(mixed.robot_backend(1), "xbee");
  EXPECT_EQ(mixed.robot_backend(2), "sim");
  EXPECT_EQ(mixed.simulated_robot_ids(), std::vector<std::uint32_t>{2});
  EXPECT_FALSE(mixed.simulated());
  mixed.drive(1, {{700, 500}});
  mixed.drive(2, {{700, 1500}});
  ASSERT_TRUE(run_loop(
      mixed, robots, [&] { return !mixed.report(1).has_path && !mixed.report(2).has_path; }, 30s,
      [](std::uint32_t id) { return id == 2; }));
  EXPECT_LT(std::abs(robots.robot(1).pose.x_mm - 700), 25.0);  // the emulated Shield-Bot moved
  EXPECT_LT(std::abs(mixed.report(2).pose.x_mm - 700), 10.0);  // the simulated robot moved
  EXPECT_NEAR(robots.robot(2).pose.x_mm, 500.0, 1e-9);         // the emulated robot 2 is not driven
}

}  // namespace
}  // namespace swarm::gateway
