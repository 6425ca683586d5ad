// swarm-dashboard: a live page of the run on this DDS domain, and Foxglove on the same port.
#include <iostream>

#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dashboard/dashboard.hpp"
#include "swarm/dds/log_bridge.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-dashboard: serves a live page of the search on this DDS domain (arena, field, robots, "
      "Gbest, services' health) over HTTP and WebSocket, and the Foxglove WebSocket protocol on "
      "the same port when built with it. Reads every topic, writes none. Prints its URL on "
      "stdout."};
  swarm::service::CommonOptions common;
  swarm::service::add_common_options(app, common);
  app.get_option("--domain")->description("DDS domain id (default: $SWARM_DOMAIN, else 0)");
  app.get_option("--run-id")
      ->description(
          "show only this run (default: the run of the latest run configuration on the domain)");
  swarm::dashboard::DashboardOverrides overrides;
  app.add_option("--bind", overrides.bind,
                 "address to listen on (default 127.0.0.1: this host only)")
      ->option_text("ADDR");
  app.add_option("--port", overrides.port, "TCP port (default 8080; 0: any free port)")
      ->option_text("N");
  app.add_option("--allow-origin", overrides.allow_origins,
                 "also accept WebSockets from pages of this origin, e.g. https://app.foxglove.dev "
                 "(default: only the dashboard's own page and clients that send no Origin)")
      ->option_text("ORIGIN");
  app.add_option("--token", overrides.token,
                 "require this token (16-128 URL-safe characters) on the page, /stats and both "
                 "WebSocket endpoints, as ?token=T or 'Authorization: Bearer T' (default: none on "
                 "loopback; beyond loopback a generated one, printed in the URL)")
      ->option_text("T");

  return swarm::service::guarded_main("swarm-dashboard", app, [&] {
    app.parse(argc, argv);
    auto log = swarm::make_logger("dashboard", common.log_level);
    swarm::dds::forward_fastdds_log(log);
    auto config = swarm::dashboard::load_dashboard_config(common.config_file, overrides);
    swarm::Shutdown::install_signal_handlers();
    swarm::dashboard::Dashboard dashboard(std::move(config), common, log);
    std::cout << "swarm-dashboard: " << dashboard.url() << std::endl;
    dashboard.run(common.duration_s);
    return 0;
  });
}
