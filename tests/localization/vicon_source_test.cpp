// The vicon backend without DDS: pure mapping and health assessment, then ViconPoseSource on a
// real UDP socket (127.0.0.1, port 0) fed by ViconEmulator, with an injected clock so "too old"
// needs no sleeping.
#include <gtest/gtest.h>

#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <cmath>

#include "swarm/devices/vicon_emulator.hpp"
#include "swarm/localization/vicon_pose_source.hpp"

namespace swarm::localization {
namespace {
namespace dev = swarm::devices;
namespace asio = boost::asio;
using namespace std::chrono_literals;
using swarm::service::HealthLevel;

dev::ViconConfig three_robots() {
  dev::ViconConfig c;
  c.bind_address = "127.0.0.1";
  c.port = 0;
  for (int i = 1; i <= 3; ++i) c.robots.push_back({i, "robot" + std::to_string(i)});
  return c;
}

dev::TrackedPose device_pose(int id, std::uint32_t frame) {
  dev::TrackedPose p;
  p.robot_id = id;
  p.object_name = "robot" + std::to_string(id);
  p.frame_number = frame;
  p.x_mm = 1234.5;
  p.y_mm = -20.25;
  p.heading_rad = 0.75;
  p.rot_z_rad = 0.75;
  p.source_stamp_ns = 1'000'000'000'000;
  p.receive_stamp_ns = 1'000'004'000'000;
  return p;
}

TEST(ViconMapping, ReceivedPoseBecomesAViconMessageStampedAtReceipt) {
  const auto m = to_pose_message(device_pose(2, 77));
  EXPECT_EQ(m.robot_id(), 2u);
  EXPECT_EQ(m.frame_number(), 77u);
  EXPECT_EQ(m.source_stamp_ns(), 1'000'000'000'000);
  EXPECT_EQ(m.header().stamp_ns(), 1'000'004'000'000);
  EXPECT_EQ(m.x_mm(), 1234.5);
  EXPECT_EQ(m.y_mm(), -20.25);
  EXPECT_EQ(m.heading_rad(), 0.75);
  EXPECT_EQ(m.quality(), swarm::msg::POSE_OK);
  EXPECT_EQ(m.source(), "vicon");
}

TEST(ViconMapping, HeadingIsWrappedIntoMinusPiToPi) {
  auto p = device_pose(1, 1);
  p.heading_rad = 3 * M_PI / 2;
  EXPECT_NEAR(to_pose_message(p).heading_rad(), -M_PI / 2, 1e-12);
  p.heading_rad = -M_PI;
  EXPECT_EQ(to_pose_message(p).heading_rad(), M_PI);
}

TEST(ViconMapping, RepeatedValuesAndFrameGapsAreStale) {
  auto p = device_pose(1, 1);
  EXPECT_EQ(quality_of(p), swarm::msg::POSE_OK);
  p.flags = dev::kFrameGap;
  EXPECT_EQ(quality_of(p), swarm::msg::POSE_STALE);
  p.flags = dev::kRepeated;
  p.stale = true;
  EXPECT_EQ(quality_of(p), swarm::msg::POSE_STALE);
}

TEST(ViconHealth, WarnsUntilTheFirstDatagramThenOkWhenAllTrackedInBand) {
  const auto config = three_robots();
  std::vector<ViconRobotState> robots{{1, "robot1"}, {2, "robot2"}, {3, "robot3"}};
  dev::ViconStats stats;
  auto s = assess_vicon(stats, robots, config);
  EXPECT_EQ(s.level, HealthLevel::kWarn);
  EXPECT_EQ(s.message, "no Vicon datagrams received yet");
  stats.datagrams = 10;
  stats.rate_hz = 100;
  for (auto& r : robots) r.seen = true, r.stale = false, r.reasons = dev::kFresh;
  s = assess_vicon(stats, robots, config);
  EXPECT_EQ(s.level, HealthLevel::kOk);
  EXPECT_EQ(s.message, "tracking 3 robot(s)");
}

TEST(ViconHealth, NamesEveryProblem) {
  const auto config = three_robots();
  std::vector<ViconRobotState> robots{{1, "robot1"}, {2, "robot2"}, {3, "robot3"}};
  dev::ViconStats stats;
  stats.datagrams = 10;
  stats.rate_hz = 12;
  stats.rate_in_band = false;
  robots[0].seen = true;
  robots[0].lost = true;
  robots[0].reasons = dev::kTooOld;
  robots[1].seen = true;
  robots[1].reasons = dev::kRepeated;
  const auto s = assess_vicon(stats, robots, config);
  EXPECT_EQ(s.level, HealthLevel::kWarn);
  EXPECT_EQ(s.message,
            "datagram rate 12.0 Hz outside [50.0, 150.0] Hz; lost: 1 (robot1: too old); "
            "stale: 2 (robot2: repeated values); not seen yet: 3 (robot3)");
}

TEST(ViconHealth, LongRobotListsAreCut) {
  auto config = three_robots();
  std::vector<ViconRobotState> robots;
  for (int i = 1; i <= 40; ++i) robots.push_back({i, "a-rather-long-object-" + std::to_string(i)});
  dev::ViconStats stats;
  stats.datagrams = 1;
  const auto s = assess_vicon(stats, robots, config);
  EXPECT_NE(s.message.find("+34 more"), std::string::npos) << s.message;
  EXPECT_LT(s.message.size(), 256u);
}

// A ViconPoseSource on an ephemeral port, its clock under the test's control.
struct SourceFixture : ::testing::Test {
  std::atomic<long long> now{dev::system_now_ns()};
  ViconPoseSource source{three_robots(), {}, [this] { return now.load(); }};
  asio::io_context io;
  dev::ViconEmulator emulator{io, [this] {
                                dev::ViconEmulatorOptions o;
                                o.port = source.local_port();
                                return o;
                              }()};

