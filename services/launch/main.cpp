// swarm-launch: runs a search from a launch file and reports its result (libs/launch/command.hpp).
#include <CLI/CLI.hpp>

#include "swarm/core/logging.hpp"
#include "swarm/dds/log_bridge.hpp"
#include "swarm/launch/command.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-launch: starts the services of a launch file (JSON) with their backends, shows their "
      "health while the search runs, stops them all cleanly when it ends (or when one dies that "
      "may not be restarted), and prints the result: source estimate, Gbest, iterations, distance "
      "driven, wall time, and where the recording and pictures are."};
  swarm::launch::LaunchCommand command;
  swarm::launch::add_launch_options(app, command);
  return swarm::service::guarded_main("swarm-launch", app, [&] {
    app.parse(argc, argv);
    auto log = swarm::make_logger("launch", command.log_level);
    swarm::dds::forward_fastdds_log(log);
    return swarm::launch::run_command(command);
  });
}
