#include "swarm/sensor/sensor_model.hpp"

#include <cmath>
#include <random>

#include "swarm/core/error.hpp"
#include "swarm/core/random.hpp"
#include "swarm/sensor/outliers.hpp"

namespace swarm::sensor {

using swarm::core::splitmix64;

std::uint64_t stop_seed(const ReadingKey& key) {
  std::uint64_t s = splitmix64(splitmix64(key.run_seed ^ 0x73656e736f72ull) ^ key.robot_id);
  s = splitmix64(s ^ key.iteration);
  if (key.walk_point > 0) s = splitmix64(s ^ key.walk_point);
  return s;
}

SensorModel::SensorModel(const SensorConfig& config, const field::Field& field,
                         const std::string& source, const std::string& noise_key,
                         const std::string& model_key)
    : config_(config) {
  const field::ReadingNoise* measured = field.reading_noise();
  if (config_.noise_auto) {
    if (measured == nullptr) {
      throw_input_error(source, noise_key,
                        "\"auto\" needs a survey field with repeated readings (the field is " +
                            field.describe() + ")",
                        "auto");
    }
    config_.noise_db = measured->sd_db;
  }
  if (config_.shape == NoiseShape::kEmpirical && config_.noise_db > 0.0) {
    if (measured == nullptr || measured->residuals_db.empty() || !(measured->sd_db > 0.0)) {
      throw_input_error(
          source, model_key,
          "\"empirical\" draws a survey's residuals; the field has none (" + field.describe() + ")",
          "empirical");
    }
    const double scale = config_.noise_db / measured->sd_db;
    residuals_.reserve(measured->residuals_db.size());
    for (const double r : measured->residuals_db) residuals_.push_back(r * scale);
  }
}

StopReading SensorModel::measure(double truth_dbm, const ReadingKey& key) const {
  if (exact() && config_.readings == 1) return {truth_dbm, 0.0, 1, 0};
  std::mt19937_64 rng(stop_seed(key));
  thread_local std::vector<double> readings;
  readings.resize(static_cast<std::size_t>(config_.readings));
  for (auto& reading : readings) {
    double noise = 0.0;
    if (config_.noise_db > 0.0) {
      noise = residuals_.empty() ? config_.noise_db * swarm::core::standard_normal(rng)
                                 : residuals_[rng() % residuals_.size()];
    }
    reading = truth_dbm + noise;
    if (config_.quantize_dbm) reading = std::round(reading);
  }
  const RssiSummary s = summarize_rssi(readings, config_.outlier_mad_k, config_.outlier_min_db);
  return {s.mean_dbm, s.spread_db, s.kept, s.rejected};
}

}  // namespace swarm::sensor
