#pragma once
// The simulated RSSI sensor: what one stop's readings give where the field's true value is
// `truth_dbm`. A pure function of the configuration and a key (run seed, robot, iteration, walk
// point): the same key gives the same readings in swarm-experiment and in the rssi service's sim
// backend, whatever order requests come in.
//
// Per reading: truth + noise (Gaussian, or a survey residual scaled to the configured standard
// deviation), rounded to whole dBm when asked; the stop's readings are then summarized by the
// XBee sampler's outlier rejection (summarize_rssi).
#include <cstdint>
#include <string>
#include <vector>

#include "swarm/field/field.hpp"
#include "swarm/sensor/sensor_config.hpp"

namespace swarm::sensor {

/// Which stop a reading belongs to; robot ids are the world's (1-based, particle k is k + 1).
struct ReadingKey {
  std::uint64_t run_seed = 0;
  std::uint32_t robot_id = 0;
  std::uint32_t iteration = 0;
  std::uint32_t walk_point = 0;  ///< 0: the stop at the target; > 0: a walk's own stops
};

struct StopReading {
  double rssi_dbm = 0.0;  ///< mean of the kept readings
  double spread_db = 0.0;
  int kept = 0;
  int rejected = 0;
};

class SensorModel {
 public:
  /// Resolves noise "auto" and the empirical shape from field.reading_noise(). Without one (the
  /// field is a model, not a survey) either is an InputError naming `source` and the key that
  /// asked for it.
  SensorModel(const SensorConfig& config, const field::Field& field, const std::string& source,
              const std::string& noise_key = "sensor.noise_db",
              const std::string& model_key = "sensor.model");

  /// The stop's readings where the true value is truth_dbm.
  StopReading measure(double truth_dbm, const ReadingKey& key) const;

  /// True when measure() returns truth_dbm itself (no noise, no rounding): callers may then skip
  /// it.
  bool exact() const { return !(config_.noise_db > 0.0) && !config_.quantize_dbm; }
  const SensorConfig& config() const { return config_; }
  /// The standard deviation of one reading, dB ("auto" resolved).
  double noise_db() const { return config_.noise_db; }
  /// Simulated seconds one stop's readings take.
  double stop_seconds() const { return config_.readings * config_.reading_interval_ms * 1e-3; }

 private:
  SensorConfig config_;
  std::vector<double> residuals_;  // empirical: scaled to noise_db
};

/// The key's seed for the stop's random stream.
std::uint64_t stop_seed(const ReadingKey& key);

}  // namespace swarm::sensor
