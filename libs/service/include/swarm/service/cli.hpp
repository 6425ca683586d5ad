#pragma once
// What every swarm-* program shares at its edge: the common options, and the first tier of the
// error rules (bad input -> one line on stderr, exit 2; run-time failure -> exit 1).
//
// CLI::App is only declared here: CLI11 costs about four seconds of every translation unit that
// includes it, and most includers (every service's DDS shell) need CommonOptions, not a command
// line. The few files that build a command line include <CLI/CLI.hpp> themselves.
#include <functional>
#include <optional>
#include <string>

#include "swarm/dds/participant.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace swarm::service {

struct CommonOptions {
  std::string config_file;           ///< --config FILE ("" = built-in defaults)
  std::optional<double> duration_s;  ///< --duration SECONDS (none = until SIGINT/SIGTERM)
  std::optional<int> domain;         ///< --domain ID (else $SWARM_DOMAIN, else the config, else 0)
  std::string log_level = "info";    ///< --log-level
  std::string
      dds_profiles;  ///< --dds-profiles FILE (else $FASTRTPS_DEFAULT_PROFILES_FILE, else loopback)
  std::string run_id;  ///< --run-id (else the config's, else generated)
};

/// Adds --config, --duration, --domain, --log-level, --dds-profiles, --run-id to `app`.
void add_common_options(CLI::App& app, CommonOptions& options);

/// The domain to use: --domain, then $SWARM_DOMAIN, then `configured`.
int resolve_domain(const CommonOptions& options, int configured);

/// A service's participant: the domain from resolve_domain, the --dds-profiles file, its name.
swarm::dds::ParticipantOptions participant_options(const CommonOptions& options,
                                                   int configured_domain, std::string name);

/// The run id to stamp: --run-id, else `configured` (the configuration's).
std::string resolve_run_id(const CommonOptions& options, const std::string& configured);

/// Runs `parse_and_run` and turns what escapes it into the exit code and one line on stderr:
/// CLI11 help -> 0; CLI11 parse errors and InputError -> 2; anything else -> 1.
/// `parse_and_run` should call app.parse(argc, argv) itself.
int guarded_main(const std::string& program, CLI::App& app,
                 const std::function<int()>& parse_and_run);

/// A run id for this moment: "YYYYmmdd-HHMMSS-<suffix>-<6 random hex digits>".
std::string make_run_id(const std::string& suffix);

/// Project version and the git revision the binary was built from.
const char* software_version();
const char* git_revision();

}  // namespace swarm::service
