#pragma once
// The command protocol between the gateway and each Shield-Bot, carried as the payload of XBee
// 0x10 transmit requests (host -> robot) and arriving as 0x90 receive packets (robot -> host).
// Documented in docs/devices.md ("Robot command protocol").
//
// Shared, as one header, by the gateway (g++) and the robot firmware (avr-g++ 5.4, -std=gnu++11):
// no STL, no exceptions, no heap, fixed-size buffers. One test suite covers both sides.
//
// Message layout, little-endian, fixed size per type:
//   0 version (kProtocolVersion) | 1 type | 2 sequence number | 3.. body | last: CRC-8 of all
//   before
// Units: mm, mm/s, milliradians, ms.
#include <stddef.h>
#include <stdint.h>

namespace swarm {
namespace codecs {
namespace robot {

const uint8_t kProtocolVersion = 1;
const uint8_t kHeaderBytes = 3;  // version, type, sequence
const uint8_t kCrcBytes = 1;
const uint8_t kMaxMessageBytes = 24;  // largest message; well under the XBee ZB payload limit

enum class MessageType : uint8_t {
  kSetWheels = 0x01,  // host -> robot: wheel speeds until the next command or the deadman
  kGoTo = 0x02,       // host -> robot: drive to a waypoint from the pose given (dead-reckoned)
  kStop = 0x03,       // host -> robot: wheels to zero now
  kHeartbeat = 0x04,  // host -> robot: keeps the deadman fed, sets its timeout; asks for a status
  kStatus = 0x81,     // robot -> host: reply to a heartbeat, or unsolicited when the deadman trips
};

/// Robot motion state reported in a status message.
enum class RobotMode : uint8_t {
  kIdle = 0,            // stopped after a stop command or at power-up
  kWheels = 1,          // following a set-wheels command
  kGoTo = 2,            // driving to a waypoint
  kArrived = 3,         // reached the go-to waypoint, stopped
  kDeadmanStopped = 4,  // no command within the deadman timeout: stopped on its own
};

enum class DecodeStatus : uint8_t {
  kOk = 0,
  kTruncated,    // fewer bytes than the header or than the type's fixed size
  kOversized,    // more bytes than the type's fixed size
  kBadVersion,   // first byte is not kProtocolVersion
  kUnknownType,  // type byte not a MessageType
  kBadChecksum,  // CRC-8 mismatch
  kBadValue,     // a field outside its documented range
};

inline const char* decode_status_name(DecodeStatus s) {
  switch (s) {
    case DecodeStatus::kOk:
      return "ok";
    case DecodeStatus::kTruncated:
      return "truncated";
    case DecodeStatus::kOversized:
      return "oversized";
    case DecodeStatus::kBadVersion:
      return "bad version";
    case DecodeStatus::kUnknownType:
      return "unknown type";
    case DecodeStatus::kBadChecksum:
      return "bad checksum";
    case DecodeStatus::kBadValue:
      return "bad value";
  }
  return "unknown";
}

// Documented field ranges; the decoder rejects anything outside them (kBadValue), so a corrupted
// but checksum-valid message can never ask for more than the robot can do.
const int16_t kMaxWheelSpeedMmS = 1000;
const uint16_t kMinDeadmanMs = 50;
const uint16_t kMaxDeadmanMs = 10000;
const int16_t kMaxHeadingMrad = 3142;  // |heading| <= pi

struct SetWheels {
  int16_t left_mm_s;
  int16_t right_mm_s;
};

struct GoTo {
  int16_t target_x_mm;
  int16_t target_y_mm;
  int16_t pose_x_mm;  // the robot's pose when the command was sent (from the mocap)
  int16_t pose_y_mm;
  int16_t pose_heading_mrad;
  uint16_t max_speed_mm_s;  // 1..kMaxWheelSpeedMmS
  uint16_t tolerance_mm;    // arrival radius, >= 1
};

struct Heartbeat {
  uint16_t deadman_ms;  // kMinDeadmanMs..kMaxDeadmanMs
};

struct Status {
  uint8_t echo_sequence;  // sequence number of the last command the robot accepted
  RobotMode mode;
  int16_t left_mm_s;  // wheel speeds being driven now
  int16_t right_mm_s;
  uint16_t commands_received;  // accepted commands since power-up (wraps)
  uint16_t bad_received;       // rejected payloads since power-up (wraps)
};

/// One message; only the member named by `type` is meaningful.
struct Message {
  MessageType type;
  uint8_t sequence;
  SetWheels wheels;
  GoTo go_to;
  Heartbeat heartbeat;
  Status status;
};

/// CRC-8, polynomial 0x07 (ATM HEC style), initial value 0. The XBee link has its own checksum;
/// this one catches corruption between radio and code (and payloads sent by other programs).
inline uint8_t crc8(const uint8_t* data, size_t size) {
  uint8_t crc = 0;
  for (size_t i = 0; i < size; ++i) {
    crc = static_cast<uint8_t>(crc ^ data[i]);
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x80) ? static_cast<uint8_t>((crc << 1) ^ 0x07) : static_cast<uint8_t>(crc << 1);
    }
  }
  return crc;
}

/// Body size of a type, or -1 for an unknown type byte.
inline int body_bytes(uint8_t type) {
  switch (type) {
    case 0x01:
      return 4;
    case 0x02:
      return 14;
    case 0x03:
      return 0;
    case 0x04:
      return 2;
    case 0x81:
      return 10;
    default:
      return -1;
  }
}

/// Whole encoded size of a type, or 0 for an unknown type.
inline size_t message_bytes(MessageType type) {
  const int body = body_bytes(static_cast<uint8_t>(type));
  return body < 0 ? 0 : static_cast<size_t>(kHeaderBytes + body + kCrcBytes);
}

namespace detail {
inline void put16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v & 0xFF);
  p[1] = static_cast<uint8_t>(v >> 8);
}
inline void put16s(uint8_t* p, int16_t v) { put16(p, static_cast<uint16_t>(v)); }
inline uint16_t get16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
inline int16_t get16s(const uint8_t* p) { return static_cast<int16_t>(get16(p)); }
inline bool in_range(int16_t v, int16_t limit) { return v >= -limit && v <= limit; }
}  // namespace detail

