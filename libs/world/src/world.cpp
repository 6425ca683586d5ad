#include "swarm/world/world.hpp"

#include <cmath>

#include "swarm/core/error.hpp"
#include "swarm/field/field_config.hpp"
#include "swarm/field/synthetic.hpp"
#include "swarm/planning/scenario.hpp"

namespace swarm::world {

std::string to_string(ClockMode m) {
  switch (m) {
    case ClockMode::Wall: return "wall";
    case ClockMode::Scaled: return "scaled";
    case ClockMode::Afap: return "afap";
  }
  return "wall";
}

int World::index_of(std::uint32_t id) const {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

namespace {

std::vector<RobotSpec> robots_in_a_row(int count, const field::Bounds& arena, double radius) {
  // Along the bottom edge, facing into the arena, like robots lined up before a run.
  std::vector<RobotSpec> robots;
  const double step = arena.width_mm() / (count + 1);
  for (int i = 0; i < count; ++i) {
    RobotSpec r;
    r.id = static_cast<std::uint32_t>(i + 1);
    r.start_mm = {arena.min_x_mm + step * (i + 1), arena.min_y_mm + std::max(2.0 * radius, 200.0)};
    r.heading_rad = M_PI / 2;
    robots.push_back(r);
  }
  return robots;
}

std::shared_ptr<const planning::ObstacleMap> arena_only(const field::Bounds& a) {
  return std::make_shared<planning::ObstacleMap>(
      planning::rectangle(a.min_x_mm, a.min_y_mm, a.max_x_mm, a.max_y_mm, "arena"),
      std::vector<planning::Polygon>{}, "<world>");
}

nlohmann::json absolute_paths(nlohmann::json field, const std::filesystem::path& base_dir) {
  if (field.is_object() && field.contains("file") && field["file"].is_string()) {
    std::filesystem::path p = field["file"].get<std::string>();
    if (p.is_relative()) field["file"] = std::filesystem::absolute(base_dir / p).lexically_normal().string();
  }
  return field;
}

}  // namespace

World default_world() {
  World w;
  w.field_config = {{"type", "default"}};
  w.field = field::default_map();
  w.arena = w.field->bounds();
  w.robots = robots_in_a_row(5, w.arena, w.robot_radius_mm);
  w.obstacles = arena_only(w.arena);
  return w;
}

World parse_world(const ConfigNode& node, const std::filesystem::path& base_dir) {
  node.reject_unknown_keys({"field", "robots", "obstacles", "clock", "seed"});
  World w;
  if (node.has("field")) {
    w.field_config = absolute_paths(node.child("field").json(), base_dir);
    w.field = field::field_from_config(node.child("field"), base_dir);
  } else {
    w.field_config = {{"type", "default"}};
    w.field = field::default_map();
  }
  w.arena = w.field->bounds();
  w.seed = static_cast<std::uint64_t>(node.integer("seed", 1, 0, INT64_MAX));

  if (node.has("clock")) {
    const auto c = node.child("clock");
    c.reject_unknown_keys({"mode", "scale"});
    const std::string mode = c.string("mode", std::string("wall"), {"wall", "scaled", "afap"});
    w.clock.mode = mode == "scaled" ? ClockMode::Scaled : mode == "afap" ? ClockMode::Afap : ClockMode::Wall;
    w.clock.scale = c.number("scale", 1.0, 0.01, 10000.0);
  }

  if (node.has("obstacles") && !node.json()["obstacles"].is_null()) {
    const auto& o = node.json()["obstacles"];
    if (o.is_string()) {
      std::filesystem::path p = o.get<std::string>();
      if (p.is_relative()) p = base_dir / p;
      auto map = planning::load_obstacle_map(p);
      w.obstacles = std::make_shared<planning::ObstacleMap>(std::move(map));
    } else {
      w.obstacles = std::make_shared<planning::ObstacleMap>(planning::parse_obstacle_map(node.child("obstacles")));
    }
    w.obstacles_config = planning::obstacle_map_to_json(*w.obstacles);
  } else {
    w.obstacles = arena_only(w.arena);
  }

  ConfigNode robots = node.has("robots") ? node.child("robots")
                                          : ConfigNode::from_json(nlohmann::json::object(), node.source());
  robots.reject_unknown_keys({"count", "radius_mm", "start"});
  w.robot_radius_mm = robots.number("radius_mm", 80.0, 1.0, 1000.0);
  const bool listed = robots.has("start") && robots.json()["start"].is_array();
  if (listed) {
    if (robots.has("count")) robots.fail("count", "give either count or a start list, not both");
    for (const auto& r : robots.elements("start")) {
      r.reject_unknown_keys({"id", "x_mm", "y_mm", "heading_rad"});
      RobotSpec s;
      s.id = static_cast<std::uint32_t>(r.integer("id", std::nullopt, 1, 65535));
      s.start_mm = {r.number("x_mm", std::nullopt, w.arena.min_x_mm, w.arena.max_x_mm),
                    r.number("y_mm", std::nullopt, w.arena.min_y_mm, w.arena.max_y_mm)};
      s.heading_rad = r.number("heading_rad", 0.0, -2 * M_PI, 2 * M_PI);
      if (w.index_of(s.id) >= 0) r.fail("id", "robot id used twice");
      w.robots.push_back(s);
    }
    if (w.robots.empty()) robots.fail("start", "must list at least one robot");
  } else {
    robots.string("start", std::string("row"), {"row"});
    const int count = static_cast<int>(robots.integer("count", 5, 1, 64));
    w.robots = robots_in_a_row(count, w.arena, w.robot_radius_mm);
  }
  // Two robots cannot start on top of each other.
  for (std::size_t i = 0; i < w.robots.size(); ++i) {
    for (std::size_t j = i + 1; j < w.robots.size(); ++j) {
      if ((w.robots[i].start_mm - w.robots[j].start_mm).norm() < 2 * w.robot_radius_mm) {
        throw_input_error(node.source(), node.path().empty() ? "robots" : node.path() + ".robots",
                          "robots " + std::to_string(w.robots[i].id) + " and " +
                              std::to_string(w.robots[j].id) + " start closer than 2 radii");
      }
    }
  }
  return w;
}

World world_of(const ConfigNode& config, const std::filesystem::path& base_dir) {
  if (!config.has("world")) return default_world();
  return parse_world(config.child("world"), base_dir);
}

nlohmann::json world_to_json(const World& w) {
  nlohmann::json start = nlohmann::json::array();
  for (const auto& r : w.robots) {
    start.push_back({{"id", r.id}, {"x_mm", r.start_mm.x()}, {"y_mm", r.start_mm.y()},
                     {"heading_rad", r.heading_rad}});
  }
  return {{"field", w.field_config},
          {"robots", {{"radius_mm", w.robot_radius_mm}, {"start", start}}},
          {"obstacles", w.obstacles_config},
          {"clock", {{"mode", to_string(w.clock.mode)}, {"scale", w.clock.scale}}},
          {"seed", w.seed}};
}

}  // namespace swarm::world
