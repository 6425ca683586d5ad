#include "swarm/service/service_main.hpp"

#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/log_bridge.hpp"

namespace swarm::service {

void start_service_logging(const std::string& name, const std::string& level) {
  auto log = swarm::make_logger(name, level);
  swarm::dds::forward_fastdds_log(log);
  swarm::Shutdown::install_signal_handlers();
}

}  // namespace swarm::service
