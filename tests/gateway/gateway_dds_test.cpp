// swarm-gateway in process over DDS, on a domain of this test's own: a plan is executed (MOVING,
// then ARRIVED at the goal, ground truth and ClockTicks advancing), a re-sent plan is ignored, and
// stale poses stop the robots within 500 ms until they return.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "support/test_domain.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/gateway/service.hpp"

namespace {

using namespace std::chrono_literals;
using swarm::gateway::GatewayConfig;

swarm::dds::ParticipantOptions participant_options(int domain) {
  swarm::dds::ParticipantOptions o;
  o.domain_id = domain;
  o.name = "gateway-test";
  return o;
}

struct Seen {
  std::int64_t steady_ns;
  swarm::msg::RobotStatus status;
};

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// The gateway running on its own thread for the length of a test.
class RunningGateway {
 public:
  RunningGateway(GatewayConfig config, int domain) : config_(std::move(config)) {
    options_.domain = domain;
    options_.run_id = "gateway-test";
    service_ = std::make_unique<swarm::gateway::GatewayService>(config_, options_);
    thread_ = std::thread([this] { summary_ = service_->run(); });
  }
  ~RunningGateway() { stop(); }
  swarm::gateway::GatewaySummary stop() {
    service_->stop();
    if (thread_.joinable()) thread_.join();
    return summary_;
  }

 private:
  GatewayConfig config_;
  swarm::service::CommonOptions options_;
  std::unique_ptr<swarm::gateway::GatewayService> service_;
  swarm::gateway::GatewaySummary summary_;
  std::thread thread_;
};

// Status and ground truth as seen by another service.
class Observer {
 public:
  explicit Observer(swarm::dds::Participant& p)
      : status_(
            p, swarm::dds::topics::kRobotStatus,
            [this](const swarm::msg::RobotStatus& s, const eprosima::fastdds::dds::SampleInfo&) {
              std::lock_guard<std::mutex> lock(mutex_);
              statuses_.push_back({steady_ns(), s});
            }),
        truth_(
            p, swarm::dds::topics::kGroundTruth,
            [this](const swarm::msg::RobotPose& pose, const eprosima::fastdds::dds::SampleInfo&) {
              std::lock_guard<std::mutex> lock(mutex_);
              truth_poses_.push_back(pose);
            }),
        clock_(p, swarm::dds::topics::kClock,
               [this](const swarm::msg::ClockTick& t, const eprosima::fastdds::dds::SampleInfo&) {
                 std::lock_guard<std::mutex> lock(mutex_);
                 ticks_.push_back(t.sim_time_ns());
               }),
        health_(
            p, swarm::dds::topics::kHealth,
            [this](const swarm::msg::ServiceHealth& h, const eprosima::fastdds::dds::SampleInfo&) {
              std::lock_guard<std::mutex> lock(mutex_);
              if (h.service() == "gateway") health_levels_.push_back(h.level());
            }) {}

  /// Waits for a status of robot `id` in `state` (at or after index `from`); its index, or -1.
  int wait_status(std::uint32_t id, swarm::msg::RobotState state, std::size_t from,
                  std::chrono::milliseconds timeout) {
    int found = -1;
    swarm::dds::wait_until(
        [&] {
          std::lock_guard<std::mutex> lock(mutex_);
          for (std::size_t k = from; k < statuses_.size(); ++k) {
            if (statuses_[k].status.robot_id() == id && statuses_[k].status.state() == state) {
              found = static_cast<int>(k);
              return true;
            }
          }
          return false;
        },
        timeout);
    return found;
  }
  Seen status(int k) {
    std::lock_guard<std::mutex> lock(mutex_);
    return statuses_.at(static_cast<std::size_t>(k));
  }
  std::size_t status_count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return statuses_.size();
  }
  std::vector<swarm::msg::RobotStatus> statuses_of(std::uint32_t id) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<swarm::msg::RobotStatus> out;
    for (const auto& s : statuses_) {
      if (s.status.robot_id() == id) out.push_back(s.status);
    }
    return out;
  }
  std::vector<std::int64_t> ticks() {
    std::lock_guard<std::mutex> lock(mutex_);
    return ticks_;
  }
  std::vector<swarm::msg::RobotPose> truth() {
    std::lock_guard<std::mutex> lock(mutex_);
    return truth_poses_;
  }
  std::vector<swarm::msg::HealthLevel> health() {
    std::lock_guard<std::mutex> lock(mutex_);
    return health_levels_;
  }

 private:
  std::mutex mutex_;
  std::vector<Seen> statuses_;
  std::vector<swarm::msg::RobotPose> truth_poses_;
  std::vector<std::int64_t> ticks_;
  std::vector<swarm::msg::HealthLevel> health_levels_;
  swarm::dds::Reader<swarm::msg::RobotStatus> status_;
  swarm::dds::Reader<swarm::msg::RobotPose> truth_;
  swarm::dds::Reader<swarm::msg::ClockTick> clock_;
  swarm::dds::Reader<swarm::msg::ServiceHealth> health_;
};

