#include "swarm/devices/robot_commander.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fake_port.hpp"
#include "swarm/core/config.hpp"
#include "swarm/core/error.hpp"

namespace swarm::devices {
namespace {
using testing::frame_data;
using testing::RecordingPort;
namespace robot = codecs::robot;

constexpr long long kMs = 1'000'000;
constexpr std::uint64_t kA1 = 0x0013A20040AD1001ull, kA2 = 0x0013A20040AD1002ull;

RobotLinkConfig two() {
  RobotLinkConfig c;
  c.robots = {{1, kA1}, {2, kA2}};
  c.max_attempts = 3;
  c.status_timeout_s = 0.1;
  return c;
}

codecs::TransmitRequest last_tx(const RecordingPort& p) {
  return std::get<codecs::TransmitRequest>(p.last());
}

robot::Message payload(const codecs::TransmitRequest& t) {
  robot::Message m;
  EXPECT_EQ(robot::decode_message(t.data.data(), t.data.size(), &m), robot::DecodeStatus::kOk);
  return m;
}

codecs::Bytes status_for(std::uint8_t frame_id, std::uint8_t delivery) {
  codecs::TransmitStatus s;
  s.frame_id = frame_id;
  s.delivery_status = delivery;
  return frame_data(s);
}

TEST(RobotCommander, SendsCommandsAsTransmitRequestsToTheRobotsAddress) {
  RecordingPort port;
  RobotCommander c(two(), port);
  ASSERT_EQ(c.set_wheels(2, 100.4, -50, 0), SendResult::kQueued);
  const auto t = last_tx(port);
  EXPECT_EQ(t.destination64, kA2);
  EXPECT_EQ(t.destination16, 0xFFFE);
  EXPECT_NE(t.frame_id, 0);
  const auto m = payload(t);
  EXPECT_EQ(m.type, robot::MessageType::kSetWheels);
  EXPECT_EQ(m.wheels.left_mm_s, 100);
  EXPECT_EQ(m.wheels.right_mm_s, -50);
  EXPECT_EQ(c.set_wheels(9, 0, 0, 0), SendResult::kUnknownRobot);
  EXPECT_TRUE(c.state(2).in_flight);
}

TEST(RobotCommander, DeliveryConfirmedBy8BThenQueueAdvancesLatestWins) {
  RecordingPort port;
  RobotCommander c(two(), port);
  std::vector<robot::MessageType> delivered;
  c.set_on_delivered([&](int, robot::MessageType t, std::uint8_t) { delivered.push_back(t); });
  c.set_wheels(1, 10, 10, 0);
  const auto first = last_tx(port);
  c.set_wheels(1, 20, 20, kMs);  // waits
  c.set_wheels(1, 30, 30, kMs);  // replaces the waiting one
  c.heartbeat(1, kMs);           // a heartbeat does not replace waiting motion
  EXPECT_EQ(port.sent.size(), 1u);
  c.on_frame(status_for(first.frame_id, 0), 2 * kMs);
  ASSERT_EQ(port.sent.size(), 2u);
  EXPECT_EQ(payload(last_tx(port)).wheels.left_mm_s, 30);
  c.on_frame(status_for(last_tx(port).frame_id, 0), 3 * kMs);
  EXPECT_EQ(delivered.size(), 2u);
  EXPECT_EQ(c.state(1).delivered, 2u);
  EXPECT_FALSE(c.state(1).in_flight);
  c.on_frame(status_for(200, 0), 4 * kMs);  // unknown frame id
  EXPECT_EQ(c.unmatched_status_frames(), 1u);
}

TEST(RobotCommander, RetriesWithSameSequenceThenGivesUpAndMarksFaulty) {
  RecordingPort port;
  RobotCommander c(two(), port);
  std::vector<std::string> faults;
  c.set_on_fault(
      [&](int id, const std::string& why) { faults.push_back(std::to_string(id) + ": " + why); });
  c.go_to(1, 1000, 1000, 0, 0, 0.5, 150, 20, 0);
  const auto a = last_tx(port);
  c.on_frame(status_for(a.frame_id, codecs::kDeliveryNetworkAckFailure), kMs);  // attempt 1 failed
  ASSERT_EQ(port.sent.size(), 2u);
  const auto b = last_tx(port);
  EXPECT_NE(b.frame_id, a.frame_id);
  EXPECT_EQ(b.data, a.data);  // same bytes, same sequence number
  c.poll(kMs + 100 * kMs);    // exactly the timeout: not yet
  EXPECT_EQ(port.sent.size(), 2u);
  c.poll(kMs + 101 * kMs);  // attempt 2 timed out
  ASSERT_EQ(port.sent.size(), 3u);
  c.on_frame(status_for(last_tx(port).frame_id, 0x21), 200 * kMs);  // attempt 3 failed: give up
  EXPECT_EQ(port.sent.size(), 3u);
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_NE(faults[0].find("1: no delivery after 3 attempts"), std::string::npos) << faults[0];
  EXPECT_TRUE(c.state(1).faulty);
  EXPECT_EQ(c.state(1).retries, 2u);
  EXPECT_EQ(c.set_wheels(1, 10, 10, 300 * kMs), SendResult::kRobotFaulty);
  EXPECT_EQ(c.stop(1, 300 * kMs), SendResult::kQueued);  // stop is still tried
  EXPECT_EQ(payload(last_tx(port)).type, robot::MessageType::kStop);
  EXPECT_FALSE(c.state(2).faulty);  // the other robot is untouched
  c.clear_fault(1);
  c.on_frame(status_for(last_tx(port).frame_id, 0), 301 * kMs);
  EXPECT_EQ(c.set_wheels(1, 10, 10, 302 * kMs), SendResult::kQueued);
}

TEST(RobotCommander, StopOverridesWaitingMotionAndStopAllReachesEveryone) {
  RecordingPort port;
  RobotCommander c(two(), port);
  c.set_wheels(1, 10, 10, 0);
  c.stop(1, 0);
  c.set_wheels(1, 50, 50, 0);  // may not replace the waiting stop
  c.on_frame(status_for(last_tx(port).frame_id, 0), kMs);
  EXPECT_EQ(payload(last_tx(port)).type, robot::MessageType::kStop);
  port.sent.clear();
  c.stop_all(2 * kMs);
  ASSERT_EQ(port.sent.size(), 1u);  // robot 1 still has its stop in flight; robot 2 gets one now
  EXPECT_EQ(last_tx(port).destination64, kA2);
  EXPECT_TRUE(c.state(1).queued);
}

TEST(RobotCommander, RobotStatusRepliesAreDecoded) {
  RecordingPort port;
  RobotCommander c(two(), port);
  std::optional<robot::Status> got;
  c.set_on_status([&](int id, const robot::Status& s, long long) {
    EXPECT_EQ(id, 2);
    got = s;
  });
  robot::Message m = robot::make_message(robot::MessageType::kStatus, 4);
  m.status.mode = robot::RobotMode::kDeadmanStopped;
  m.status.commands_received = 12;
  std::uint8_t buf[robot::kMaxMessageBytes];
  codecs::ReceivePacket rx;
  rx.source64 = kA2;
  rx.data.assign(buf, buf + robot::encode_message(m, buf, sizeof(buf)));
  c.on_frame(frame_data(rx), kMs);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->mode, robot::RobotMode::kDeadmanStopped);
  EXPECT_EQ(c.state(2).last_status->commands_received, 12);
  rx.source64 = 0x99;
  c.on_frame(frame_data(rx), kMs);
  EXPECT_EQ(c.unknown_senders(), 1u);
}

TEST(RobotCommander, RejectsInvalidCommandsAndConfigs) {
  RecordingPort port;
  RobotCommander c(two(), port);
  EXPECT_EQ(c.go_to(1, 1e9, 0, 0, 0, 0, 100, 10, 0), SendResult::kInvalidCommand);
  EXPECT_EQ(c.go_to(1, 0, 0, 0, 0, NAN, 100, 10, 0), SendResult::kInvalidCommand);
  EXPECT_TRUE(port.sent.empty());
  auto bad = two();
  bad.robots.push_back({3, kA1});
  EXPECT_THROW(RobotCommander(bad, port), InputError);
  const auto cfg = parse_robot_link_config(ConfigNode::parse(
      R"({"robots": [{"id": 4, "address": "0013A20040AD1004"}], "max_attempts": 5})", "g.json"));
  EXPECT_EQ(cfg.robots[0].address64, 0x0013A20040AD1004ull);
  EXPECT_EQ(cfg.max_attempts, 5);
  EXPECT_THROW(parse_robot_link_config(
                   ConfigNode::parse(R"({"robots": [{"id": 1, "address": "zz"}]})", "g.json")),
               InputError);
}

}  // namespace
}  // namespace swarm::devices
