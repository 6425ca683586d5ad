// swarm-localization: publishes robot poses on rt/swarm/poses from a backend (sim or vicon).
#include "swarm/core/config.hpp"
#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/log_bridge.hpp"
#include "swarm/localization/service.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-localization: publishes robot poses (mm, rad) on rt/swarm/poses.\n"
      "Backends (\"backend\" in --config): sim (simulated mocap: follows the sim gateway's ground "
      "truth, with optional noise and dropouts, rate_hz poses per robot per second); vicon (Vicon "
      "Tracker's UDP object stream: each frame's poses are published as it arrives, rate_hz is "
      "only the health cadence; untracked_robots: simulated robots of a mixed swarm). See "
      "localization.example.json and localization.vicon.example.json."};
  swarm::service::CommonOptions options;
  swarm::service::add_common_options(app, options);
  return swarm::service::guarded_main("swarm-localization", app, [&] {
    app.parse(argc, argv);
    auto config =
        options.config_file.empty()
            ? swarm::localization::default_config()
            : swarm::localization::parse_config(swarm::ConfigNode::load_file(options.config_file));
    auto log = swarm::make_logger("localization", options.log_level);
    swarm::dds::forward_fastdds_log(log);
    swarm::Shutdown::install_signal_handlers();
    swarm::localization::run(config, options);
    return 0;
  });
}
