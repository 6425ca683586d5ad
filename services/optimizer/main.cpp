// swarm-optimizer: the PSO optimizer of the swarm (docs/protocol.md): targets out, samples in.
#include "swarm/optimizer/service.hpp"
#include "swarm/service/service_main.hpp"

int main(int argc, char** argv) {
  using namespace swarm::optimizer;
  return swarm::service::service_main<OptimizerConfig, OptimizerService>(
      argc, argv,
      {"swarm-optimizer", "optimizer",
       "swarm-optimizer: runs one PSO search over DDS. Publishes IterationTargets on "
       "rt/swarm/targets (one target per live robot, mm), reads RssiSample on rt/swarm/rssi "
       "(cost = -rssi_dbm at the sample's position) and RobotStatus on rt/swarm/robot_status "
       "(ROBOT_FAULT = robot lost), and publishes SwarmState on rt/swarm/swarm_state after every "
       "iteration.\n"
       "Robots that do not report within barrier_timeout_s of the run's clock are marked lost. "
       "On start it resumes its run (same run id) from the swarm state on the bus or in "
       "state_file. With exit_when_done (default) it exits 0 after the final state; otherwise it "
       "idles until SIGINT/SIGTERM or --duration.\n"
       "Without --config: the default world (5 robots, default field, wall clock) and inertia PSO "
       "with the paper's defaults. Example: services/optimizer/optimizer.example.json.",
       default_config, parse_config});
}
