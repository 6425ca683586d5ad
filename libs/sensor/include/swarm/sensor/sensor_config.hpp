#pragma once
// The "sensor" object of experiment files and of the rssi service's configuration:
//   "sensor": {"noise_db": 3.5 | "auto",        standard deviation of one reading (dB), or the
//                                               survey's own within-spot figure; default 0
//              "model": "gaussian" | "empirical",  empirical: the survey's residuals (scaled)
//              "readings": 1,                   readings per stop, averaged after outlier
//                                               rejection (1 .. 1000)
//              "reading_interval_ms": 100,      simulated time one reading costs (the source's
//                                               packet period), > 0
//              "quantize_dbm": true,            each reading rounded to whole dBm as an XBee's
//              "outlier": {"mad_k": 3, "min_db": 3}}   as the XBee sampler's rejection
// Every bad value is an InputError naming the file, the key and the value.
#include <string>

#include "swarm/core/config.hpp"

namespace swarm::sensor {

enum class NoiseShape {
  kGaussian,   ///< noise_db * N(0, 1)
  kEmpirical,  ///< a residual of the survey's repeated readings, scaled to noise_db
};

struct SensorConfig {
  double noise_db = 0.0;
  bool noise_auto = false;  ///< noise_db is the field's measured within-spot figure
  NoiseShape shape = NoiseShape::kGaussian;
  int readings = 1;
  double reading_interval_ms = 100.0;
  bool quantize_dbm = false;
  double outlier_mad_k = 3.0;
  double outlier_min_db = 3.0;
};

/// An "outlier" object {"mad_k": 3, "min_db": 3} over the given values (the sensor's and the
/// XBee sampler's).
void parse_outlier_config(const ConfigNode& node, double& mad_k, double& min_db);

/// Reads a "sensor" object over `base` (keys absent keep base's values).
SensorConfig parse_sensor_config(const ConfigNode& node, SensorConfig base = {});

/// The noise key's value (a number >= 0 or "auto") of node[key] into `config`.
void parse_noise_value(const ConfigNode& node, std::string_view key, SensorConfig& config);

/// A command line's --noise DB|auto; InputError naming `option` and the value.
void apply_noise_override(SensorConfig& config, const std::string& value,
                          const std::string& option = "--noise");

/// "3.5 dB gaussian, 1 reading of 100 ms, whole dBm" for logs and reports.
std::string describe(const SensorConfig& config);

}  // namespace swarm::sensor
