#pragma once
#include <memory>
#include <optional>

#include "swarm/localization/config.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::localization {

struct RunSummary {
  std::uint64_t published = 0;
  std::uint64_t rejected = 0;
};

/// Publishes poses at config.rate_hz until SIGINT/SIGTERM or the deadline.
RunSummary run(const LocalizationConfig& config, const swarm::service::CommonOptions& options);

}  // namespace swarm::localization
