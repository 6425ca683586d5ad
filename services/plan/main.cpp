// swarm-plan: one iteration's obstacle and collision planning (paper section IV) for a scenario
// file; the logic lives in swarm_planning (run_plan_command).
#include <CLI/CLI.hpp>
#include <iostream>

#include "swarm/core/error.hpp"
#include "swarm/planning/scenario.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Plans one PSO iteration among obstacles and robots (strategy 1/2, Algorithm 2, "
      "sequential moves) and writes the plan as JSON. Formats: docs/planning.md."};
  swarm::planning::PlanCommand command;
  std::string scenario, map, out, svg;
  std::uint64_t seed = 0;
  app.add_option("scenario", scenario, "scenario JSON (arena, obstacles, robots, strategy)");
  app.add_option("-o,--out", out, "write the plan here (default: standard output)");
  app.add_option("--svg", svg, "also draw the map, robots and plan as SVG");
  app.add_option("--map", map, "draw only this obstacle map (with --svg; no scenario)");
  auto* seed_option = app.add_option("--seed", seed, "override the scenario's seed");
  app.add_flag("--compact", command.compact, "one-line JSON");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : swarm::kExitBadInput;
  }
  command.scenario = scenario;
  command.map = map;
  command.out = out;
  command.svg = svg;
  if (*seed_option) command.seed = seed;
  try {
    swarm::planning::run_plan_command(command, std::cout);
  } catch (const swarm::InputError& e) {
    std::cerr << "swarm-plan: error: " << e.what() << "\n";
    return swarm::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "swarm-plan: error: " << e.what() << "\n";
    return swarm::kExitRuntime;
  }
  return 0;
}
