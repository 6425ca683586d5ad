// swarm-gateway: executes the planner's plans on the robots and reports their status.
#include "swarm/gateway/service.hpp"
#include "swarm/service/service_main.hpp"

int main(int argc, char** argv) {
  using namespace swarm::gateway;
  return swarm::service::service_main<GatewayConfig, GatewayService>(
      argc, argv,
      {"swarm-gateway", "gateway",
       "swarm-gateway: executes rt/swarm/plans on the robots (move slots in order, each "
       "iteration once) and publishes rt/swarm/robot_status; stops every robot while "
       "rt/swarm/poses go stale.\n"
       "Backends: sim (simulated unicycle robots; also publishes rt/swarm/sim/ground_truth and, "
       "for the world's clock modes scaled/afap, the run's clock on rt/swarm/clock); xbee "
       "(Shield-Bots over an XBee on a serial port, steered on rt/swarm/poses, wall clock only; "
       "world robots not on the xbee link are simulated beside them and their poses published on "
       "rt/swarm/poses).",
       default_config, parse_config});
}