swarm::msg::IterationPlan make_plan(std::uint32_t iteration, std::uint32_t robot, double x,
                                    double y) {
  swarm::msg::IterationPlan plan;
  plan.header().run_id("gateway-test");
  plan.iteration(iteration);
  swarm::msg::RobotPlan rp;
  rp.robot_id(robot);
  rp.goal().x_mm(x);
  rp.goal().y_mm(y);
  rp.requested(rp.goal());
  swarm::msg::Point2 w;
  w.x_mm(x);
  w.y_mm(y);
  rp.waypoints().push_back(w);
  plan.plans().push_back(rp);
  return plan;
}

TEST(GatewayDds, ExecutesAPlanAndIsTheClockMasterInAfap) {
  const int domain = swarm::test::test_domain(0);
  GatewayConfig config = swarm::gateway::default_config();
  config.world.clock = {swarm::world::ClockMode::kAfap, 1.0};
  config.require_poses = false;
  config.sim.limits.ideal = true;
  const auto& robot = config.world.robots.at(0);
  const Eigen::Vector2d goal = robot.start_mm + Eigen::Vector2d(300.3, 400.7);
  ASSERT_TRUE(config.world.in_arena(goal));

  swarm::dds::Participant participant(participant_options(domain));
  Observer observer(participant);
  swarm::dds::Writer<swarm::msg::IterationPlan> plans(participant, swarm::dds::topics::kPlans);
  RunningGateway gateway(config, domain);
  ASSERT_TRUE(plans.wait_for_readers(1, 10s));
  ASSERT_GE(observer.wait_status(robot.id, swarm::msg::ROBOT_IDLE, 0, 10s), 0);

  ASSERT_TRUE(plans.write(make_plan(0, robot.id, goal.x(), goal.y())));
  const int moving = observer.wait_status(robot.id, swarm::msg::ROBOT_MOVING, 0, 10s);
  ASSERT_GE(moving, 0);
  const int arrived = observer.wait_status(robot.id, swarm::msg::ROBOT_ARRIVED, moving, 10s);
  ASSERT_GT(arrived, moving);
  const auto a = observer.status(arrived).status;
  EXPECT_EQ(a.iteration(), 0u);
  EXPECT_EQ(a.position().x_mm(), goal.x());  // ideal: bit for bit
  EXPECT_EQ(a.position().y_mm(), goal.y());
  EXPECT_EQ(a.backend().to_string(), "sim");
  EXPECT_EQ(a.header().run_id().to_string(), "gateway-test");
  EXPECT_GE(a.distance_mm(), (goal - robot.start_mm).norm() - 1e-6);
  EXPECT_GT(a.header().stamp_ns(), observer.status(moving).status.header().stamp_ns());
  // A 500 mm drive at 200 mm/s takes 2.5 s of sim time: afap does it in far less wall time.
  EXPECT_GE(a.header().stamp_ns() - observer.status(moving).status.header().stamp_ns(),
            2'400'000'000);

  // The re-sent plan is ignored: no new MOVING.
  const std::size_t before = observer.status_count();
  ASSERT_TRUE(plans.write(make_plan(0, robot.id, 100.0, 100.0)));
  std::this_thread::sleep_for(300ms);
  EXPECT_LT(observer.wait_status(robot.id, swarm::msg::ROBOT_MOVING, before, 10ms), 0);

  // The clock keeps going while nothing moves, never backwards.
  const auto ticks_then = observer.ticks();
  std::this_thread::sleep_for(200ms);
  const auto ticks = observer.ticks();
  ASSERT_GT(ticks.size(), ticks_then.size());
  ASSERT_FALSE(ticks_then.empty());
  EXPECT_GE(ticks.back() - ticks_then.back(), 1'000'000'000);  // >= 1 s sim in 0.2 s wall
  for (std::size_t k = 1; k < ticks.size(); ++k) EXPECT_GE(ticks[k], ticks[k - 1]);
  // Ground truth shows the robot at its goal.
  bool truth_at_goal = false;
  for (const auto& p : observer.truth()) {
    truth_at_goal =
        truth_at_goal || (p.robot_id() == robot.id && p.x_mm() == goal.x() && p.y_mm() == goal.y());
  }
  EXPECT_TRUE(truth_at_goal);
  const auto summary = gateway.stop();
  EXPECT_EQ(summary.plans_started, 1u);
  EXPECT_EQ(summary.plans_ignored, 1u);
}

TEST(GatewayDds, StalePosesStopEveryRobotWithin500msAndFreshPosesResume) {
  const int domain = swarm::test::test_domain(1);
  GatewayConfig config = swarm::gateway::default_config();  // wall clock
  config.require_poses = true;
  const auto& robot = config.world.robots.at(0);
  const Eigen::Vector2d goal = robot.start_mm + Eigen::Vector2d(0, 2000);
  ASSERT_TRUE(config.world.in_arena(goal));

  swarm::dds::Participant participant(participant_options(domain));
  Observer observer(participant);
  swarm::dds::Writer<swarm::msg::IterationPlan> plans(participant, swarm::dds::topics::kPlans);
  swarm::dds::Writer<swarm::msg::RobotPose> poses(participant, swarm::dds::topics::kPoses);
  std::atomic<bool> publish_poses{true}, quit{false};
  std::thread localization([&] {
    while (!quit) {
      if (publish_poses) {
        for (const auto& r : config.world.robots) {
          swarm::msg::RobotPose p;
          p.robot_id(r.id);
          p.x_mm(r.start_mm.x());
          p.y_mm(r.start_mm.y());
          p.quality(swarm::msg::POSE_OK);
          poses.write(p);
        }
      }
      std::this_thread::sleep_for(10ms);
    }
  });
  RunningGateway gateway(config, domain);
  ASSERT_TRUE(plans.wait_for_readers(1, 10s));
  ASSERT_TRUE(plans.write(make_plan(0, robot.id, goal.x(), goal.y())));
  const int moving = observer.wait_status(robot.id, swarm::msg::ROBOT_MOVING, 0, 10s);
  ASSERT_GE(moving, 0);
  std::this_thread::sleep_for(500ms);

  publish_poses = false;
  const std::int64_t stopped_poses = steady_ns();
  const int stopped = observer.wait_status(robot.id, swarm::msg::ROBOT_STOPPED, moving, 3s);
  ASSERT_GE(stopped, 0);
  const auto stop_seen = observer.status(stopped);
  EXPECT_LE(stop_seen.steady_ns - stopped_poses, 500'000'000);
  EXPECT_NE(stop_seen.status.detail().to_string().find("stale poses"), std::string::npos);
  std::this_thread::sleep_for(400ms);
  // Halted: no progress while stopped.
  const auto all = observer.statuses_of(robot.id);
  EXPECT_EQ(all.back().state(), swarm::msg::ROBOT_STOPPED);

  publish_poses = true;
  const int resumed = observer.wait_status(robot.id, swarm::msg::ROBOT_MOVING, stopped, 3s);
  ASSERT_GT(resumed, stopped);
  const auto resumed_status = observer.status(resumed).status;
  EXPECT_NEAR(resumed_status.position().y_mm(), stop_seen.status.position().y_mm(), 2.1);
  bool error_health = false;
  for (auto level : observer.health())
    error_health = error_health || level == swarm::msg::HEALTH_ERROR;
  EXPECT_TRUE(error_health);
  const auto summary = gateway.stop();
  EXPECT_EQ(summary.safety_stops, 1u);
  quit = true;
  localization.join();
}

}  // namespace
