// swarm-planner: answers each iteration's targets (rt/swarm/targets) with a plan (rt/swarm/plans).
#include "swarm/core/config.hpp"
#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/log_bridge.hpp"
#include "swarm/planner/service.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-planner: reads rt/swarm/targets (IterationTargets) and rt/swarm/poses, publishes one "
      "IterationPlan per iteration on rt/swarm/plans: the static obstacle strategy (none, "
      "strategy1, "
      "strategy2), the end-point arrangement and sequential moves of docs/planning.md, on the "
      "world's obstacle map. Without a --config: the default world, strategy1, collision "
      "avoidance."};
  swarm::service::CommonOptions options;
  swarm::service::add_common_options(app, options);
  return swarm::service::guarded_main("swarm-planner", app, [&] {
    app.parse(argc, argv);
    auto config =
        options.config_file.empty()
            ? swarm::planner::default_config()
            : swarm::planner::parse_config(swarm::ConfigNode::load_file(options.config_file));
    auto log = swarm::make_logger("planner", options.log_level);
    swarm::dds::forward_fastdds_log(log);
    swarm::Shutdown::install_signal_handlers();
    swarm::planner::run(config, options);
    return 0;
  });
}
