// swarm-launch: runs a search from a launch file and reports its result.
#include <fstream>
#include <iostream>

#include <unistd.h>

#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/log_bridge.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/core/error.hpp"
#include "swarm/launch/run.hpp"
#include "swarm/service/cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-launch: starts the services of a launch file (JSON) with their backends, shows their "
      "health while the search runs, stops them all cleanly when it ends (or when one dies that may "
      "not be restarted), and prints the result: source estimate, Gbest, iterations, distance "
      "driven, wall time, and where the recording and pictures are."};
  std::string file;
  app.add_option("launch_file", file, "launch file, e.g. deploy/launch/sim.json")->required();
  std::string survey;
  app.add_option("--survey", survey,
                 "search this measured survey (CSV) instead of the world's field; the arena becomes "
                 "the survey's bounds")->check(CLI::ExistingFile);
  std::optional<std::uint64_t> seed;
  app.add_option("--seed", seed, "the run's seed (overrides the launch file's world.seed)");
  std::string json_out;
  app.add_option("--json", json_out, "write the result as JSON to this file");
  std::optional<int> domain;
  app.add_option("--domain", domain, "DDS domain id (default: $SWARM_DOMAIN, else one derived from the pid)")
      ->check(CLI::Range(0, 232));
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "log level of the launcher and the services")->capture_default_str();

  return swarm::service::guarded_main("swarm-launch", app, [&] {
    app.parse(argc, argv);
    auto log = swarm::make_logger("launch", log_level);
    swarm::dds::forward_fastdds_log(log);
    swarm::launch::LaunchOverrides overrides;
    if (!survey.empty()) overrides.survey = survey;
    overrides.seed = seed;
    const auto launch = swarm::launch::load_launch_file(file, overrides);
    swarm::Shutdown::install_signal_handlers();
    swarm::launch::RunOptions options;
    // A domain of its own unless told: two searches on one host must not mix.
    options.domain = domain ? *domain : swarm::dds::domain_from_env(100 + getpid() % 100);
    options.log_level = log_level;
    const auto result = swarm::launch::run_launch(launch, options);

    std::cout << "run:              " << result.run_id << "\n"
              << "result:           " << (result.completed ? result.termination : result.termination)
              << (result.termination_detail.empty() ? "" : " (" + result.termination_detail + ")") << "\n"
              << "source estimate:  (" << result.source_estimate_mm.x() << ", "
              << result.source_estimate_mm.y() << ") mm\n"
              << "Gbest:            " << result.gbest_dbm << " dBm (field maximum "
              << result.field_max_dbm << " dBm)\n"
              << "iterations:       " << result.iterations << "\n"
              << "distance driven:  " << result.distance_mm << " mm (all robots)\n"
              << "wall time:        " << result.wall_s << " s\n";
    if (!result.lost_robots.empty()) {
      std::cout << "lost robots:     ";
      for (auto id : result.lost_robots) std::cout << " " << id;
      std::cout << "\n";
    }
    std::cout << "recording:        " << result.recording.string() << "\n"
              << "pictures:         " << result.trajectories_svg.string() << ", "
              << result.gbest_svg.string() << "\n"
              << "logs:             " << (result.run_dir / "logs").string() << "\n";
    if (!json_out.empty()) {
      std::ofstream out(json_out);
      if (!out) swarm::throw_input_error(json_out, "", "cannot be written");
      out << result.to_json().dump(2) << "\n";
    }
    return result.completed ? 0 : swarm::kExitRuntime;
  });
}
