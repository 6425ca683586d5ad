#pragma once
// The xbee backend: real Shield-Bots over the XBee robot link (docs/devices.md).
//  - XbeeFleet: the logic, without a port (tests drive it with a FramePort and a clock). Each robot
//    follows its path with swarm::devices::control_step on the poses the gateway receives from
//    localization (speed and turn-rate limits in ControllerLimits); the wheel speeds go out at
//    control_rate_hz through swarm::devices::RobotCommander (0x10, delivery checked by 0x8B,
//    retries, give-up -> the robot is faulty and reported as ROBOT_FAULT). Idle robots get a
//    heartbeat (carrying the robot's deadman time) every heartbeat_period_s; the robot stops on
//    its own when commands stop for deadman_ms (firmware, robot_behaviour.hpp). A robot whose pose
//    is older than pose_timeout_s is stopped until poses come back (the gateway's PoseStaleGuard
//    also stops every robot). A path with a point outside the arena is refused: the robot stops.
//  - XbeeBackend: XbeeFleet on an XbeeSerialLink; the port's io_context is polled in step(), so
//    everything runs on the gateway's loop thread.
#include <boost/asio/io_context.hpp>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "swarm/devices/robot_commander.hpp"
#include "swarm/devices/waypoint_controller.hpp"
#include "swarm/devices/xbee_serial.hpp"
#include "swarm/field/field.hpp"
#include "swarm/gateway/backend.hpp"

namespace swarm::gateway {

struct XbeeBackendConfig {
  devices::SerialConfig serial;
  devices::RobotLinkConfig link;     ///< the robots on the XBee link (the rest are simulated)
  devices::ControllerLimits limits;  ///< goal_tolerance_mm defaults to 10 here
  double control_rate_hz = 5.0;      ///< wheel commands per second per moving robot
  double heartbeat_period_s = 0.25;  ///< heartbeats of robots at rest
  double pose_timeout_s = 0.5;       ///< older poses do not steer: the robot is stopped
};

struct XbeeRobotStart {
  std::uint32_t id = 0;
  Pose2d pose;  ///< reported until the first pose from localization
};

class XbeeFleet {
 public:
  /// Throws InputError for bad limits or a link robot not among `robots`.
  XbeeFleet(const XbeeBackendConfig& config, const std::vector<XbeeRobotStart>& robots,
            field::Bounds arena, devices::FramePort& port, devices::LogFn log = {});

  std::vector<std::uint32_t> robot_ids() const;
  void drive(std::uint32_t id, const std::vector<Eigen::Vector2d>& path, std::int64_t now_ns);
  void cancel(std::uint32_t id, std::int64_t now_ns);
  void set_halted(bool halted, std::int64_t now_ns);
  void on_pose(std::uint32_t id, const Pose2d& pose, std::int64_t now_ns);
  void on_frame(const codecs::Bytes& frame_data, std::int64_t now_ns);
  /// One control cycle: timeouts, wheel commands, heartbeats.
  void step(std::int64_t now_ns);
  RobotReport report(std::uint32_t id) const;

  const devices::RobotCommander& commander() const { return commander_; }
  std::uint64_t refused_paths() const { return refused_paths_; }

 private:
  struct Robot {
    Pose2d pose;
    bool has_pose = false;
    std::int64_t pose_ns = 0;
    std::vector<Eigen::Vector2d> path;
    std::size_t waypoint = 0;
    bool has_path = false;
    bool stopped_for_pose = false;
    double odometer_mm = 0;
    std::int64_t last_command_ns = 0;
    std::string fault;
  };
  void command(std::uint32_t id, Robot& r, std::int64_t now_ns);

  XbeeBackendConfig config_;
  field::Bounds arena_;
  devices::RobotCommander commander_;
  devices::LogFn log_;
  std::map<std::uint32_t, Robot> robots_;
  bool halted_ = false;
  std::uint64_t refused_paths_ = 0;
  std::int64_t now_ns_ = 0;
};

class XbeeBackend final : public RobotBackend {
 public:
  /// Opens the serial port (std::runtime_error naming the device when it cannot).
  XbeeBackend(const XbeeBackendConfig& config, const std::vector<XbeeRobotStart>& robots,
              field::Bounds arena, devices::LogFn log);
  ~XbeeBackend() override;

  std::string name() const override { return "xbee"; }
  std::vector<std::uint32_t> robot_ids() const override { return fleet_->robot_ids(); }
  void drive(std::uint32_t id, const std::vector<Eigen::Vector2d>& path) override;
  void cancel(std::uint32_t id) override;
  void set_halted(bool halted) override;
  void step(std::int64_t now_ns, double dt_s) override;
  RobotReport report(std::uint32_t id) const override { return fleet_->report(id); }
  void on_pose(std::uint32_t id, const Pose2d& pose, std::int64_t wall_ns) override;

  const XbeeFleet& fleet() const { return *fleet_; }
  std::uint64_t rejected_input() const override {
    return std::uint64_t{line_stats().garbage_bytes} + line_stats().rejected();
  }
  /// Frames and garbage on the serial line (garbage is counted and dropped).
  const codecs::xbee::ParserStats& line_stats() const { return link_->stats(); }
  /// One line: line and delivery counters, for the log.
  std::string summary() const;

 private:
  std::string config_device() const;
  devices::LogFn log_;
  boost::asio::io_context io_;
  std::unique_ptr<devices::XbeeSerialLink> link_;
  std::unique_ptr<XbeeFleet> fleet_;
  std::int64_t now_ns_ = 0;
};

}  // namespace swarm::gateway
