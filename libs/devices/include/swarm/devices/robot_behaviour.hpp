#pragma once
// What a Shield-Bot does with the commands it receives: the firmware's whole decision logic, kept
// free of hardware so the host runs the very same code as a model of the robot (tests, the robot
// emulator's simulator). The firmware only adds radio bytes in, servo pulses out and millis().
//
// Same subset as robot_protocol.hpp: gnu++11, no STL, no exceptions, no heap.
//
// Rules:
//  - Only payloads that decode cleanly (robot_protocol.hpp) count; anything else is counted in
//    bad_received and changes nothing: garbage never drives the robot and never feeds the deadman.
//  - Every accepted command feeds the deadman. While driving (kWheels, kGoTo), if no command has
//    arrived for deadman_ms the wheels go to zero and the mode becomes kDeadmanStopped.
//  - A command that repeats the previous command's sequence number and type (a retry after a lost
//    acknowledgement) feeds the deadman but is not applied again.
//  - kGoTo dead-reckons from the pose in the command with the wheel speeds it drives, until the
//    next command brings a fresh pose; it stops (kArrived) inside the tolerance.
#include <stddef.h>
#include <stdint.h>

#include "swarm/codecs/robot_protocol.hpp"
#include "swarm/devices/drive_law.hpp"

namespace swarm {
namespace devices {

/// Wrap-safe deadman on a millisecond counter (Arduino millis() wraps after 49.7 days).
class Deadman {
 public:
  explicit Deadman(uint16_t timeout_ms = 500) : timeout_ms_(timeout_ms) {}
  void feed(uint32_t now_ms) {
    last_ms_ = now_ms;
    fed_ = true;
  }
  void set_timeout(uint16_t ms) { timeout_ms_ = ms; }
  uint16_t timeout_ms() const { return timeout_ms_; }
  /// True once timeout_ms have passed since the last feed (never before the first feed).
  bool expired(uint32_t now_ms) const {
    return fed_ && static_cast<uint32_t>(now_ms - last_ms_) >= timeout_ms_;
  }

 private:
  uint16_t timeout_ms_;
  uint32_t last_ms_ = 0;
  bool fed_ = false;
};

struct BehaviourConfig {
  float max_wheel_mm_s;  // the servos' top speed (Parallax continuous rotation: ~150 mm/s)
  float max_turn_rate_rad_s;
  float track_width_mm;  // Shield-Bot: ~105 mm
  float heading_gain_per_s;
  float slow_radius_mm;
  float turn_in_place_rad;
  uint16_t deadman_ms;  // until a heartbeat sets another value
};

inline BehaviourConfig shieldbot_behaviour_config() {
  BehaviourConfig c;
  c.max_wheel_mm_s = 150.0f;
  c.max_turn_rate_rad_s = 2.0f;
  c.track_width_mm = 105.0f;
  c.heading_gain_per_s = 3.0f;
  c.slow_radius_mm = 80.0f;
  c.turn_in_place_rad = 1.0f;
  c.deadman_ms = 500;
  return c;
}

class RobotBehaviour {
 public:
  typedef drive::WheelSpeeds<float> Wheels;
  typedef codecs::robot::Message Message;

  explicit RobotBehaviour(const BehaviourConfig& config)
      : config_(config), deadman_(config.deadman_ms) {
    wheels_.left_mm_s = 0;
    wheels_.right_mm_s = 0;
    estimate_.x_mm = estimate_.y_mm = estimate_.heading_rad = 0;
    target_x_ = target_y_ = 0;
    goto_speed_ = 0;
    goto_tolerance_ = 1;
  }

  /// A payload received by radio. Returns true when the host asked for a status reply
  /// (a heartbeat); the caller then sends status_message().
  bool on_payload(const uint8_t* data, size_t size, uint32_t now_ms) {
    Message m;
    if (codecs::robot::decode_message(data, size, &m) != codecs::robot::DecodeStatus::kOk ||
        !codecs::robot::is_command(m.type)) {
      ++bad_received_;
      return false;
    }
    deadman_.feed(now_ms);
    last_tick_ms_ = now_ms;
    const bool repeat = have_last_ && m.sequence == last_sequence_ && m.type == last_type_;
    have_last_ = true;
    last_sequence_ = m.sequence;
    last_type_ = m.type;
    if (repeat) return m.type == codecs::robot::MessageType::kHeartbeat;
    ++commands_received_;
    switch (m.type) {
      case codecs::robot::MessageType::kSetWheels:
        mode_ = codecs::robot::RobotMode::kWheels;
        wheels_.left_mm_s =
            drive::clamp_abs(static_cast<float>(m.wheels.left_mm_s), config_.max_wheel_mm_s);
        wheels_.right_mm_s =
            drive::clamp_abs(static_cast<float>(m.wheels.right_mm_s), config_.max_wheel_mm_s);
        return false;
      case codecs::robot::MessageType::kGoTo:
        mode_ = codecs::robot::RobotMode::kGoTo;
        estimate_.x_mm = m.go_to.pose_x_mm;
        estimate_.y_mm = m.go_to.pose_y_mm;
        estimate_.heading_rad = static_cast<float>(m.go_to.pose_heading_mrad) / 1000.0f;
        target_x_ = m.go_to.target_x_mm;
        target_y_ = m.go_to.target_y_mm;
        goto_speed_ = static_cast<float>(m.go_to.max_speed_mm_s);
        goto_tolerance_ = static_cast<float>(m.go_to.tolerance_mm);
        steer();
        return false;
      case codecs::robot::MessageType::kStop:
        stop(codecs::robot::RobotMode::kIdle);
        return false;
      case codecs::robot::MessageType::kHeartbeat:
        deadman_.set_timeout(m.heartbeat.deadman_ms);
        return true;
      case codecs::robot::MessageType::kStatus:
        break;
    }
    return false;
  }

