// Reading and writing the obstacle map and scenario formats (docs/planning.md).
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "json_points.hpp"
#include "swarm/core/error.hpp"
#include "swarm/map/map_file.hpp"
#include "swarm/planning/options_config.hpp"
#include "swarm/planning/scenario.hpp"

namespace swarm::planning {
namespace {

using detail::point_json;

/// A scenario's points: within the 1e9 mm that its vertices are held to too.
Eigen::Vector2d read_scenario_point(const ConfigNode& parent, std::string_view key) {
  return detail::read_point(parent, key, 1e9);
}

std::vector<Eigen::Vector2d> read_vertices(const ConfigNode& parent, std::string_view key) {
  std::vector<Eigen::Vector2d> out;
  for (const ConfigNode& v : parent.elements(key)) {
    const nlohmann::json& j = v.json();
    if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
      throw_input_error(v.source(), v.path(), "a vertex must be [x, y] in mm", j.dump());
    }
    const Eigen::Vector2d p(j[0].get<double>(), j[1].get<double>());
    if (!p.allFinite() || std::abs(p.x()) > 1e9 || std::abs(p.y()) > 1e9) {
      throw_input_error(v.source(), v.path(), "coordinates must be finite, |x|,|y| <= 1e9 mm",
                        j.dump());
    }
    out.push_back(p);
  }
  return out;
}

nlohmann::json polygon_json(const Polygon& p) {
  nlohmann::json vertices = nlohmann::json::array();
  for (const auto& v : p.vertices_mm) vertices.push_back(point_json(v));
  nlohmann::json out = nlohmann::json::object();
  if (!p.name.empty()) out["name"] = p.name;
  out["vertices_mm"] = vertices;
  return out;
}

}  // namespace

double FieldModel::rssi_dbm(const Eigen::Vector2d& p_mm) const {
  return p0_dbm - 10.0 * exponent * std::log10(1.0 + (p_mm - source_mm).norm() / 1000.0);
}

ObstacleMap parse_obstacle_map(const ConfigNode& node) {
  const ConfigNode arena_node = node.child("arena");
  arena_node.reject_unknown_keys({"min_mm", "max_mm", "vertices_mm", "name"});
  Polygon arena;
  arena.name = arena_node.string("name", std::string("arena"));
  if (arena_node.has("vertices_mm")) {
    if (arena_node.has("min_mm") || arena_node.has("max_mm")) {
      arena_node.fail("vertices_mm", "give either vertices_mm or min_mm/max_mm, not both");
    }
    arena.vertices_mm = read_vertices(arena_node, "vertices_mm");
  } else {
    const Eigen::Vector2d lo = read_scenario_point(arena_node, "min_mm");
    const Eigen::Vector2d hi = read_scenario_point(arena_node, "max_mm");
    if (!(hi.x() > lo.x() && hi.y() > lo.y()))
      arena_node.fail("max_mm", "must exceed min_mm in x and y");
    arena = rectangle(lo.x(), lo.y(), hi.x(), hi.y(), arena.name);
  }
  std::vector<Polygon> obstacles;
  if (node.has("obstacles")) {
    for (const ConfigNode& o : node.elements("obstacles")) {
      o.reject_unknown_keys({"name", "vertices_mm"});
      obstacles.push_back(
          Polygon{o.string("name", std::string()), read_vertices(o, "vertices_mm")});
    }
  }
  return ObstacleMap(std::move(arena), std::move(obstacles), node.source());
}

ObstacleMap load_obstacle_map(const std::filesystem::path& file) {
  const ConfigNode root = ConfigNode::load_file(file);
  root.reject_unknown_keys({"description", "arena", "obstacles"});
  return parse_obstacle_map(root);
}

nlohmann::json obstacle_map_to_json(const ObstacleMap& map) {
  nlohmann::json out = nlohmann::json::object();
  nlohmann::json arena = polygon_json(map.arena());
  arena.erase("name");
  out["arena"] = arena;
  out["obstacles"] = nlohmann::json::array();
  for (const auto& o : map.obstacles()) out["obstacles"].push_back(polygon_json(o));
  return out;
}

bool names_floor_map(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  return ext == ".yaml" || ext == ".yml";
}

