#pragma once
// Configuration of swarm-rssi (documented in rssi.example.json beside this service).
#include <cstdint>
#include <string>
#include <vector>

#include "swarm/core/config.hpp"
#include "swarm/world/world.hpp"

namespace swarm::rssi {

struct RssiServiceConfig {
  std::string backend = "sim";  ///< "sim" (the xbee backend comes with the device layer)
  double noise_db = 0.0;        ///< sim: std dev of Gaussian noise on each raw reading, dB
  int samples = 1;              ///< raw readings averaged into one sample
  bool quantize_dbm = false;    ///< sim: round each raw reading to whole dBm, like an XBee's DB
  std::uint64_t seed = 0;       ///< mixed with world.seed, robot and iteration into the noise seed
  int domain = 0;
  std::string run_id;
  world::World world;
};

/// The backends this build knows, for errors and --help.
const std::vector<std::string>& known_backends();

/// Parses and validates; every bad field is an InputError naming file, field and value.
RssiServiceConfig parse_config(const ConfigNode& config);
/// Defaults without a file: sim backend on the default world, one exact reading per sample.
RssiServiceConfig default_config();

}  // namespace swarm::rssi
