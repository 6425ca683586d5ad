#include "swarm/service/cli.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <random>

#include "swarm/core/error.hpp"
#include "swarm/core/service_keys.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/service/launcher_watch.hpp"

#ifndef SWARM_VERSION
#define SWARM_VERSION "0.0.0"
#endif
#ifndef SWARM_GIT_REVISION
#define SWARM_GIT_REVISION "unknown"
#endif

namespace swarm::service {

void add_common_options(CLI::App& app, CommonOptions& options) {
  app.add_option("--config", options.config_file, "JSON configuration file (default: built-in)")
      ->option_text("FILE");
  app.add_option("--duration", options.duration_s,
                 "stop cleanly after this many seconds (default: run until SIGINT/SIGTERM)")
      ->option_text("SECONDS")
      ->check(CLI::PositiveNumber);
  app.add_option("--domain", options.domain,
                 "DDS domain id (default: $SWARM_DOMAIN, else the configuration's, else 0)")
      ->option_text("ID")
      ->check(CLI::Range(0, swarm::kMaxDomainId));
  app.add_option("--log-level", options.log_level, "trace, debug, info, warn, error or off")
      ->capture_default_str();
  app.add_option("--dds-profiles", options.dds_profiles,
                 "Fast DDS XML profiles (default: $FASTRTPS_DEFAULT_PROFILES_FILE, else the "
                 "loopback profile deploy/dds/loopback.xml)")
      ->option_text("FILE");
  app.add_option("--run-id", options.run_id, "run identifier stamped on every message")
      ->option_text("ID");
}

int resolve_domain(const CommonOptions& options, int configured) {
  if (options.domain) return *options.domain;
  return swarm::dds::domain_from_env(configured);
}

swarm::dds::ParticipantOptions participant_options(const CommonOptions& options,
                                                   int configured_domain, std::string name) {
  swarm::dds::ParticipantOptions po;
  po.domain_id = resolve_domain(options, configured_domain);
  po.name = std::move(name);
  po.profiles_file = options.dds_profiles;
  return po;
}

std::string resolve_run_id(const CommonOptions& options, const std::string& configured) {
  return !options.run_id.empty() ? options.run_id : configured;
}

int guarded_main(const std::string& program, CLI::App& app,
                 const std::function<int()>& parse_and_run) {
  stop_with_launcher();
  try {
    return parse_and_run();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << program << ": error: " << e.what() << " (see " << program << " --help)\n";
    return kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << program << ": fatal: " << e.what() << "\n";
    return kExitRuntime;
  }
}

std::string make_run_id(const std::string& suffix) {
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  // Two runs started in the same second with the same seed (a sweep, a lab's hosts) must not get
  // the same id: 24 random bits, and swarm-launch also claims the run's folder atomically.
  std::random_device entropy;
  char tag[8];
  std::snprintf(tag, sizeof tag, "%06x", static_cast<unsigned>(entropy() & 0xffffffu));
  std::string id = stamp;
  if (!suffix.empty()) id += "-" + suffix;
  return id + "-" + tag;
}

const char* software_version() { return SWARM_VERSION; }
const char* git_revision() { return SWARM_GIT_REVISION; }

}  // namespace swarm::service
