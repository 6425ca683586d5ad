#pragma once
// A Shield-Bot in software: the firmware's own RobotBehaviour (robot_behaviour.hpp) driving the
// project's robot model (UnicycleRobot, the body the sim gateway's robots have too) by wheel
// speeds. The device emulator's robots: feed it command payloads (e.g. from RobotRadioEmulator),
// step it with a millisecond clock, read its true pose. Its deadman is the firmware's deadman,
// line for line.
#include <cstdint>

#include "swarm/devices/robot_behaviour.hpp"
#include "swarm/devices/unicycle_robot.hpp"

namespace swarm::devices {

class SimulatedShieldBot {
 public:
  explicit SimulatedShieldBot(drive::Pose2<double> start,
                              BehaviourConfig config = shieldbot_behaviour_config())
      : behaviour_(config), body_(start), track_mm_(config.track_width_mm) {}

  /// A received payload; true if the robot wants to reply with status_message().
  bool on_payload(const std::uint8_t* data, std::size_t size, std::uint32_t now_ms) {
    advance(now_ms);
    return behaviour_.on_payload(data, size, now_ms);
  }
  bool on_message(const codecs::robot::Message& m, std::uint32_t now_ms) {
    std::uint8_t buf[codecs::robot::kMaxMessageBytes];
    const std::size_t n = codecs::robot::encode_message(m, buf, sizeof(buf));
    return on_payload(buf, n, now_ms);
  }
  /// Moves the true pose to now_ms with the wheel speeds in force, in steps of at most 10 ms
  /// (the firmware's loop period), running the behaviour's tick at each step.
  void advance(std::uint32_t now_ms) {
    if (!started_) {
      started_ = true;
      now_ms_ = now_ms;
      return;
    }
    while (static_cast<std::int32_t>(now_ms - now_ms_) > 0) {
      const std::uint32_t step = (now_ms - now_ms_) > 10 ? 10 : now_ms - now_ms_;
      const auto& w = behaviour_.wheels();
      const drive::WheelSpeeds<double> wd{w.left_mm_s, w.right_mm_s};
      body_.drive_wheels(wd, track_mm_, step / 1000.0);
      now_ms_ += step;
      behaviour_.tick(now_ms_);
    }
  }
  const drive::Pose2<double>& pose() const { return body_.pose(); }
  /// Length of the path driven since the start, mm.
  double odometer_mm() const { return body_.odometer_mm(); }
  RobotBehaviour& behaviour() { return behaviour_; }
  const RobotBehaviour& behaviour() const { return behaviour_; }

 private:
  RobotBehaviour behaviour_;
  UnicycleRobot body_;
  double track_mm_;
  std::uint32_t now_ms_ = 0;
  bool started_ = false;
};

}  // namespace swarm::devices
