// swarm-gateway: executes the planner's plans on the robots and reports their status.
#include "swarm/core/config.hpp"
#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/log_bridge.hpp"
#include "swarm/gateway/service.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-gateway: executes rt/swarm/plans on the robots (move slots in order, each iteration "
      "once) and publishes rt/swarm/robot_status; stops every robot while rt/swarm/poses go "
      "stale.\n"
      "Backends: sim (simulated unicycle robots; also publishes rt/swarm/sim/ground_truth and, for "
      "the world's clock modes scaled/afap, the run's clock on rt/swarm/clock); xbee (Shield-Bots "
      "over "
      "an XBee on a serial port, steered on rt/swarm/poses, wall clock only; world robots not on "
      "the "
      "xbee link are simulated beside them and their poses published on rt/swarm/poses)."};
  swarm::service::CommonOptions options;
  swarm::service::add_common_options(app, options);
  return swarm::service::guarded_main("swarm-gateway", app, [&] {
    app.parse(argc, argv);
    auto config =
        options.config_file.empty()
            ? swarm::gateway::default_config()
            : swarm::gateway::parse_config(swarm::ConfigNode::load_file(options.config_file));
    auto log = swarm::make_logger("gateway", options.log_level);
    swarm::dds::forward_fastdds_log(log);
    swarm::Shutdown::install_signal_handlers();
    swarm::gateway::run(config, options);
    return 0;
  });
}
