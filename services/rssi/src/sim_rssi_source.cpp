// The sim backend: the world's field at the executed position, with optional Gaussian noise per
// raw reading and XBee-like rounding to whole dBm. The noise rng is seeded per (robot, iteration,
// walk point), so the sample does not depend on the order requests come in or on restarts.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "swarm/core/error.hpp"
#include "swarm/core/random.hpp"
#include "swarm/rssi/rssi_source.hpp"
#include "swarm/rssi/xbee_rssi_source.hpp"

namespace swarm::rssi {
namespace {

using swarm::core::splitmix64;

class SimRssiSource : public RssiSource {
 public:
  explicit SimRssiSource(RssiServiceConfig config) : config_(std::move(config)) {}
  std::string name() const override { return "sim"; }
  void measure(const MeasureRequest& request, Done done) override {
    done(simulate_measurement(config_, request));
  }

 private:
  RssiServiceConfig config_;
};

/// Mixed swarm: the simulated robots on the sim backend, the others on the xbee radios.
class MixedRssiSource : public RssiSource {
 public:
  MixedRssiSource(std::unique_ptr<RssiSource> real, std::unique_ptr<RssiSource> sim,
                  std::vector<std::uint32_t> simulated)
      : real_(std::move(real)), sim_(std::move(sim)), simulated_(std::move(simulated)) {}
  std::string name() const override { return "xbee+sim"; }
  void measure(const MeasureRequest& request, Done done) override {
    (is_simulated(request.robot_id) ? *sim_ : *real_).measure(request, std::move(done));
  }
  SourceStatus status() const override { return real_->status(); }
  std::string source_of(std::uint32_t robot_id) const override {
    return is_simulated(robot_id) ? sim_->name() : real_->name();
  }

 private:
  bool is_simulated(std::uint32_t id) const {
    return std::find(simulated_.begin(), simulated_.end(), id) != simulated_.end();
  }
  std::unique_ptr<RssiSource> real_, sim_;
  std::vector<std::uint32_t> simulated_;
};

}  // namespace

Measurement simulate_measurement(const RssiServiceConfig& config, const MeasureRequest& request) {
  std::uint64_t seed = splitmix64(
      splitmix64(splitmix64(config.world.seed ^ splitmix64(config.seed)) ^ request.robot_id) ^
      request.iteration);
  if (request.walk_point > 0) seed = splitmix64(seed ^ request.walk_point);  // a walk's own stops
  std::mt19937_64 rng(seed);
  const double truth = config.world.field->rssi_dbm(request.position_mm);
  std::vector<double> readings(static_cast<std::size_t>(config.samples));
  double sum = 0.0;
  for (auto& reading : readings) {
    reading =
        config.noise_db > 0 ? truth + config.noise_db * swarm::core::standard_normal(rng) : truth;
    if (config.quantize_dbm) reading = std::round(reading);
    sum += reading;
  }
  Measurement m;
  m.ok = true;
  m.rssi_dbm = sum / static_cast<double>(readings.size());
  double squares = 0.0;
  for (const double r : readings) squares += (r - m.rssi_dbm) * (r - m.rssi_dbm);
  m.sample_count = static_cast<std::uint16_t>(readings.size());
  m.rejected_count = 0;
  m.spread_db = std::sqrt(squares / static_cast<double>(readings.size()));
  return m;
}

std::unique_ptr<RssiSource> make_rssi_source(const RssiServiceConfig& config) {
  if (config.backend == "sim") return std::make_unique<SimRssiSource>(config);
  if (config.backend == "xbee") {
    if (config.xbee.simulated_robots.empty()) return make_xbee_rssi_source(config);
    return std::make_unique<MixedRssiSource>(make_xbee_rssi_source(config),
                                             std::make_unique<SimRssiSource>(config),
                                             config.xbee.simulated_robots);
  }
  throw_input_error("backend", "", "unknown rssi backend (known: sim, xbee)", config.backend);
}

}  // namespace swarm::rssi
