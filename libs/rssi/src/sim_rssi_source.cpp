// The sim backend: the world's field at the executed position, read through the sensor model
// (libs/sensor, the one swarm-experiment uses): noise per reading, readings averaged after outlier
// rejection, whole dBm. Seeded per (run, robot, iteration, walk point), so the sample does not
// depend on the order requests come in or on restarts.
#include <algorithm>
#include <cmath>
#include <vector>

#include "swarm/core/error.hpp"
#include "swarm/pso/random.hpp"
#include "swarm/rssi/rssi_source.hpp"
#include "swarm/rssi/xbee_rssi_source.hpp"

namespace swarm::rssi {
namespace {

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
  const sensor::ReadingKey key{swarm::pso::run_seed(config.world.seed, config.seed),
                               request.robot_id, request.iteration, request.walk_point};
  const auto stop =
      config.sensor_model->measure(config.world.field->rssi_dbm(request.position_mm), key);
  Measurement m;
  m.ok = true;
  m.rssi_dbm = stop.rssi_dbm;
  m.sample_count = static_cast<std::uint16_t>(stop.kept);
  m.rejected_count = static_cast<std::uint16_t>(stop.rejected);
  m.spread_db = stop.spread_db;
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
