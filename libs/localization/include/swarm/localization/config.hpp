#pragma once
// Configuration of swarm-localization (documented in localization.example.json beside this
// service).
#include <cstdint>
#include <string>
#include <vector>

#include "swarm/core/config.hpp"
#include "swarm/devices/vicon_tracker.hpp"
#include "swarm/world/world.hpp"

namespace swarm::localization {

struct RobotStart {
  std::uint32_t id = 0;
  double x_mm = 0, y_mm = 0, heading_rad = 0;
};

struct Arena {
  double min_x_mm = 0, min_y_mm = 0, max_x_mm = 5000, max_y_mm = 5000;
};

struct SimBackendConfig {
  std::vector<RobotStart> robots;  ///< where the simulated robots stand until ground truth arrives
  Arena arena;
  double noise_mm = 0.0;             ///< standard deviation of position noise, mm
  double heading_noise_rad = 0.0;    ///< standard deviation of heading noise, rad
  double dropout_probability = 0.0;  ///< chance that one robot's pose is not published in a tick
  std::uint64_t seed = 1;
  bool follow_ground_truth = true;  ///< track rt/swarm/sim/ground_truth from the sim gateway
  /// The run's clock (the world's): poses are stamped with it, sim time when the sim gateway is
  /// the clock master (idl/Common.idl), else wall time.
  swarm::world::ClockSettings clock;
};

/// The "vicon" section: the device library's ViconConfig (swarm/devices/vicon_tracker.hpp), read by
/// swarm::devices::parse_vicon_config, with the service's rules on top: bind_address defaults to
/// 127.0.0.1 (a lab sets the interface the Tracker sends to), robot ids are >= 1, at least one
/// robot, and with a world every world robot has exactly one object and no other id appears.
struct ViconBackendConfig {
  swarm::devices::ViconConfig device;
  bool configured = false;  ///< a "vicon" section was given (required when backend is "vicon")
};

struct LocalizationConfig {
  std::string backend = "sim";  ///< "sim" or "vicon"
  /// sim: poses per robot per second. vicon: poses go out as datagrams arrive; rate_hz is only
  /// how often health (rate band, stale/lost robots, rejected count) is re-evaluated.
  double rate_hz = 100.0;
  int domain = 0;
  std::string run_id;
  SimBackendConfig sim;
  ViconBackendConfig vicon;
  /// vicon, mixed swarm: world robots this service does not track (simulated robots, whose
  /// poses the xbee gateway publishes itself); they need no Vicon object.
  std::vector<std::uint32_t> untracked_robots;
};

/// The backends this build knows, for errors and --help.
const std::vector<std::string>& known_backends();

/// Parses and validates; every bad field is an InputError naming file, field and value.
LocalizationConfig parse_config(const swarm::ConfigNode& root);
/// Defaults without a file: 5 robots standing in a row, 100 Hz.
LocalizationConfig default_config();

}  // namespace swarm::localization
