// One time base: the sim backend stamps its poses with the run's clock (idl/Common.idl: "in
// simulation: since the epoch of the simulation clock"). With a sim clock the stamps are the sim
// time of the clock master's last ClockTick, published here on a DDS domain of this test's own;
// with the wall clock they are wall time.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "support/process.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/localization/pose_source.hpp"
#include "swarm/service/health.hpp"

namespace {

using swarm::localization::LocalizationConfig;

swarm::dds::ParticipantOptions options(const char* name) {
  swarm::dds::ParticipantOptions o;
  o.domain_id = swarm::test::test_domain();
  o.name = name;
  return o;
}

LocalizationConfig sim_config(swarm::world::ClockMode mode) {
  LocalizationConfig c = swarm::localization::default_config();
  c.sim.follow_ground_truth = false;
  c.sim.clock.mode = mode;
  return c;
}

TEST(SimPoseStamps, FollowTheSimClockNotTheWall) {
  swarm::dds::Participant participant(options("sim-clock-test"));
  swarm::dds::Writer<swarm::msg::ClockTick> clock(participant, swarm::dds::topics::kClock);
  auto source = swarm::localization::make_pose_source(sim_config(swarm::world::ClockMode::kAfap),
                                                      participant);
  // Before the first tick the run's clock has no time: no poses (never wall-stamped ones).
  EXPECT_TRUE(source->poll(swarm::service::wall_ns()).empty());
  constexpr std::int64_t kSimNs = 7'250'000'000;  // 7.25 s into the run
  swarm::msg::ClockTick tick;
  tick.header().stamp_ns(swarm::service::wall_ns());  // ClockTick's header is wall time
  tick.sim_time_ns(kSimNs);
  std::vector<swarm::msg::RobotPose> poses;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < give_up) {
    clock.write(tick);  // until the source's clock reader has matched and taken one
    poses = source->poll(swarm::service::wall_ns());
    if (!poses.empty() && poses.front().header().stamp_ns() == kSimNs) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(poses.size(), 5u);  // the default five robots
  for (const auto& p : poses) {
    EXPECT_EQ(p.header().stamp_ns(), kSimNs) << "robot " << p.robot_id();
    EXPECT_EQ(p.source_stamp_ns(), kSimNs) << "robot " << p.robot_id();
  }
}

TEST(SimPoseStamps, AreWallTimeWithTheWallClock) {
  swarm::dds::Participant participant(options("wall-clock-test"));
  auto source = swarm::localization::make_pose_source(sim_config(swarm::world::ClockMode::kWall),
                                                      participant);
  const std::int64_t before = swarm::service::wall_ns();
  const auto poses = source->poll(before);
  const std::int64_t after = swarm::service::wall_ns();
  ASSERT_EQ(poses.size(), 5u);
  for (const auto& p : poses) {
    EXPECT_GE(p.header().stamp_ns(), before);
    EXPECT_LE(p.header().stamp_ns(), after);
    EXPECT_EQ(p.source_stamp_ns(), p.header().stamp_ns());
  }
}

}  // namespace
