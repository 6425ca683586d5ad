#pragma once
// The DDS shell of swarm-rssi: reads rt/swarm/robot_status (and rt/swarm/rssi at start, to skip
// arrivals it already sampled), publishes rt/swarm/rssi.
#include <cstdint>

#include "swarm/rssi/config.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::rssi {

struct RunSummary {
  std::uint64_t samples = 0;   ///< RssiSamples published
  std::uint64_t rejected = 0;  ///< statuses rejected as bad input
  std::uint64_t failed = 0;    ///< measurements the backend could not make
};

/// Samples every new arrival until SIGINT/SIGTERM or --duration.
RunSummary run(const RssiServiceConfig& config, const swarm::service::CommonOptions& options);

}  // namespace swarm::rssi
