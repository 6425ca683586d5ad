#pragma once
// The swarm-experiment command line, as a library function so tests can call it too.
namespace swarm::experiment {

/// Parses the arguments, runs, prints; returns the process exit code (0, 1 run-time failure,
/// 2 bad input). Writes the one-line "swarm-experiment: error: ..." itself.
int run_cli(int argc, char** argv);

}  // namespace swarm::experiment
