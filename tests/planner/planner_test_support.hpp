#pragma once
// Shared helpers of the planner tests: worlds and targets built in code.
#include <string>
#include <utility>
#include <vector>

#include "swarm/core/config.hpp"
#include "swarm/msg/types.hpp"
#include "swarm/planner/config.hpp"

namespace swarm::planner::test {

/// A planner configuration from JSON text (as a --config file would hold it).
inline PlannerConfig config_from(const std::string& json) {
  return parse_config(ConfigNode::parse(json, std::string(SWARM_SOURCE_DIR) + "/test-config.json"));
}

inline swarm::msg::IterationTargets targets(
    std::uint32_t iteration,
    const std::vector<std::pair<std::uint32_t, std::pair<double, double>>>& t) {
  swarm::msg::IterationTargets msg;
  msg.header().run_id("test-run");
  msg.iteration(iteration);
  for (const auto& [id, xy] : t) {
    swarm::msg::RobotTarget target;
    target.robot_id(id);
    target.target().x_mm(xy.first);
    target.target().y_mm(xy.second);
    msg.targets().push_back(target);
  }
  return msg;
}

/// `t` with `starts` carried in its targets (robot id -> where the optimizer says it stands).
inline swarm::msg::IterationTargets with_starts(
    swarm::msg::IterationTargets t,
    const std::vector<std::pair<std::uint32_t, std::pair<double, double>>>& starts) {
  for (auto& target : t.targets()) {
    for (const auto& [id, xy] : starts) {
      if (id != target.robot_id()) continue;
      target.start().x_mm(xy.first);
      target.start().y_mm(xy.second);
      target.has_start(true);
    }
  }
  return t;
}

/// Three robots standing low on the default 5 m x 5 m map, with or without the default obstacles.
inline std::string world_json(bool obstacles, std::uint64_t seed = 7) {
  std::string w = R"("world": {"seed": )" + std::to_string(seed) +
                  R"(, "robots": {"radius_mm": 80, "start": [
      {"id": 1, "x_mm": 1000, "y_mm": 300}, {"id": 2, "x_mm": 2500, "y_mm": 300},
      {"id": 3, "x_mm": 4000, "y_mm": 300}]})";
  if (obstacles) w += R"(, "obstacles": "deploy/maps/default-obstacles.json")";
  return w + "}";
}

}  // namespace swarm::planner::test
