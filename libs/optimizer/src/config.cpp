#include "swarm/optimizer/config.hpp"

#include <filesystem>

#include "swarm/core/service_keys.hpp"
#include "swarm/pso/params_config.hpp"
#include "swarm/pso/random.hpp"

namespace swarm::optimizer {

std::uint64_t OptimizerConfig::engine_seed() const { return pso::run_seed(world.seed, run_index); }

pso::Box OptimizerConfig::box() const {
  return pso::Box{{world.arena.min_x_mm, world.arena.min_y_mm},
                  {world.arena.max_x_mm, world.arena.max_y_mm}};
}

namespace {

/// The PSO parameters of `pso` (or the defaults of the inertia variant when there is none), with
/// swarm_size taken from the world when the configuration leaves it out.
pso::Params read_params(const ConfigNode* pso_node, const world::World& world,
                        const pso::Box& box) {
  const auto robots = static_cast<std::int64_t>(world.robots.size());
  std::vector<ConfigNode> layers;
  if (pso_node) {
    if (!pso_node->is_object()) pso_node->fail("", "must be an object of PSO parameters");
    // params_from_config checks the keys it knows; anything else is a typo.
    for (const auto& item : pso_node->json().items()) {
      bool known = false;
      for (const auto& k : pso::param_keys()) known = known || k == item.key();
      if (!known) pso_node->fail(item.key(), "unknown key");
    }
    layers.push_back(*pso_node);
  } else {
    layers.push_back(ConfigNode::from_json({{"variant", "inertia"}}, "built-in defaults"));
  }
  // Second layer: the swarm is the world's robots (one particle per robot).
  layers.push_back(ConfigNode::from_json({{"swarm_size", robots}}, "world.robots (count)"));
  pso::Params p = pso::params_from_config(layers, box);
  if (p.swarm_size != robots) {
    (pso_node ? *pso_node : layers.front())
        .fail("swarm_size", "must equal the number of robots in the world (" +
                                std::to_string(robots) + "), or be left out");
  }
  return p;
}

}  // namespace

OptimizerConfig default_config() {
  OptimizerConfig c;
  c.world = world::default_world();
  c.params = read_params(nullptr, c.world, c.box());
  return c;
}

OptimizerConfig parse_config(const swarm::ConfigNode& root) {
  swarm::reject_unknown_service_keys(
      root, {"pso", "barrier_timeout_s", "robot_speed_mm_s", "plan_time_factor", "run_index",
             "exit_when_done", "state_file"});
  OptimizerConfig c;
  const auto base = std::filesystem::path(root.source()).parent_path();
  c.world = world::world_of(root, base);
  if (c.world.robots.empty()) root.fail("world", "has no robots");
  if (root.has("pso")) {
    const ConfigNode pso_node = root.child("pso");
    c.params = read_params(&pso_node, c.world, c.box());
  } else {
    c.params = read_params(nullptr, c.world, c.box());
  }
  c.barrier_timeout_s = root.number("barrier_timeout_s", 30.0, 0.001, 86400.0);
  c.robot_speed_mm_s = root.number("robot_speed_mm_s", 0.0, 0.0, 10000.0);
  c.plan_time_factor = root.number("plan_time_factor", 3.0, 1.0, 100.0);
  c.run_index = static_cast<std::uint64_t>(root.integer("run_index", 0, 0, INT64_MAX));
  c.exit_when_done = root.boolean("exit_when_done", true);
  c.state_file = root.string("state_file", std::string());
  if (!c.state_file.empty() && std::filesystem::path(c.state_file).is_relative()) {
    c.state_file = (base / c.state_file).lexically_normal().string();
  }
  const auto service = swarm::parse_service_keys(root);
  c.domain = service.domain;
  c.run_id = service.run_id;
  return c;
}

}  // namespace swarm::optimizer