  // Polls until `count` poses came out (or 3 s passed); returns them.
  std::vector<swarm::msg::RobotPose> collect(std::size_t count) {
    std::vector<swarm::msg::RobotPose> got;
    const auto end = std::chrono::steady_clock::now() + 3s;
    while (got.size() < count && std::chrono::steady_clock::now() < end) {
      source.wait_for_input(20ms);
      for (auto& p : source.poll(0)) got.push_back(std::move(p));
    }
    return got;
  }
  void send_frame(double x) {
    ASSERT_TRUE(emulator.send_poses(
        {{"robot1", x, 100, 0.1}, {"robot2", x, 200, 0.2}, {"robot3", x, 300, 0.3}}));
  }
};

TEST_F(SourceFixture, EachDatagramsPosesComeOutAtOnceAsOk) {
  EXPECT_EQ(source.cadence(), Cadence::kEventDriven);
  EXPECT_EQ(source.status(0).message, "no Vicon datagrams received yet");
  send_frame(10);
  const auto got = collect(3);
  ASSERT_EQ(got.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(got[i].robot_id(), i + 1);
    EXPECT_EQ(got[i].frame_number(), 1u);
    EXPECT_EQ(got[i].y_mm(), 100.0 * static_cast<double>(i + 1));
    EXPECT_EQ(got[i].quality(), swarm::msg::POSE_OK);
    EXPECT_EQ(got[i].header().stamp_ns(), now.load());  // stamped by the injected clock
  }
  EXPECT_EQ(source.received(), 1u);
  EXPECT_EQ(source.status(0).level, HealthLevel::kOk);
}

TEST_F(SourceFixture, GarbageIsCountedAndDroppedAndTrackingGoesOn) {
  asio::ip::udp::socket raw(io, asio::ip::udp::endpoint(asio::ip::udp::v4(), 0));
  const asio::ip::udp::endpoint target(asio::ip::make_address("127.0.0.1"), source.local_port());
  const std::uint8_t truncated[] = {1, 0, 0, 0, 3, 0, 72};
  const std::uint8_t trailing[] = {1, 0, 0, 0, 0, 0xff};
  raw.send_to(asio::buffer(truncated), target);
  raw.send_to(asio::buffer(trailing), target);
  send_frame(10);
  const auto got = collect(3);
  EXPECT_EQ(got.size(), 3u);
  EXPECT_EQ(source.rejected(), 2u);
  EXPECT_EQ(source.stats().rejected_by_reason.at(swarm::codecs::DecodeError::kTruncated), 1u);
  EXPECT_EQ(source.stats().rejected_by_reason.at(swarm::codecs::DecodeError::kTrailingBytes), 1u);
}

TEST_F(SourceFixture, SilenceMakesSeenRobotsLostWithTheirLastPoseThenFreshAgain) {
  send_frame(10);
  ASSERT_EQ(collect(3).size(), 3u);
  now += 300'000'000;  // past stale.max_age_s = 0.2 s with no datagram
  const auto lost = collect(3);
  ASSERT_EQ(lost.size(), 3u);
  for (const auto& p : lost) {
    EXPECT_EQ(p.quality(), swarm::msg::POSE_LOST);
    EXPECT_EQ(p.x_mm(), 10.0);        // last known position
    EXPECT_EQ(p.frame_number(), 1u);  // of the last measurement
    EXPECT_EQ(p.header().stamp_ns(), now.load());
    EXPECT_LT(p.source_stamp_ns(), p.header().stamp_ns());
  }
  const auto status = source.status(0);
  EXPECT_EQ(status.level, HealthLevel::kWarn);
  EXPECT_NE(status.message.find("lost: 1 (robot1: "), std::string::npos) << status.message;
  send_frame(20);
  const auto fresh = collect(3);
  ASSERT_EQ(fresh.size(), 3u);
  for (const auto& p : fresh) EXPECT_EQ(p.quality(), swarm::msg::POSE_OK);
  for (const auto& r : source.robots()) EXPECT_FALSE(r.lost) << r.robot_id;
}

TEST_F(SourceFixture, AnObjectMissingFromTheFramesIsLostWhileTheOthersStayOk) {
  send_frame(10);
  ASSERT_EQ(collect(3).size(), 3u);
  std::vector<swarm::msg::RobotPose> later;
  for (int i = 1; i <= 10; ++i) {  // stale.missing_frames = 10 frames without robot3
    ASSERT_TRUE(
        emulator.send_poses({{"robot1", 10.0 + i, 100, 0.1}, {"robot2", 10.0 + i, 200, 0.2}}));
    const bool last = i == 10;
    for (auto& p : collect(last ? 3 : 2)) later.push_back(std::move(p));
  }
  ASSERT_EQ(later.size(), 21u);
  std::vector<swarm::msg::RobotPose> lost;
  for (const auto& p : later) {
    if (p.quality() == swarm::msg::POSE_LOST) {
      lost.push_back(p);
    } else {
      EXPECT_EQ(p.quality(), swarm::msg::POSE_OK);
      EXPECT_NE(p.robot_id(), 3u);
    }
  }
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0].robot_id(), 3u);
  EXPECT_EQ(lost[0].frame_number(), 1u);  // its last measurement
  EXPECT_EQ(lost[0].x_mm(), 10.0);
  EXPECT_NE(source.status(0).message.find("lost: 3 (robot3: missing)"), std::string::npos)
      << source.status(0).message;
}

