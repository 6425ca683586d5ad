#include "swarm/codecs/robot_protocol.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace swarm::codecs::robot {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes encode(const Message& m) {
  std::uint8_t buf[kMaxMessageBytes];
  const std::size_t n = encode_message(m, buf, sizeof(buf));
  return Bytes(buf, buf + n);
}

std::vector<Message> samples() {
  std::vector<Message> out;
  Message w = make_message(MessageType::kSetWheels, 7);
  w.wheels = {-120, 250};
  out.push_back(w);
  Message g = make_message(MessageType::kGoTo, 8);
  g.go_to = {2500, -300, 1000, 2000, -1571, 150, 30};
  out.push_back(g);
  out.push_back(make_message(MessageType::kStop, 9));
  Message h = make_message(MessageType::kHeartbeat, 10);
  h.heartbeat.deadman_ms = 500;
  out.push_back(h);
  Message s = make_message(MessageType::kStatus, 11);
  s.status = {10, RobotMode::kDeadmanStopped, 0, -5, 65535, 3};
  out.push_back(s);
  return out;
}

TEST(RobotProtocol, Crc8KnownValue) {
  // CRC-8 (poly 0x07, init 0) of "123456789" is 0xF4.
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc8(check, sizeof(check)), 0xF4);
}

TEST(RobotProtocol, SetWheelsLayoutByteForByte) {
  Message w = make_message(MessageType::kSetWheels, 0x2A);
  w.wheels = {-120, 250};  // -120 = 0xFF88, 250 = 0x00FA
  const Bytes b = encode(w);
  ASSERT_EQ(b.size(), 8u);
  const Bytes head = {0x01, 0x01, 0x2A, 0x88, 0xFF, 0xFA, 0x00};
  EXPECT_EQ(Bytes(b.begin(), b.end() - 1), head);
  EXPECT_EQ(b.back(), crc8(head.data(), head.size()));
}

TEST(RobotProtocol, SizesAreFixedPerType) {
  EXPECT_EQ(message_bytes(MessageType::kSetWheels), 8u);
  EXPECT_EQ(message_bytes(MessageType::kGoTo), 18u);
  EXPECT_EQ(message_bytes(MessageType::kStop), 4u);
  EXPECT_EQ(message_bytes(MessageType::kHeartbeat), 6u);
  EXPECT_EQ(message_bytes(MessageType::kStatus), 14u);
  for (const auto& m : samples()) EXPECT_LE(message_bytes(m.type), kMaxMessageBytes);
}

TEST(RobotProtocol, RoundTripsEveryType) {
  for (const auto& m : samples()) {
    const Bytes b = encode(m);
    ASSERT_EQ(b.size(), message_bytes(m.type));
    Message d;
    ASSERT_EQ(decode_message(b.data(), b.size(), &d), DecodeStatus::kOk);
    EXPECT_EQ(encode(d), b);
    EXPECT_EQ(d.type, m.type);
    EXPECT_EQ(d.sequence, m.sequence);
  }
}

TEST(RobotProtocol, RejectsTruncatedOversizedAndBadChecksum) {
  for (const auto& m : samples()) {
    const Bytes b = encode(m);
    Message d;
    for (std::size_t n = 0; n < b.size(); ++n) {
      EXPECT_EQ(decode_message(b.data(), n, &d), DecodeStatus::kTruncated) << n;
      EXPECT_EQ(d.type, MessageType::kStop);  // a failed decode never leaves a motion command
    }
    Bytes longer = b;
    longer.push_back(0);
    EXPECT_EQ(decode_message(longer.data(), longer.size(), &d), DecodeStatus::kOversized);
    for (std::size_t i = 2; i < b.size(); ++i) {  // every single-bit flip past the type byte
      Bytes flipped = b;
      flipped[i] ^= 0x10;
      EXPECT_EQ(decode_message(flipped.data(), flipped.size(), &d), DecodeStatus::kBadChecksum);
    }
  }
}

TEST(RobotProtocol, RejectsVersionTypeAndRange) {
  Bytes b = encode(samples()[0]);
  Message d;
  Bytes v = b;
  v[0] = 2;
  EXPECT_EQ(decode_message(v.data(), v.size(), &d), DecodeStatus::kBadVersion);
  Bytes t = b;
  t[1] = 0x55;
  EXPECT_EQ(decode_message(t.data(), t.size(), &d), DecodeStatus::kUnknownType);
  // A checksum-valid set-wheels command beyond the limit is refused.
  Bytes fast = {kProtocolVersion, 0x01, 1, 0xE9, 0x03, 0x00, 0x00};  // left = 1001 mm/s
  fast.push_back(crc8(fast.data(), fast.size()));
  EXPECT_EQ(decode_message(fast.data(), fast.size(), &d), DecodeStatus::kBadValue);
  EXPECT_EQ(d.type, MessageType::kStop);
  Bytes hb = {kProtocolVersion, 0x04, 1, 10, 0};  // deadman 10 ms < minimum
  hb.push_back(crc8(hb.data(), hb.size()));
  EXPECT_EQ(decode_message(hb.data(), hb.size(), &d), DecodeStatus::kBadValue);
}

TEST(RobotProtocol, EncoderRefusesOutOfRangeAndSmallBuffer) {
  Message w = make_message(MessageType::kSetWheels, 1);
  w.wheels.left_mm_s = 2000;
  std::uint8_t buf[kMaxMessageBytes];
  EXPECT_EQ(encode_message(w, buf, sizeof(buf)), 0u);
  Message g = samples()[1];
  EXPECT_EQ(encode_message(g, buf, 10), 0u);
  g.go_to.max_speed_mm_s = 0;
  EXPECT_EQ(encode_message(g, buf, sizeof(buf)), 0u);
}

TEST(RobotProtocol, OnlyHostMessagesAreCommands) {
  EXPECT_TRUE(is_command(MessageType::kStop));
  EXPECT_TRUE(is_command(MessageType::kGoTo));
  EXPECT_FALSE(is_command(MessageType::kStatus));
}

}  // namespace
}  // namespace swarm::codecs::robot