namespace {

std::filesystem::path resolved(const std::string& file, const std::filesystem::path& base_dir) {
  std::filesystem::path p = file;
  if (p.is_relative()) p = base_dir / p;
  return std::filesystem::absolute(p).lexically_normal();
}

}  // namespace

ObstacleMap parse_obstacles(const ConfigNode& parent, std::string_view key,
                            const std::filesystem::path& base_dir,
                            const std::optional<Polygon>& default_arena) {
  const nlohmann::json& o = parent.json()[std::string(key)];
  std::shared_ptr<const map::MapFile> floor;
  std::optional<ObstacleMap> polygons;
  auto polygon_file = [&](const std::string& file) {
    return load_obstacle_map(resolved(file, base_dir));
  };
  if (o.is_string()) {
    const std::string file = o.get<std::string>();
    if (names_floor_map(file)) {
      floor = std::make_shared<const map::MapFile>(map::load_map_file(resolved(file, base_dir)));
    } else {
      polygons = polygon_file(file);
    }
  } else if (o.is_object() && o.contains("map")) {
    const ConfigNode node = parent.child(key);
    node.reject_unknown_keys({"map", "digest", "polygons"});
    const std::string file = node.string("map", std::nullopt);
    if (!names_floor_map(file)) node.fail("map", "must name a map_server YAML file (.yaml)");
    floor = std::make_shared<const map::MapFile>(map::load_map_file(resolved(file, base_dir)));
    // A world written by a run names the map's digest: the same file, or a clear refusal.
    if (node.has("digest") && node.string("digest", std::nullopt) != floor->digest) {
      node.fail("digest",
                "the map's files changed since this world was written (now " + floor->digest + ")");
    }
    if (node.has("polygons") && !node.json()["polygons"].is_null()) {
      if (node.json()["polygons"].is_string()) {
        polygons = polygon_file(node.json()["polygons"].get<std::string>());
      } else {
        polygons = parse_obstacle_map(node.child("polygons"));
      }
    }
  } else {
    polygons = parse_obstacle_map(parent.child(key));
  }
  if (!floor) return std::move(*polygons);
  if (!polygons) {
    const Eigen::Vector2d lo = floor->grid.origin_mm(), hi = floor->grid.max_mm();
    Polygon arena = default_arena.value_or(rectangle(lo.x(), lo.y(), hi.x(), hi.y(), "map extent"));
    return ObstacleMap(std::move(arena), {}, parent.source(), std::move(floor));
  }
  return ObstacleMap(polygons->arena(), polygons->obstacles(), polygons->source(),
                     std::move(floor));
}

nlohmann::json obstacles_to_json(const ObstacleMap& map) {
  if (!map.floor()) return obstacle_map_to_json(map);
  return {{"map", map.floor()->yaml_path.string()},
          {"digest", map.floor()->digest},
          {"polygons", obstacle_map_to_json(map)}};
}

Scenario load_scenario(const std::filesystem::path& file) {
  return parse_scenario(ConfigNode::load_file(file), file.parent_path());
}

