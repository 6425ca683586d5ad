#pragma once
// The DDS shell of swarm-localization: publishes the pose source's poses on rt/swarm/poses (at
// rate_hz, or as an event-driven source's datagrams arrive) and its health.
#include <cstdint>
#include <memory>

#include "swarm/localization/config.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::localization {

struct LocalizationSummary {
  std::uint64_t published = 0;
  std::uint64_t rejected = 0;
};

class LocalizationService {
 public:
  /// Joins the bus and opens the pose source (a Vicon socket, say); throws when it cannot.
  LocalizationService(const LocalizationConfig& config,
                      const swarm::service::CommonOptions& options);
  ~LocalizationService();
  /// Publishes poses until SIGINT/SIGTERM, --duration or stop().
  LocalizationSummary run();
  void stop();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::localization
