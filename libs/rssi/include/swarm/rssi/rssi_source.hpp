#pragma once
// Where RSSI readings come from: one interface, backends picked by name. The sim backend samples
// the world's field; the xbee backend (xbee_rssi_source.hpp) wraps swarm::devices::XbeeRssiRadio,
// whose measure() is asynchronous, which is why measure() reports through a callback.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "swarm/rssi/config.hpp"

namespace swarm::rssi {

struct MeasureRequest {
  std::uint32_t robot_id = 0;
  std::uint32_t iteration = 0;
  Eigen::Vector2d position_mm = Eigen::Vector2d::Zero();  ///< the executed position
  /// 0: the iteration's sample at the executed position; k >= 1: the k-th stop of a Strategy 2
  /// walk (published on rt/swarm/boundary_rssi).
  std::uint16_t walk_point = 0;
};

struct Measurement {
  bool ok = false;        ///< false: no reading (timeout, device gone); nothing is published
  bool partial = false;   ///< ok, but fewer raw readings than requested (timed out)
  double rssi_dbm = 0.0;  ///< mean of the accepted raw readings
  std::uint16_t sample_count = 0;    ///< raw readings averaged
  std::uint16_t rejected_count = 0;  ///< raw readings rejected as outliers
  double spread_db = 0.0;            ///< standard deviation of the accepted raw readings
  std::string detail;                ///< why not ok, for the log
};

/// A backend's own account of how it is doing, for the service's health.
struct SourceStatus {
  bool degraded = false;      ///< the latest measurement timed out or was partial
  std::string text;           ///< "" when there is nothing to say
  std::uint64_t dropped = 0;  ///< garbage counted on the line so far (bytes, bad frames)
};

class RssiSource {
 public:
  using Done = std::function<void(const Measurement&)>;
  virtual ~RssiSource() = default;
  virtual std::string name() const = 0;
  /// Measures for `request`. `done` runs exactly once: before measure() returns (sim) or later on
  /// the backend's thread (xbee). Must not throw.
  virtual void measure(const MeasureRequest& request, Done done) = 0;
  /// Thread-safe; the sim backend has nothing to report.
  virtual SourceStatus status() const { return {}; }
  /// The backend that measures this robot, as recorded in RssiSample.source.
  virtual std::string source_of(std::uint32_t robot_id) const {
    (void)robot_id;
    return name();
  }
};

/// Builds the backend named in `config.backend`; an unknown name is an InputError.
std::unique_ptr<RssiSource> make_rssi_source(const RssiServiceConfig& config);

/// The sim backend's measurement, exposed for tests: deterministic in (world.seed, config.seed,
/// robot, iteration), so a restarted service reproduces the same sample.
Measurement simulate_measurement(const RssiServiceConfig& config, const MeasureRequest& request);

}  // namespace swarm::rssi
