#include "swarm/launch/command.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "swarm/core/error.hpp"
#include "swarm/core/service_keys.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/launch/lab_run.hpp"

namespace swarm::launch {
namespace {

// A domain of its own: two searches on one host must never mix (see domain_claim.hpp).
DomainClaim claim_domain(const LaunchCommand& c) {
  DomainRequest request;
  request.requested = c.domain;
  if (!request.requested && std::getenv("SWARM_DOMAIN"))
    request.requested = swarm::dds::domain_from_env(0);
  request.first_candidate = 100 + getpid() % 100;
  // A secured domain's participants ignore an unsecured probe: the lock alone guards it.
  request.probe = c.secure_dir.empty();
  return DomainClaim::claim(request);
}

// This host's part of the manifest: its services, the environment every host shares, and the
// security folder (the command line's, else the manifest's). The hosts of a lab share one domain:
// --domain, else $SWARM_DOMAIN, else 0 (no claim or probe: the other hosts' services are meant to
// be on it).
void take_manifest_part(const LaunchCommand& c, const LaunchOverrides& overrides,
                        PreparedRun& run) {
  const auto manifest = load_manifest(c.manifest_file, overrides);
  if (run.secure_dir.empty()) run.secure_dir = manifest.security_dir.string();
  run.options.domain = c.domain ? *c.domain : swarm::dds::domain_from_env(0);
  auto setup = lab_setup(manifest, c.host, run.options, !run.secure_dir.empty());
  // Now, before any participant exists (the secure profiles' checks below start processes).
  for (const auto& [name, value] : setup.env) setenv(name.c_str(), value.c_str(), 1);
  run.env = std::move(setup.env);
  run.launch = std::move(setup.launch);
  run.options = std::move(setup.options);
  if (!run.secure_dir.empty()) {
    check_secure_manifest(manifest, run.secure_dir);
    run.options.dds_profiles = secure_profiles(run.secure_dir, run.options.domain);
  }
}

void write_result(const RunResult& result, const std::string& json_out) {
  std::cout << result.summary();
  if (json_out.empty()) return;
  std::ofstream out(json_out);
  if (!out) swarm::throw_input_error(json_out, "", "cannot be written");
  out << result.to_json().dump(2) << "\n";
}

}  // namespace

void add_launch_options(CLI::App& app, LaunchCommand& c) {
  auto* file_opt =
      app.add_option("launch_file", c.file, "launch file, e.g. deploy/launch/sim.json");
  auto* manifest_opt = app.add_option(
      "--manifest", c.manifest_file,
      "lab manifest (deploy/lab/*.json): start only --host's part of its launch file; the "
      "optimizer's host starts the search once every other host's services are up");
  manifest_opt->check(CLI::ExistingFile)->excludes(file_opt);
  app.add_option("--host", c.host, "this host's name in the --manifest")->needs(manifest_opt);
  app.add_option(
      "--run-id", c.run_id,
      "the run id (default: <date>-<time>-<name>-s<seed>-<random>; with --manifest of several "
      "hosts: required, the same on every host and new for each run)");
  app.add_option(
      "--secure", c.secure_dir,
      "secure the whole run with this swarm-security folder (overrides the manifest's "
      "\"security\"); refused, never run unsecured, when a certificate or policy is bad");
  app.add_option(
         "--survey", c.survey,
         "search this measured survey (CSV) instead of the world's field; the arena becomes "
         "the survey's bounds")
      ->check(CLI::ExistingFile);
  app.add_option(
         "--map", c.map,
         "put the run on this floor map (ROS map_server YAML + PGM): its walls and furniture "
         "are obstacles, robots start on its free floor; with --survey, the survey's floor")
      ->check(CLI::ExistingFile);
  app.add_option("--seed", c.seed, "the run's seed (overrides the launch file's world.seed)");
  app.add_option("--noise", c.noise,
                 "the sim rssi sensor's noise per reading for this run: dB (standard deviation) or "
                 "\"auto\" (the survey's own within-spot figure); overrides the rssi service's "
                 "sensor.noise_db");
  app.add_option("--json", c.json_out, "write the result as JSON to this file");
  app.add_option(
         "--domain", c.domain,
         "DDS domain id (default: $SWARM_DOMAIN, else the first free one from 100 + pid % 100 "
         "up: not locked by another swarm-launch on this host, no other run's participants "
         "on it); a given domain that another run uses is refused")
      ->check(CLI::Range(0, swarm::kMaxDomainId));
  app.add_option("--dashboard", c.dashboard_port,
                 "also start swarm-dashboard (a live page of the run) on 127.0.0.1:PORT and print "
                 "its URL; PORT defaults to 8080")
      ->option_text("[PORT]")
      ->expected(0, 1)
      ->default_str("8080")
      ->check(CLI::Range(1, 65535));
  app.add_option("--log-level", c.log_level, "log level of the launcher and the services")
      ->capture_default_str();
  // Internal (no group: hidden from --help): verify_secure_profiles runs one of these per role.
  app.add_option(kCheckProfileOption, c.check_profile)->group("");
}

PreparedRun prepare_run(const LaunchCommand& c) {
  LaunchOverrides overrides;
  if (!c.survey.empty()) overrides.survey = c.survey;
  if (!c.map.empty()) overrides.map = c.map;
  overrides.seed = c.seed;
  overrides.noise = c.noise;
  if (c.file.empty() && c.manifest_file.empty())
    swarm::throw_input_error("command line", "launch_file", "give a launch file or --manifest");
  if (!c.manifest_file.empty() && c.host.empty())
    swarm::throw_input_error("command line", "--host", "is required with --manifest");
  PreparedRun run;
  run.secure_dir = c.secure_dir;
  // Bad input is refused before a domain is claimed or probed: nothing starts.
  if (c.manifest_file.empty()) {
    run.launch = load_launch_file(c.file, overrides);
    run.claim.emplace(claim_domain(c));
    run.options.domain = run.claim->domain();
  }
  run.options.log_level = c.log_level;
  run.options.run_id = c.run_id;
  if (!c.manifest_file.empty()) take_manifest_part(c, overrides, run);
  if (!run.secure_dir.empty()) {
    if (run.options.dds_profiles.empty())
      run.options.dds_profiles = secure_profiles(run.secure_dir, run.options.domain);
    run.options.secured = true;
    // Fail closed before anything starts: each role's profile must make a secured participant.
    verify_secure_profiles(run.options.dds_profiles, run.options.domain);
    spdlog::info("secured run: every participant with its role's certificate from {}",
                 run.secure_dir);
  }
  run.options.dashboard_port = c.dashboard_port;
  return run;
}

int run_command(const LaunchCommand& c) {
  if (!c.check_profile.empty()) {
    check_secure_profile(c.check_profile, c.domain.value_or(0));
    return 0;
  }
  auto run = prepare_run(c);
  if (c.dashboard_port) {
    std::cout << "dashboard:        http://127.0.0.1:" << *c.dashboard_port << "/" << std::endl;
  }
  swarm::Shutdown::install_signal_handlers();
  const auto result = run_launch(run.launch, run.options);
  write_result(result, c.json_out);
  return result.completed ? 0 : swarm::kExitRuntime;
}

}  // namespace swarm::launch
