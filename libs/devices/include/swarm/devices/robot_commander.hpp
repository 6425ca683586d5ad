#pragma once
// The gateway's side of the robot command protocol (robot_protocol.hpp), without a port: commands
// go out as 0x10 transmit requests through a FramePort; 0x8B transmit status and 0x90 robot replies
// come in through on_frame(). Time is injected (ns), so retries and give-ups are tested without
// sleeping.
//
// Delivery: per robot one command in flight. A failed 0x8B (delivery status != 0) or no 0x8B
// within status_timeout_s is a failed attempt: the same bytes (same sequence number, so the robot
// does not apply it twice) are sent again with a new frame id, up to max_attempts in all. Then the
// robot is marked faulty, its queue dropped and on_fault called; faulty robots get no motion
// commands (stop is still tried) until clear_fault().
// Queue: while a command is in flight, one more waits; a newer command replaces the waiting one
// unless the waiting one matters more (stop > motion > heartbeat): stale motion never piles up.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "swarm/codecs/robot_protocol.hpp"
#include "swarm/devices/frame_port.hpp"
#include "swarm/devices/log.hpp"

namespace swarm {
class ConfigNode;
}

namespace swarm::devices {

struct RobotAddress {
  int robot_id = 0;
  std::uint64_t address64 = 0;
};

struct RobotLinkConfig {
  std::vector<RobotAddress> robots;
  int max_attempts = 3;
  double status_timeout_s = 0.5;
  std::uint16_t deadman_ms = 500;  // sent in heartbeats
};

/// {"robots": [{"id": 1, "address": "0013A20040AD1001"}], "max_attempts": 3,
///  "status_timeout_s": 0.5, "deadman_ms": 500}; throws InputError.
RobotLinkConfig parse_robot_link_config(const ConfigNode& node);

enum class SendResult { kQueued, kUnknownRobot, kRobotFaulty, kInvalidCommand };
const char* send_result_name(SendResult r);

struct RobotLinkState {
  bool faulty = false;
  bool in_flight = false;
  bool queued = false;
  std::uint64_t sent = 0;       // transmissions, retries included
  std::uint64_t delivered = 0;  // commands confirmed by 0x8B
  std::uint64_t retries = 0;
  std::uint64_t gave_up = 0;
  std::optional<codecs::robot::Status> last_status;
  long long last_status_ns = 0;
};

class RobotCommander {
 public:
  using FaultHandler = std::function<void(int robot_id, const std::string& reason)>;
  using StatusHandler =
      std::function<void(int robot_id, const codecs::robot::Status&, long long now_ns)>;
  using DeliveredHandler =
      std::function<void(int robot_id, codecs::robot::MessageType, std::uint8_t sequence)>;

  /// Throws InputError for an invalid configuration (duplicate ids or addresses, max_attempts < 1).
  RobotCommander(RobotLinkConfig config, FramePort& out, LogFn log = {});

  SendResult set_wheels(int robot_id, double left_mm_s, double right_mm_s, long long now_ns);
  /// Go to target from the pose given (the robot dead-reckons until the next command).
  SendResult go_to(int robot_id, double target_x_mm, double target_y_mm, double pose_x_mm,
                   double pose_y_mm, double heading_rad, double max_speed_mm_s, double tolerance_mm,
                   long long now_ns);
  SendResult stop(int robot_id, long long now_ns);
  SendResult heartbeat(int robot_id, long long now_ns);
  /// stop() to every robot, faulty ones included.
  void stop_all(long long now_ns);
  /// Any message; its sequence number is assigned here.
  SendResult send(int robot_id, codecs::robot::Message message, long long now_ns);

  void on_frame(const codecs::Bytes& frame_data, long long now_ns);
  /// Applies the 0x8B timeout; call every few ms.
  void poll(long long now_ns);
  void clear_fault(int robot_id);

  RobotLinkState state(int robot_id) const;
  std::vector<int> robot_ids() const;
  void set_on_fault(FaultHandler h) { on_fault_ = std::move(h); }
  void set_on_status(StatusHandler h) { on_status_ = std::move(h); }
  void set_on_delivered(DeliveredHandler h) { on_delivered_ = std::move(h); }
  std::uint64_t unmatched_status_frames() const { return unmatched_; }
  std::uint64_t unknown_senders() const { return unknown_senders_; }

 private:
  struct Pending {
    codecs::Bytes payload;
    codecs::robot::MessageType type;
    std::uint8_t sequence;
  };
  struct Robot {
    RobotAddress address;
    std::uint8_t next_sequence = 0;
    std::optional<Pending> in_flight;
    std::optional<Pending> waiting;
    int attempts = 0;
    std::uint8_t frame_id = 0;
    long long sent_ns = 0;
    RobotLinkState state;
  };

  void transmit(Robot& r, long long now_ns);
  void attempt_failed(Robot& r, const std::string& why, long long now_ns);
  void next(Robot& r, long long now_ns);
  std::uint8_t allocate_frame_id();
  Robot* find(int robot_id);
  const Robot* find(int robot_id) const;

  RobotLinkConfig config_;
  FramePort& out_;
  LogFn log_;
  std::map<int, Robot> robots_;
  std::map<std::uint64_t, int> by_address_;
  std::map<std::uint8_t, int> frame_owner_;
  std::uint8_t last_frame_id_ = 0;
  FaultHandler on_fault_;
  StatusHandler on_status_;
  DeliveredHandler on_delivered_;
  std::uint64_t unmatched_ = 0;
  std::uint64_t unknown_senders_ = 0;
};

}  // namespace swarm::devices
