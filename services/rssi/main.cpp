// swarm-rssi: samples RSSI where robots arrive (rt/swarm/robot_status) and publishes rt/swarm/rssi.
#include "swarm/core/config.hpp"
#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/log_bridge.hpp"
#include "swarm/rssi/service.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-rssi: for each ROBOT_ARRIVED (robot, iteration) on rt/swarm/robot_status not sampled "
      "yet, measures RSSI (dBm) at the executed position and publishes an RssiSample on "
      "rt/swarm/rssi.\nBackends: sim (the world's field, optional noise, averaging and whole-dBm "
      "rounding); xbee (an XBee on a serial port, or one per robot: a DB query after each packet "
      "from the source, N readings with outlier rejection, the count in the sample; timeouts in "
      "health). See README.md."};
  swarm::service::CommonOptions options;
  swarm::service::add_common_options(app, options);
  return swarm::service::guarded_main("swarm-rssi", app, [&] {
    app.parse(argc, argv);
    auto config =
        options.config_file.empty()
            ? swarm::rssi::default_config()
            : swarm::rssi::parse_config(swarm::ConfigNode::load_file(options.config_file));
    auto log = swarm::make_logger("rssi", options.log_level);
    swarm::dds::forward_fastdds_log(log);
    swarm::Shutdown::install_signal_handlers();
    swarm::rssi::run(config, options);
    return 0;
  });
}
