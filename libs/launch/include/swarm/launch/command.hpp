#pragma once
// swarm-launch's command line and what it makes of it, apart from main(): the options, and the
// preparation of a run (launch file or this host's part of a manifest, the domain claim, a secured
// run's profiles checked) that refuses bad input before anything starts. run_command() then runs
// it and prints the result.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "swarm/launch/domain_claim.hpp"
#include "swarm/launch/launch_file.hpp"
#include "swarm/launch/run.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::launch {

/// What the command line asks for.
struct LaunchCommand {
  std::string file, manifest_file, host, run_id, secure_dir, survey, map, json_out, noise;
  std::string
      check_profile;  ///< internal: only check that this profile makes a secured participant
  std::optional<std::uint64_t> seed;
  std::optional<int> domain, dashboard_port;
  std::string log_level = "info";
};

/// swarm-launch's options, into `command`.
void add_launch_options(CLI::App& app, LaunchCommand& command);

/// A run ready to start: what to launch, how, and the domain it holds while it runs.
struct PreparedRun {
  LaunchFile launch;
  RunOptions options;
  std::optional<DomainClaim> claim;  ///< a launch file's own domain (none for a manifest's part)
  /// A manifest's settings that every participant of the host must see: prepare_run has set them
  /// in this process's environment (the services it starts inherit them).
  std::vector<std::pair<std::string, std::string>> env;
  std::string secure_dir;  ///< "" for an unsecured run
};

/// Reads and checks everything the command names, in an order that starts nothing on bad input:
/// the launch file (or the manifest and this host's part of it) before a domain is claimed or
/// probed, a secured run's profiles each tried before any service starts. InputError naming the
/// file, option or value otherwise.
PreparedRun prepare_run(const LaunchCommand& command);

/// Runs `command` (prepare_run, then run_launch) and prints the result (and writes --json).
/// Returns the exit code: 0 when the search completed, kExitRuntime when it did not.
int run_command(const LaunchCommand& command);

}  // namespace swarm::launch
