#pragma once
// Configuration of swarm-rssi (documented in rssi.example.json beside this service).
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "swarm/core/config.hpp"
#include "swarm/devices/rssi_sampler.hpp"
#include "swarm/devices/xbee_serial.hpp"
#include "swarm/sensor/sensor_model.hpp"
#include "swarm/world/world.hpp"

namespace swarm::rssi {

/// The "xbee" section: the radio(s) that sense the source (docs/devices.md, RSSI).
///   {"serial": {"device": "/dev/ttyUSB0", "baud": 9600, "api_mode": 2},
///    "rssi": {"source_address": "0013A20040AD142E", "samples": 5, ...},
///    "robots": [{"id": 1, "device": "/dev/ttyUSB1"}],      optional: a radio per robot
///    "simulated_robots": [3]}                              optional: mixed swarm, sampled as sim
/// Robots not listed in "robots" are measured on serial.device; one request at a time per radio.
struct XbeeRssiSettings {
  devices::SerialConfig serial;
  devices::RssiConfig rssi;
  std::map<std::uint32_t, std::string> robot_devices;  ///< robot id -> its own radio's device
  /// Mixed swarm: simulated robots, sampled by the sim backend (the field at their position).
  std::vector<std::uint32_t> simulated_robots;
  /// The device that measures robot `id`.
  const std::string& device_of(std::uint32_t id) const;
};

struct RssiServiceConfig {
  std::string backend = "sim";  ///< "sim" or "xbee"
  /// sim: the sensor model ("sensor" object; the aliases noise_db, samples and quantize_dbm set
  /// its noise_db, readings and quantize_dbm), the same model swarm-experiment reads with.
  sensor::SensorConfig sensor;
  /// The run's seed for the noise: world.seed is the experiment's set seed and this its run
  /// index, so world seed S and seed r read as swarm-experiment's run r of seed S.
  std::uint64_t seed = 0;
  /// sensor resolved against the world's field ("auto" taken from its survey); built by
  /// parse_config() and default_config(), shared by the backends.
  std::shared_ptr<const sensor::SensorModel> sensor_model;
  XbeeRssiSettings xbee;  ///< xbee backend (required section when backend is "xbee")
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