TEST_F(SourceFixture, ExactRepeatsBecomeStale) {
  std::vector<swarm::msg::RobotPose> all;
  for (int i = 0; i < 12; ++i) {
    send_frame(10);  // the same values every frame: Tracker repeating a lost object
    for (auto& p : collect(3)) all.push_back(std::move(p));
  }
  ASSERT_EQ(all.size(), 36u);
  // repeat_frames = 10: frames 1..9 are OK, from the 10th identical frame on STALE.
  EXPECT_EQ(all[8 * 3].quality(), swarm::msg::POSE_OK);
  EXPECT_EQ(all[9 * 3].quality(), swarm::msg::POSE_STALE);
  EXPECT_EQ(all.back().quality(), swarm::msg::POSE_STALE);
  EXPECT_NE(source.status(0).message.find("stale: 1 (robot1: repeated values)"), std::string::npos)
      << source.status(0).message;
}

TEST(ViconPoseSourceBind, APortInUseIsARuntimeErrorNamingTheAddress) {
  // The receiver sets SO_REUSEADDR (two receivers may share a port); a socket bound without it
  // holds the port exclusively, so binding it must fail.
  auto config = three_robots();
  asio::io_context io;
  asio::ip::udp::socket plain(io, asio::ip::udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  config.port = plain.local_endpoint().port();
  try {
    ViconPoseSource source(config, {});
    FAIL() << "bound a port already in use";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot bind Vicon UDP 127.0.0.1:"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace swarm::localization
