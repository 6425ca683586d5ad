// swarm-dashboard: a live page of the run on this DDS domain, and Foxglove on the same port.
#include <CLI/CLI.hpp>

#include "swarm/dashboard/dashboard.hpp"
#include "swarm/service/service_main.hpp"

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

  const swarm::service::ServiceProgram<swarm::dashboard::DashboardConfig> program{
      "swarm-dashboard", "dashboard", app.get_description(),
      swarm::dashboard::default_dashboard_config, swarm::dashboard::parse_dashboard_config};
  return swarm::service::guarded_main("swarm-dashboard", app, [&] {
    app.parse(argc, argv);
    swarm::service::run_service<swarm::dashboard::DashboardService>(
        program, common, [&](swarm::dashboard::DashboardConfig& config) {
          swarm::dashboard::apply_overrides(config, overrides);
        });
    return 0;
  });
}
