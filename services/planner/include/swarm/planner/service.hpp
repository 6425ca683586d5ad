#pragma once
// The DDS shell of swarm-planner: reads rt/swarm/targets and rt/swarm/poses, publishes
// rt/swarm/plans through an IterationPlanner (docs/protocol.md, step 2).
#include <cstdint>
#include <memory>

#include "swarm/planner/config.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::planner {

struct PlannerSummary {
  std::uint64_t plans = 0;     ///< plans published
  std::uint64_t rejected = 0;  ///< targets and poses rejected as bad input
};

class PlannerService {
 public:
  /// Reads the obstacle map (a bad one fails here, before DDS) and joins the bus.
  PlannerService(const PlannerConfig& config, const swarm::service::CommonOptions& options);
  ~PlannerService();
  /// Plans every new iteration's targets until SIGINT/SIGTERM, --duration or stop().
  PlannerSummary run();
  void stop();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::planner
