#pragma once
// The one shape of a swarm-* service program. Its main() is
//
//   return swarm::service::service_main<RssiServiceConfig, RssiService>(argc, argv, kProgram);
//
// with kProgram naming the program, its logger, its --help text and its configuration's defaults
// and parser. service_main adds the common options, parses the command line, reads the
// configuration (bad input: one line, exit 2), starts logging (Fast DDS's log forwarded into
// ours), installs the signal handlers, constructs the Service and runs it to its end.
//
// A program with options or subcommands of its own builds its CLI::App itself and calls
// run_service() from guarded_main (swarm-recorder, swarm-dashboard).
//
// A Service is a class with
//   Service(const Config&, const CommonOptions&);  // takes its DDS endpoints; throws on bad setup
//   Summary run();                                 // until its job is done or stop()
//   void stop();                                   // from any thread (and on SIGINT/SIGTERM)
#include <functional>
#include <string>

#include "swarm/core/config.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::service {

template <typename C>
struct ServiceProgram {
  using Config = C;    // (named so that run_service's `adjust` does not take part in deduction)
  std::string name;    ///< "swarm-rssi": the error lines' prefix
  std::string logger;  ///< "rssi": the log lines' name
  std::string description;  ///< the --help text
  std::function<C()> default_config;
  std::function<C(const swarm::ConfigNode&)> parse_config;
};

/// Makes the logger `name` the default, forwards Fast DDS's log into it and installs the
/// SIGINT/SIGTERM handlers: what every service does once its command line is read.
void start_service_logging(const std::string& name, const std::string& level);

/// What service_main does once the command line is read, for a program whose command line holds
/// more than the common options (the recorder's subcommands, the dashboard's --bind): reads the
/// configuration (its defaults without --config), lays `adjust` over it (the program's own
/// options), starts logging, constructs the Service and runs it. Returns what run() returns.
template <typename Service, typename Config>
auto run_service(const ServiceProgram<Config>& program, const CommonOptions& options,
                 const std::function<void(typename ServiceProgram<Config>::Config&)>& adjust = {}) {
  Config config = options.config_file.empty()
                      ? program.default_config()
                      : program.parse_config(swarm::ConfigNode::load_file(options.config_file));
  if (adjust) adjust(config);
  start_service_logging(program.logger, options.log_level);
  Service service(config, options);
  return service.run();
}

/// The command line of a program that takes the common options only: parses it (--help: its text,
/// exit 0), then calls `run` under guarded_main's error rules. Kept out of the template so that a
/// service's main.cpp does not compile CLI11.
int run_common_program(int argc, char** argv, const std::string& name,
                       const std::string& description,
                       const std::function<void(const CommonOptions&)>& run);

template <typename Config, typename Service>
int service_main(int argc, char** argv, const ServiceProgram<Config>& program) {
  return run_common_program(
      argc, argv, program.name, program.description,
      [&](const CommonOptions& options) { run_service<Service>(program, options); });
}

}  // namespace swarm::service