Scenario parse_scenario(const ConfigNode& root, const std::filesystem::path& base_dir) {
  root.reject_unknown_keys({"description", "map_file", "arena", "obstacles", "robot_radius_mm",
                            "strategy", "collision_avoidance", "repulsion_scale", "seed",
                            "point_clearance_mm", "arrangement_slack_mm", "arrangement_gap_mm",
                            "arrangement_max_sweeps", "strategy1_max_tries",
                            "boundary_sample_spacing_mm", "boundary_max_samples", "field",
                            "robots"});
  std::optional<ObstacleMap> map;
  if (root.has("map_file")) {
    if (root.has("arena") || root.has("obstacles")) {
      root.fail("map_file", "give either map_file or arena/obstacles, not both");
    }
    const nlohmann::json& named = root.json()["map_file"];
    if (!named.is_string() && !(named.is_object() && named.contains("map"))) {
      root.fail(
          "map_file",
          "must name a polygon file, a floor map (.yaml) or {\"map\": ..., \"polygons\": ...}");
    }
    map = parse_obstacles(root, "map_file", base_dir, std::nullopt);
  } else {
    map = parse_obstacle_map(root);
  }
  PlanningOptions o;
  read_planning_options(
      root,
      {"robot_radius_mm", "strategy", "collision_avoidance", "repulsion_scale",
       "point_clearance_mm", "arrangement_slack_mm", "arrangement_gap_mm", "arrangement_max_sweeps",
       "strategy1_max_tries", "boundary_sample_spacing_mm", "boundary_max_samples"},
      o);

  Scenario scenario{root.source(), std::move(*map), o, 1, std::nullopt, {}};
  scenario.seed = static_cast<std::uint64_t>(
      root.integer("seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
  if (root.has("field")) {
    const ConfigNode f = root.child("field");
    f.reject_unknown_keys({"source_mm", "p0_dbm", "exponent"});
    FieldModel model;
    model.source_mm = read_scenario_point(f, "source_mm");
    model.p0_dbm = f.number("p0_dbm", model.p0_dbm, -200.0, 100.0);
    model.exponent = f.number("exponent", model.exponent, 0.0, 10.0);
    scenario.field = model;
  }
  if (o.strategy == StaticStrategy::kStrategy2 && !scenario.field) {
    root.fail("field",
              "strategy2 samples the field along obstacle boundaries: a field is required");
  }
  for (const ConfigNode& r : root.elements("robots")) {
    r.reject_unknown_keys({"id", "position_mm", "target_mm"});
    RobotState robot;
    robot.id = static_cast<int>(r.integer("id", std::nullopt, 0, std::numeric_limits<int>::max()));
    for (const auto& other : scenario.robots) {
      if (other.id == robot.id) r.fail("id", "duplicate robot id");
    }
    robot.position_mm = read_scenario_point(r, "position_mm");
    robot.target_mm = read_scenario_point(r, "target_mm");
    scenario.robots.push_back(robot);
  }
  return scenario;
}

nlohmann::json scenario_to_json(const Scenario& s) {
  // A floor map cannot be inlined: it is named (with its digest) as the scenario's map_file.
  nlohmann::json out = s.map.floor() ? nlohmann::json{{"map_file", obstacles_to_json(s.map)}}
                                     : obstacle_map_to_json(s.map);
  const PlanningOptions& o = s.options;
  out["robot_radius_mm"] = o.robot_radius_mm;
  out["strategy"] = to_string(o.strategy);
  out["collision_avoidance"] = o.collision_avoidance;
  out["repulsion_scale"] = o.repulsion_scale;
  out["point_clearance_mm"] = o.point_clearance_mm;
  out["arrangement_slack_mm"] = o.arrangement_slack_mm;
  out["arrangement_gap_mm"] = o.arrangement_gap_mm;
  out["arrangement_max_sweeps"] = o.arrangement_max_sweeps;
  out["strategy1_max_tries"] = o.strategy1_max_tries;
  out["boundary_sample_spacing_mm"] = o.boundary_sample_spacing_mm;
  out["boundary_max_samples"] = o.boundary_max_samples;
  out["seed"] = s.seed;
  if (s.field) {
    out["field"] = {{"source_mm", point_json(s.field->source_mm)},
                    {"p0_dbm", s.field->p0_dbm},
                    {"exponent", s.field->exponent}};
  }
  out["robots"] = nlohmann::json::array();
  for (const auto& r : s.robots) {
    out["robots"].push_back({{"id", r.id},
                             {"position_mm", point_json(r.position_mm)},
                             {"target_mm", point_json(r.target_mm)}});
  }
  return out;
}

SwarmMoves plan_scenario(const Scenario& scenario) {
  const PlanningProblem problem(scenario.map, scenario.options);
  std::vector<Eigen::Vector2d> current;
  std::vector<Eigen::Vector2d> targets;
  for (const auto& r : scenario.robots) {
    current.push_back(r.position_mm);
    targets.push_back(r.target_mm);
  }
  const FieldModel field = scenario.field.value_or(FieldModel{});
  const Sampler sample = [&field](const Eigen::Vector2d& p) { return field.rssi_dbm(p); };
  Rng rng(scenario.seed);
  try {
    return plan_iteration(problem, current, targets, sample, rng);
  } catch (const InputError& e) {
    // plan_iteration names robots by index, which is their place in the scenario's robots array.
    std::string what = e.what();
    const std::string prefix = "plan_iteration: ";
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    throw InputError(scenario.source + ": " + what);
  }
}

}  // namespace swarm::planning
