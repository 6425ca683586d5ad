#include "swarm/device_emulator/emulator.hpp"

#include <spdlog/spdlog.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <optional>

#include "swarm/core/error.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/devices/shieldbot_fleet_emulator.hpp"
#include "swarm/devices/spdlog_sink.hpp"
#include "swarm/devices/vicon_emulator.hpp"
#include "swarm/devices/xbee_emulators.hpp"

namespace swarm::device_emulator {
namespace {

namespace asio = boost::asio;
namespace fs = std::filesystem;

/// The pty's slave, at the path the services open. Only a stale symlink is ever replaced.
class DeviceLink {
 public:
  DeviceLink(const std::string& path, const std::string& target) : path_(path) {
    std::error_code ec;
    if (fs::is_symlink(fs::symlink_status(path_, ec))) {
      fs::remove(path_, ec);
    } else if (fs::exists(path_, ec)) {
      throw_input_error(path, "device",
                        "exists and is not a symlink: the emulator will not replace it", path);
    }
    if (path_.has_parent_path()) fs::create_directories(path_.parent_path(), ec);
    fs::create_symlink(target, path_, ec);
    if (ec) throw_input_error(path, "device", "cannot create the symlink: " + ec.message(), target);
  }
  ~DeviceLink() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  DeviceLink(const DeviceLink&) = delete;
  DeviceLink& operator=(const DeviceLink&) = delete;

 private:
  fs::path path_;
};

class Emulator {
 public:
  explicit Emulator(const EmulatorPlan& plan) : plan_(plan), vicon_timer_(io_) {
    std::vector<devices::EmulatedShieldBot> bots;
    for (const auto& r : plan.robots) {
      const int i = plan.world.index_of(r.id);
      if (i < 0)
        throw_input_error("emulator", "robots", "robot not in the world", std::to_string(r.id));
      const auto& spec = plan.world.robots[static_cast<std::size_t>(i)];
      bots.push_back({static_cast<int>(r.id),
                      r.address64,
                      {spec.start_mm.x(), spec.start_mm.y(), spec.heading_rad}});
    }
    fleet_ = std::make_unique<devices::ShieldBotFleetEmulator>(io_, plan.robot_api_mode, bots,
                                                               devices::spdlog_sink());
    links_.push_back(std::make_unique<DeviceLink>(plan.robot_device, fleet_->device_path()));
    spdlog::info("ready: {} robot(s) behind the XBee at {}", plan.robots.size(), plan.robot_device);

    for (const auto& radio : plan.rssi_radios) {
      devices::RssiEmulatorOptions o;
      o.mode = plan.rssi_api_mode;
      o.source_address64 = plan.source_address64;
      o.inject_period_s = plan.rssi_inject_period_s;
      const std::uint32_t id = radio.robot_id;
      auto emulator = std::make_unique<devices::RssiRadioEmulator>(
          io_, o, [this, id] { return field_at(id); }, devices::spdlog_sink());
      links_.push_back(std::make_unique<DeviceLink>(radio.device, emulator->device_path()));
      spdlog::info("ready: RSSI radio of robot {} at {}", id, radio.device);
      rssi_.push_back(std::move(emulator));
    }
    if (plan.vicon_port != 0) {
      devices::ViconEmulatorOptions vo;
      vo.port = plan.vicon_port;
      vo.noise_mm = plan.vicon_noise_mm;  // exact repeats would be (rightly) flagged stale
      vo.seed = plan.seed;
      vicon_ = std::make_unique<devices::ViconEmulator>(io_, vo);
      spdlog::info("ready: Vicon object stream to 127.0.0.1:{} at {} Hz", plan.vicon_port,
                   plan.vicon_rate_hz);
      schedule_vicon();
    }
  }

  EmulatorSummary run(double duration_s) {
    swarm::Deadline deadline(duration_s > 0 ? std::optional<double>(duration_s) : std::nullopt);
    while (!swarm::Shutdown::requested() && !deadline.expired()) {
      io_.run_for(std::chrono::milliseconds(50));
      if (io_.stopped()) io_.restart();
    }
    EmulatorSummary s;
    s.vicon_frames = vicon_ ? vicon_->sent() : 0;
    s.robot_commands = fleet_->radio_stats().delivered;
    for (const auto& r : rssi_) s.rssi_queries += r->db_queries();
    log_robots();
    fleet_->stop();
    for (auto& r : rssi_) r->stop();
    return s;
  }

 private:
  // What each robot was last told and how it stands: whether a gateway that went away stopped
  // its robots (last command a stop, mode idle) or left them to their deadman.
  void log_robots() const {
    for (const auto& r : fleet_->snapshot()) {
      spdlog::info("robot {}: {} command(s), {} stop(s), last command {}, mode {}", r.robot_id,
                   r.commands, r.stops, r.last_command ? command_name(*r.last_command) : "none",
                   mode_name(r.mode));
    }
  }

  static const char* command_name(codecs::robot::MessageType t) {
    using T = codecs::robot::MessageType;
    switch (t) {
      case T::kSetWheels:
        return "set-wheels";
      case T::kGoTo:
        return "go-to";
      case T::kStop:
        return "stop";
      case T::kHeartbeat:
        return "heartbeat";
      case T::kStatus:
        return "status";
    }
    return "?";
  }

  static const char* mode_name(codecs::robot::RobotMode m) {
    using M = codecs::robot::RobotMode;
    switch (m) {
      case M::kIdle:
        return "idle";
      case M::kWheels:
        return "wheels";
      case M::kGoTo:
        return "go-to";
      case M::kArrived:
        return "arrived";
      case M::kDeadmanStopped:
        return "deadman-stopped";
    }
    return "?";
  }

  double field_at(std::uint32_t id) const {
    for (const auto& s : fleet_->snapshot()) {
      if (s.robot_id == static_cast<int>(id))
        return plan_.world.field->rssi_dbm({s.pose.x_mm, s.pose.y_mm});
    }
    return -100.0;
  }

  void schedule_vicon() {
    vicon_timer_.expires_after(
        std::chrono::microseconds(static_cast<long>(1e6 / plan_.vicon_rate_hz)));
    vicon_timer_.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      std::vector<devices::NamedPose> poses;
      for (const auto& s : fleet_->snapshot()) {
        for (const auto& r : plan_.robots) {
          if (static_cast<int>(r.id) == s.robot_id && !r.vicon_object.empty()) {
            poses.push_back({r.vicon_object, s.pose.x_mm, s.pose.y_mm, s.pose.heading_rad});
          }
        }
      }
      vicon_->send_poses(poses);
      schedule_vicon();
    });
  }

  const EmulatorPlan& plan_;
  asio::io_context io_;
  std::unique_ptr<devices::ShieldBotFleetEmulator> fleet_;
  std::vector<std::unique_ptr<devices::RssiRadioEmulator>> rssi_;
  std::unique_ptr<devices::ViconEmulator> vicon_;
  asio::steady_timer vicon_timer_;
  std::vector<std::unique_ptr<DeviceLink>> links_;  // removed before the ptys close
};

}  // namespace

EmulatorSummary run(const EmulatorPlan& plan, double duration_s) {
  Emulator emulator(plan);
  return emulator.run(duration_s);
}

}  // namespace swarm::device_emulator