  /// Advances the robot's own logic to now_ms (call every few ms). Returns true when the deadman
  /// has just stopped the robot (the firmware then reports it unsolicited).
  bool tick(uint32_t now_ms) {
    const uint32_t elapsed = static_cast<uint32_t>(now_ms - last_tick_ms_);
    last_tick_ms_ = now_ms;
    if (!driving()) return false;
    if (deadman_.expired(now_ms)) {
      stop(codecs::robot::RobotMode::kDeadmanStopped);
      return true;
    }
    if (mode_ == codecs::robot::RobotMode::kGoTo) {
      // Dead reckoning with what the wheels were told; at most 0.2 s per step so a stalled loop
      // does not teleport the estimate.
      const float dt = static_cast<float>(elapsed > 200 ? 200 : elapsed) / 1000.0f;
      estimate_ = drive::integrate_unicycle(
          estimate_, drive::wheels_to_twist(wheels_, config_.track_width_mm), dt);
      steer();
    }
    return false;
  }

  const Wheels& wheels() const { return wheels_; }
  codecs::robot::RobotMode mode() const { return mode_; }
  const Deadman& deadman() const { return deadman_; }
  uint16_t commands_received() const { return commands_received_; }
  uint16_t bad_received() const { return bad_received_; }

  /// The status reply, numbered with the robot's own sequence counter.
  Message status_message() {
    Message m =
        codecs::robot::make_message(codecs::robot::MessageType::kStatus, status_sequence_++);
    m.status.echo_sequence = last_sequence_;
    m.status.mode = mode_;
    m.status.left_mm_s = static_cast<int16_t>(wheels_.left_mm_s);
    m.status.right_mm_s = static_cast<int16_t>(wheels_.right_mm_s);
    m.status.commands_received = commands_received_;
    m.status.bad_received = bad_received_;
    return m;
  }

 private:
  bool driving() const {
    return mode_ == codecs::robot::RobotMode::kWheels || mode_ == codecs::robot::RobotMode::kGoTo;
  }

  void stop(codecs::robot::RobotMode mode) {
    mode_ = mode;
    wheels_.left_mm_s = 0;
    wheels_.right_mm_s = 0;
  }

  drive::DriveLimits<float> limits() const {
    drive::DriveLimits<float> l;
    l.max_speed_mm_s = goto_speed_ < config_.max_wheel_mm_s ? goto_speed_ : config_.max_wheel_mm_s;
    l.max_turn_rate_rad_s = config_.max_turn_rate_rad_s;
    l.max_wheel_mm_s = config_.max_wheel_mm_s;
    l.track_width_mm = config_.track_width_mm;
    l.heading_gain_per_s = config_.heading_gain_per_s;
    l.slow_radius_mm = config_.slow_radius_mm;
    l.turn_in_place_rad = config_.turn_in_place_rad;
    return l;
  }

  void steer() {
    const float dx = target_x_ - estimate_.x_mm;
    const float dy = target_y_ - estimate_.y_mm;
    if (dx * dx + dy * dy <= goto_tolerance_ * goto_tolerance_) {
      stop(codecs::robot::RobotMode::kArrived);
      return;
    }
    const drive::DriveLimits<float> l = limits();
    wheels_ = drive::twist_to_wheels(drive::go_to_point(estimate_, target_x_, target_y_, l), l);
  }

  BehaviourConfig config_;
  Deadman deadman_;
  codecs::robot::RobotMode mode_ = codecs::robot::RobotMode::kIdle;
  Wheels wheels_;
  drive::Pose2<float> estimate_;
  float target_x_, target_y_, goto_speed_, goto_tolerance_;
  uint32_t last_tick_ms_ = 0;
  bool have_last_ = false;
  uint8_t last_sequence_ = 0;
  codecs::robot::MessageType last_type_ = codecs::robot::MessageType::kStop;
  uint8_t status_sequence_ = 0;
  uint16_t commands_received_ = 0;
  uint16_t bad_received_ = 0;
};

}  // namespace devices
}  // namespace swarm
