// swarm-plan without its command line (services/plan/main.cpp parses that).
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>

#include "swarm/core/config.hpp"
#include "swarm/core/error.hpp"
#include "swarm/planning/scenario.hpp"

namespace swarm::planning {
namespace {

void write_file(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

void run_plan_command(const PlanCommand& command, std::ostream& stdout_stream) {
  if (command.scenario.empty()) {
    if (command.map.empty())
      throw_input_error("swarm-plan", "SCENARIO", "give a scenario file (or --map with --svg)");
    if (command.svg.empty())
      throw_input_error("swarm-plan", "--map", "needs --svg to say where the picture goes");
    // A polygon file or a floor map (.yaml), read as a scenario's map_file is.
    const ConfigNode named = ConfigNode::from_json(
        {{"map_file", std::filesystem::absolute(command.map).string()}}, "--map");
    PlanningOptions options;
    options.strategy = StaticStrategy::kNone;  // Bug 1 has no rings to walk on a floor map
    const PlanningProblem problem(parse_obstacles(named, "map_file", "/", std::nullopt), options);
    write_file(command.svg, render_svg(problem));
    return;
  }
  Scenario scenario = load_scenario(command.scenario);
  if (command.seed) scenario.seed = *command.seed;
  const SwarmMoves plan = plan_scenario(scenario);
  std::vector<int> ids;
  for (const auto& r : scenario.robots) ids.push_back(r.id);
  const nlohmann::json json = plan_to_json(plan, ids);
  const std::string text = command.compact ? json.dump() + "\n" : json.dump(2) + "\n";
  if (command.out.empty()) {
    stdout_stream << text;
  } else {
    write_file(command.out, text);
  }
  if (!command.svg.empty()) {
    const PlanningProblem problem(scenario.map, scenario.options);
    write_file(command.svg, render_svg(problem, &scenario, &plan));
  }
}

}  // namespace swarm::planning
