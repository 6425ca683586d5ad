#pragma once
// Configuration of swarm-localization (documented in localization.example.json beside this service).
#include <cstdint>
#include <string>
#include <vector>

#include "swarm/core/config.hpp"

namespace swarm::localization {

struct RobotStart {
  std::uint32_t id = 0;
  double x_mm = 0, y_mm = 0, heading_rad = 0;
};

struct Arena {
  double min_x_mm = 0, min_y_mm = 0, max_x_mm = 5000, max_y_mm = 5000;
};

struct SimBackendConfig {
  std::vector<RobotStart> robots;    ///< where the simulated robots stand until ground truth arrives
  Arena arena;
  double noise_mm = 0.0;             ///< standard deviation of position noise, mm
  double heading_noise_rad = 0.0;    ///< standard deviation of heading noise, rad
  double dropout_probability = 0.0;  ///< chance that one robot's pose is not published in a tick
  std::uint64_t seed = 1;
  bool follow_ground_truth = true;   ///< track rt/swarm/sim/ground_truth from the sim gateway
};

struct LocalizationConfig {
  std::string backend = "sim";  ///< "sim" (vicon: a later backend)
  double rate_hz = 100.0;       ///< poses per robot per second
  int domain = 0;
  std::string run_id;
  SimBackendConfig sim;
};

/// The backends this build knows, for errors and --help.
const std::vector<std::string>& known_backends();

/// Parses and validates; every bad field is an InputError naming file, field and value.
LocalizationConfig parse_config(const swarm::ConfigNode& root);
/// Defaults without a file: 5 robots standing in a row, 100 Hz.
LocalizationConfig default_config();

}  // namespace swarm::localization
