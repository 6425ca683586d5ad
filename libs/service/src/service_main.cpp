#include "swarm/service/service_main.hpp"

#include <CLI/CLI.hpp>

#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/log_bridge.hpp"

namespace swarm::service {

void start_service_logging(const std::string& name, const std::string& level) {
  auto log = swarm::make_logger(name, level);
  swarm::dds::forward_fastdds_log(log);
  swarm::Shutdown::install_signal_handlers();
}

int run_common_program(int argc, char** argv, const std::string& name,
                       const std::string& description,
                       const std::function<void(const CommonOptions&)>& run) {
  CLI::App app{description};
  CommonOptions options;
  add_common_options(app, options);
  return guarded_main(name, app, [&] {
    app.parse(argc, argv);
    run(options);
    return 0;
  });
}

}  // namespace swarm::service
