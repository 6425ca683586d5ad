#pragma once
// The DDS shell of swarm-rssi: reads rt/swarm/robot_status (and rt/swarm/rssi at start, to skip
// arrivals it already sampled), publishes rt/swarm/rssi.
#include <cstdint>
#include <memory>

#include "swarm/rssi/config.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::rssi {

struct SamplingSummary {
  std::uint64_t samples = 0;        ///< RssiSamples published
  std::uint64_t rejected = 0;       ///< statuses rejected as bad input
  std::uint64_t failed = 0;         ///< measurements the backend could not make
  std::uint64_t walk_readings = 0;  ///< readings at Strategy 2's stops (rt/swarm/boundary_rssi)
};

class RssiService {
 public:
  /// Joins the bus and opens the backend; throws (InputError, DdsError, a device error) when it
  /// cannot.
  RssiService(const RssiServiceConfig& config, const swarm::service::CommonOptions& options);
  ~RssiService();
  /// Samples every new arrival until SIGINT/SIGTERM, --duration or stop().
  SamplingSummary run();
  void stop();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::rssi