/// True when every field of `m` is within its documented range.
inline bool message_valid(const Message& m) {
  switch (m.type) {
    case MessageType::kSetWheels:
      return detail::in_range(m.wheels.left_mm_s, kMaxWheelSpeedMmS) &&
             detail::in_range(m.wheels.right_mm_s, kMaxWheelSpeedMmS);
    case MessageType::kGoTo:
      return detail::in_range(m.go_to.pose_heading_mrad, kMaxHeadingMrad) &&
             m.go_to.max_speed_mm_s >= 1 &&
             m.go_to.max_speed_mm_s <= static_cast<uint16_t>(kMaxWheelSpeedMmS) &&
             m.go_to.tolerance_mm >= 1;
    case MessageType::kStop:
      return true;
    case MessageType::kHeartbeat:
      return m.heartbeat.deadman_ms >= kMinDeadmanMs && m.heartbeat.deadman_ms <= kMaxDeadmanMs;
    case MessageType::kStatus:
      return static_cast<uint8_t>(m.status.mode) <=
                 static_cast<uint8_t>(RobotMode::kDeadmanStopped) &&
             detail::in_range(m.status.left_mm_s, kMaxWheelSpeedMmS) &&
             detail::in_range(m.status.right_mm_s, kMaxWheelSpeedMmS);
  }
  return false;
}

/// Encodes `m` into out; returns its length, or 0 if the type is unknown, a field is out of
/// range or `capacity` is too small (kMaxMessageBytes is always enough).
inline size_t encode_message(const Message& m, uint8_t* out, size_t capacity) {
  const size_t total = message_bytes(m.type);
  if (total == 0 || total > capacity || !message_valid(m)) return 0;
  out[0] = kProtocolVersion;
  out[1] = static_cast<uint8_t>(m.type);
  out[2] = m.sequence;
  uint8_t* b = out + kHeaderBytes;
  switch (m.type) {
    case MessageType::kSetWheels:
      detail::put16s(b, m.wheels.left_mm_s);
      detail::put16s(b + 2, m.wheels.right_mm_s);
      break;
    case MessageType::kGoTo:
      detail::put16s(b, m.go_to.target_x_mm);
      detail::put16s(b + 2, m.go_to.target_y_mm);
      detail::put16s(b + 4, m.go_to.pose_x_mm);
      detail::put16s(b + 6, m.go_to.pose_y_mm);
      detail::put16s(b + 8, m.go_to.pose_heading_mrad);
      detail::put16(b + 10, m.go_to.max_speed_mm_s);
      detail::put16(b + 12, m.go_to.tolerance_mm);
      break;
    case MessageType::kStop:
      break;
    case MessageType::kHeartbeat:
      detail::put16(b, m.heartbeat.deadman_ms);
      break;
    case MessageType::kStatus:
      b[0] = m.status.echo_sequence;
      b[1] = static_cast<uint8_t>(m.status.mode);
      detail::put16s(b + 2, m.status.left_mm_s);
      detail::put16s(b + 4, m.status.right_mm_s);
      detail::put16(b + 6, m.status.commands_received);
      detail::put16(b + 8, m.status.bad_received);
      break;
  }
  out[total - 1] = crc8(out, total - 1);
  return total;
}

