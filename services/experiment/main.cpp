// swarm-experiment: runs PSO source-seeking experiment files in process (see docs/experiments.md).
#include "swarm/experiment/cli.hpp"

int main(int argc, char** argv) { return swarm::experiment::run_cli(argc, argv); }
