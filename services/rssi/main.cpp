// swarm-rssi: samples RSSI where robots arrive or stop on a walk (rt/swarm/robot_status) and
// publishes rt/swarm/rssi and rt/swarm/boundary_rssi.
#include "swarm/rssi/service.hpp"
#include "swarm/service/service_main.hpp"

int main(int argc, char** argv) {
  return swarm::service::service_main<swarm::rssi::RssiServiceConfig, swarm::rssi::RssiService>(
      argc, argv,
      {"swarm-rssi", "rssi",
       "swarm-rssi: for each ROBOT_ARRIVED (robot, iteration) on rt/swarm/robot_status not sampled "
       "yet, measures RSSI (dBm) at the executed position and publishes an RssiSample on "
       "rt/swarm/rssi; for each ROBOT_SAMPLING stop of a Strategy 2 walk round an obstacle, "
       "measures "
       "there and publishes on rt/swarm/boundary_rssi (the gateway leaves the obstacle at the "
       "strongest).\nBackends: sim (the world's field, optional noise, averaging and whole-dBm "
       "rounding); xbee (an XBee on a serial port, or one per robot: a DB query after each packet "
       "from the source, N readings with outlier rejection, the count in the sample; timeouts in "
       "health). See README.md.",
       swarm::rssi::default_config, swarm::rssi::parse_config});
}
