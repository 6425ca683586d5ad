#pragma once
// The DDS shell of swarm-planner: reads rt/swarm/targets and rt/swarm/poses, publishes
// rt/swarm/plans through an IterationPlanner (docs/protocol.md, step 2).
#include <cstdint>

#include "swarm/planner/config.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::planner {

struct RunSummary {
  std::uint64_t plans = 0;     ///< plans published
  std::uint64_t rejected = 0;  ///< targets and poses rejected as bad input
};

/// Plans every new iteration's targets until SIGINT/SIGTERM or --duration.
RunSummary run(const PlannerConfig& config, const swarm::service::CommonOptions& options);

}  // namespace swarm::planner
