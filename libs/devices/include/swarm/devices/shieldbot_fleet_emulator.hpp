#pragma once
// Shield-Bots behind an emulated XBee, for tests and labs without hardware: a RobotRadioEmulator
// on a pseudo-terminal (the gateway opens device_path()) and one SimulatedShieldBot per robot
// (the firmware's own behaviour, deadman included) that moves when commanded. Robot replies
// (statuses) go back to the host as 0x90 packets. The bots advance every 10 ms on the io thread;
// poses() is thread-safe, for a Vicon emulator or a test that plays localization.
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <vector>

#include "swarm/devices/simulated_shieldbot.hpp"
#include "swarm/devices/xbee_emulators.hpp"

namespace swarm::devices {

struct EmulatedShieldBot {
  int robot_id = 0;
  std::uint64_t address64 = 0;
  drive::Pose2<double> start{0, 0, 0};
};

struct FleetSnapshot {
  int robot_id = 0;
  drive::Pose2<double> pose{0, 0, 0};
  codecs::robot::RobotMode mode = codecs::robot::RobotMode::kIdle;
  double left_mm_s = 0, right_mm_s = 0;
  std::uint32_t commands = 0;      // commands the robot received (any type)
  double max_wheel_commanded = 0;  // largest |wheel speed| of any set-wheels received
  std::uint32_t stops = 0;         // stop commands received
  std::optional<codecs::robot::MessageType> last_command;  // none before the first
};

class ShieldBotFleetEmulator {
 public:
  ShieldBotFleetEmulator(boost::asio::io_context& io, codecs::ApiMode mode,
                         std::vector<EmulatedShieldBot> robots, LogFn log = {});
  ~ShieldBotFleetEmulator();
  const std::string& device_path() const { return radio_.device_path(); }

  /// Thread-safe.
  std::vector<FleetSnapshot> snapshot() const;
  /// Io thread only (boost::asio::post it): the next n transmissions to the robot fail.
  void fail_next(int robot_id, int n);
  /// Io thread only: raw bytes onto the host's line (garbage, broken frames).
  void send_raw(const codecs::Bytes& bytes) { radio_.port().send_raw(bytes); }
  void stop();
  const RobotRadioEmulator::Stats& radio_stats() const { return radio_.stats(); }

 private:
  struct Bot {
    EmulatedShieldBot spec;
    SimulatedShieldBot model;
    std::uint32_t commands = 0;
    double max_wheel = 0;
    std::uint32_t stops = 0;
    std::optional<codecs::robot::MessageType> last_command;
  };
  void on_command(std::uint64_t robot64, const codecs::robot::Message& m);
  void schedule();
  std::uint32_t now_ms() const;

  RobotRadioEmulator radio_;
  boost::asio::steady_timer timer_;
  std::map<std::uint64_t, Bot> bots_;  // by address; guarded by mutex_
  mutable std::mutex mutex_;
  std::chrono::steady_clock::time_point epoch_ = std::chrono::steady_clock::now();
  bool stopped_ = false;
};

}  // namespace swarm::devices