/// A message with every field zeroed, of the given type.
inline Message make_message(MessageType type, uint8_t sequence) {
  Message m;
  m.type = type;
  m.sequence = sequence;
  m.wheels.left_mm_s = 0;
  m.wheels.right_mm_s = 0;
  m.go_to.target_x_mm = 0;
  m.go_to.target_y_mm = 0;
  m.go_to.pose_x_mm = 0;
  m.go_to.pose_y_mm = 0;
  m.go_to.pose_heading_mrad = 0;
  m.go_to.max_speed_mm_s = 1;
  m.go_to.tolerance_mm = 1;
  m.heartbeat.deadman_ms = kMinDeadmanMs;
  m.status.echo_sequence = 0;
  m.status.mode = RobotMode::kIdle;
  m.status.left_mm_s = 0;
  m.status.right_mm_s = 0;
  m.status.commands_received = 0;
  m.status.bad_received = 0;
  return m;
}

/// Decodes one payload. On anything but kOk, *out is left as make_message(kStop, 0) would make it
/// except for its type, so a caller that ignores the status still cannot act on garbage.
inline DecodeStatus decode_message(const uint8_t* in, size_t size, Message* out) {
  *out = make_message(MessageType::kStop, 0);
  if (size < static_cast<size_t>(kHeaderBytes + kCrcBytes)) return DecodeStatus::kTruncated;
  if (in[0] != kProtocolVersion) return DecodeStatus::kBadVersion;
  const int body = body_bytes(in[1]);
  if (body < 0) return DecodeStatus::kUnknownType;
  const size_t total = static_cast<size_t>(kHeaderBytes + body + kCrcBytes);
  if (size < total) return DecodeStatus::kTruncated;
  if (size > total) return DecodeStatus::kOversized;
  if (crc8(in, total - 1) != in[total - 1]) return DecodeStatus::kBadChecksum;
  Message m = make_message(static_cast<MessageType>(in[1]), in[2]);
  const uint8_t* b = in + kHeaderBytes;
  switch (m.type) {
    case MessageType::kSetWheels:
      m.wheels.left_mm_s = detail::get16s(b);
      m.wheels.right_mm_s = detail::get16s(b + 2);
      break;
    case MessageType::kGoTo:
      m.go_to.target_x_mm = detail::get16s(b);
      m.go_to.target_y_mm = detail::get16s(b + 2);
      m.go_to.pose_x_mm = detail::get16s(b + 4);
      m.go_to.pose_y_mm = detail::get16s(b + 6);
      m.go_to.pose_heading_mrad = detail::get16s(b + 8);
      m.go_to.max_speed_mm_s = detail::get16(b + 10);
      m.go_to.tolerance_mm = detail::get16(b + 12);
      break;
    case MessageType::kStop:
      break;
    case MessageType::kHeartbeat:
      m.heartbeat.deadman_ms = detail::get16(b);
      break;
    case MessageType::kStatus:
      m.status.echo_sequence = b[0];
      m.status.mode = static_cast<RobotMode>(b[1]);
      m.status.left_mm_s = detail::get16s(b + 2);
      m.status.right_mm_s = detail::get16s(b + 4);
      m.status.commands_received = detail::get16(b + 6);
      m.status.bad_received = detail::get16(b + 8);
      break;
  }
  if (!message_valid(m)) return DecodeStatus::kBadValue;
  *out = m;
  return DecodeStatus::kOk;
}

/// True for the messages a robot accepts (host -> robot); a robot ignores a kStatus payload.
inline bool is_command(MessageType t) {
  return t == MessageType::kSetWheels || t == MessageType::kGoTo || t == MessageType::kStop ||
         t == MessageType::kHeartbeat;
}

}  // namespace robot
}  // namespace codecs
}  // namespace swarm
