// swarm-launch: runs a search from a launch file and reports its result.
#include <unistd.h>

#include <fstream>
#include <iostream>

#include "swarm/core/error.hpp"
#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/log_bridge.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/launch/domain_claim.hpp"
#include "swarm/launch/lab_run.hpp"
#include "swarm/launch/run.hpp"
#include "swarm/service/cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-launch: starts the services of a launch file (JSON) with their backends, shows their "
      "health while the search runs, stops them all cleanly when it ends (or when one dies that "
      "may "
      "not be restarted), and prints the result: source estimate, Gbest, iterations, distance "
      "driven, wall time, and where the recording and pictures are."};
  std::string file;
  auto* file_opt = app.add_option("launch_file", file, "launch file, e.g. deploy/launch/sim.json");
  std::string manifest_file, host, run_id, secure_dir;
  auto* manifest_opt = app.add_option(
      "--manifest", manifest_file,
      "lab manifest (deploy/lab/*.json): start only --host's part of its launch file; the "
      "optimizer's host starts the search once every other host's services are up");
  manifest_opt->check(CLI::ExistingFile)->excludes(file_opt);
  app.add_option("--host", host, "this host's name in the --manifest")->needs(manifest_opt);
  app.add_option(
      "--run-id", run_id,
      "the run id (with --manifest: the same on every host; default <manifest name>-s<seed>)");
  app.add_option(
      "--secure", secure_dir,
      "secure the whole run with this swarm-security folder (overrides the manifest's "
      "\"security\"); refused, never run unsecured, when a certificate or policy is bad");
  std::string survey;
  app.add_option(
         "--survey", survey,
         "search this measured survey (CSV) instead of the world's field; the arena becomes "
         "the survey's bounds")
      ->check(CLI::ExistingFile);
  std::optional<std::uint64_t> seed;
  app.add_option("--seed", seed, "the run's seed (overrides the launch file's world.seed)");
  std::string json_out;
  app.add_option("--json", json_out, "write the result as JSON to this file");
  std::optional<int> domain;
  app.add_option(
         "--domain", domain,
         "DDS domain id (default: $SWARM_DOMAIN, else the first free one from 100 + pid % 100 "
         "up: not locked by another swarm-launch on this host, no other run's participants "
         "on it); a given domain that another run uses is refused")
      ->check(CLI::Range(0, 232));
  std::optional<int> dashboard_port;
  app.add_option("--dashboard", dashboard_port,
                 "also start swarm-dashboard (a live page of the run) on 127.0.0.1:PORT and print "
                 "its URL; PORT defaults to 8080")
      ->option_text("[PORT]")
      ->expected(0, 1)
      ->default_str("8080")
      ->check(CLI::Range(1, 65535));
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "log level of the launcher and the services")
      ->capture_default_str();

  return swarm::service::guarded_main("swarm-launch", app, [&] {
    app.parse(argc, argv);
    auto log = swarm::make_logger("launch", log_level);
    swarm::dds::forward_fastdds_log(log);
    swarm::launch::LaunchOverrides overrides;
    if (!survey.empty()) overrides.survey = survey;
    overrides.seed = seed;
    if (file.empty() && manifest_file.empty())
      swarm::throw_input_error("command line", "launch_file", "give a launch file or --manifest");
    if (!manifest_file.empty() && host.empty())
      swarm::throw_input_error("command line", "--host", "is required with --manifest");
    swarm::launch::RunOptions options;
    swarm::launch::LaunchFile launch;
    // Bad input is refused before a domain is claimed or probed: nothing starts.
    if (manifest_file.empty()) launch = swarm::launch::load_launch_file(file, overrides);
    // A domain of its own: two searches on one host must never mix (see domain_claim.hpp).
    std::optional<swarm::launch::DomainClaim> claim;
    if (manifest_file.empty()) {
      swarm::launch::DomainRequest request;
      request.requested = domain;
      if (!request.requested && std::getenv("SWARM_DOMAIN"))
        request.requested = swarm::dds::domain_from_env(0);
      request.first_candidate = 100 + getpid() % 100;
      // A secured domain's participants ignore an unsecured probe: the lock alone guards it.
      request.probe = secure_dir.empty();
      claim.emplace(swarm::launch::DomainClaim::claim(request));
      options.domain = claim->domain();
    }
    options.log_level = log_level;
    options.run_id = run_id;
    if (!manifest_file.empty()) {
      const auto manifest = swarm::launch::load_manifest(manifest_file, overrides);
      auto setup = swarm::launch::lab_setup(manifest, host, options);
      for (const auto& [name, value] : setup.env) setenv(name.c_str(), value.c_str(), 1);
      launch = std::move(setup.launch);
      options = std::move(setup.options);
      if (secure_dir.empty()) secure_dir = manifest.security_dir.string();
      if (!secure_dir.empty()) {
        options.dds_profiles = swarm::launch::secure_profiles(secure_dir, options.domain);
        swarm::launch::check_secure_manifest(manifest, secure_dir);
      }
    }
    if (!secure_dir.empty()) {
      if (options.dds_profiles.empty())
        options.dds_profiles = swarm::launch::secure_profiles(secure_dir, options.domain);
      log->info("secured run: every participant with its role's certificate from {}", secure_dir);
    }
    options.dashboard_port = dashboard_port;
    if (dashboard_port) {
      std::cout << "dashboard:        http://127.0.0.1:" << *dashboard_port << "/" << std::endl;
    }
    swarm::Shutdown::install_signal_handlers();
    const auto result = swarm::launch::run_launch(launch, options);

    std::cout << result.summary();
    if (!json_out.empty()) {
      std::ofstream out(json_out);
      if (!out) swarm::throw_input_error(json_out, "", "cannot be written");
      out << result.to_json().dump(2) << "\n";
    }
    return result.completed ? 0 : swarm::kExitRuntime;
  });
}
