#pragma once
// The DDS shell around OptimizerCore: reads rt/swarm/rssi and rt/swarm/robot_status, writes
// rt/swarm/targets and rt/swarm/swarm_state, reports health, follows the run's clock, and resumes
// a run from the swarm state it finds on start (DDS, or the state file).
#include <cstdint>
#include <memory>
#include <string>

#include "swarm/msg/types.hpp"
#include "swarm/optimizer/config.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::optimizer {

struct OptimizerSummary {
  bool resumed = false;          ///< continued a run from a swarm state
  bool finished = false;         ///< the run reached its end (final state published)
  std::uint32_t iterations = 0;  ///< iterations completed (SwarmState.iteration at the end)
  swarm::msg::TerminationReason termination = swarm::msg::TERMINATION_RUNNING;
  double gbest_dbm = 0.0;
  std::uint64_t states_published = 0;
  std::uint64_t targets_published = 0;
  std::uint64_t samples_accepted = 0;
  std::uint64_t rejected = 0;
};

class OptimizerService {
 public:
  /// Joins the bus (and the run's clock); throws when it cannot.
  OptimizerService(const OptimizerConfig& config, const swarm::service::CommonOptions& options);
  ~OptimizerService();
  /// Runs the optimizer until the run is over (and then exits when config.exit_when_done, else
  /// idles), SIGINT/SIGTERM, --duration, or stop().
  OptimizerSummary run();
  void stop();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::optimizer
