#include "swarm/experiment/experiment_file.hpp"

#include <algorithm>
#include <set>

#include "swarm/core/error.hpp"
#include "swarm/experiment/obstacle_mover.hpp"
#include "swarm/field/field_config.hpp"
#include "swarm/field/survey.hpp"
#include "swarm/field/synthetic.hpp"
#include "swarm/map/map_file.hpp"
#include "swarm/planning/options_config.hpp"
#include "swarm/planning/scenario.hpp"
#include "swarm/pso/params_config.hpp"
#include "swarm/world/strongest_spot.hpp"

namespace swarm::experiment {
namespace {

// Robots on a floor map keep the radius of the lab's robots (80 mm) from its walls and furniture.
constexpr double kFloorClearanceMm = 80.0;

std::vector<std::string_view> with_params(std::initializer_list<std::string_view> own) {
  std::vector<std::string_view> keys(own);
  const auto& params = pso::param_keys();
  keys.insert(keys.end(), params.begin(), params.end());
  return keys;
}

// ConfigNode::reject_unknown_keys takes an initializer_list; this checks against a vector.
void reject_unknown(const ConfigNode& node, const std::vector<std::string_view>& known) {
  if (!node.is_object()) node.fail("", "must be an object");
  for (const auto& item : node.json().items()) {
    if (std::find(known.begin(), known.end(), item.key()) != known.end()) continue;
    std::string choices;
    for (auto k : known) {
      if (!choices.empty()) choices += ", ";
      choices += k;
    }
    throw_input_error(node.source(),
                      node.path().empty() ? item.key() : node.path() + "." + item.key(),
                      "unknown field (known: " + choices + ")");
  }
}

PaperRow read_paper(const ConfigNode& node) {
  node.reject_unknown_keys({"avg_gbest", "std_gbest", "avg_iterations", "avg_total_distance_mm"});
  PaperRow row;
  row.avg_gbest = node.number("avg_gbest", std::nullopt, 0.0, 1000.0);
  row.std_gbest = node.number("std_gbest", std::nullopt, 0.0, 1000.0);
  row.avg_iterations = node.number("avg_iterations", std::nullopt, 0.0, 1e9);
  row.avg_total_distance_mm = node.number("avg_total_distance_mm", std::nullopt, 0.0, 1e12);
  return row;
}

// Planning options an experiment may set; the rest are fixed by the paper's simulations
// (point robots: no radius, no Algorithm 2).
void read_planning(const ConfigNode& node, planning::PlanningOptions& o) {
  node.reject_unknown_keys({"point_clearance_mm", "strategy1_max_tries",
                            "boundary_sample_spacing_mm", "boundary_max_samples"});
  planning::read_planning_options(node,
                                  {"point_clearance_mm", "strategy1_max_tries",
                                   "boundary_sample_spacing_mm", "boundary_max_samples"},
                                  o);
}

/// The field's bounds as an arena: a floor map's when no polygons give one.
planning::Polygon field_arena(const field::Field& field) {
  const field::Bounds b = field.bounds();
  return planning::rectangle(b.min_x_mm, b.min_y_mm, b.max_x_mm, b.max_y_mm, "field bounds");
}

/// The map, refused when its arena reaches beyond the field the engine searches.
std::shared_ptr<const planning::ObstacleMap> checked_against_field(
    const ConfigNode& root, std::shared_ptr<const planning::ObstacleMap> map,
    const field::Field& field) {
  // The engine searches the field's bounds; the planner keeps robots in the arena. An arena
  // beyond the field would send robots where the field is not defined.
  const field::Bounds b = field.bounds();
  constexpr double kToleranceMm = 1e-6;
  for (const auto& v : map->arena().vertices_mm) {
    if (v.x() < b.min_x_mm - kToleranceMm || v.x() > b.max_x_mm + kToleranceMm ||
        v.y() < b.min_y_mm - kToleranceMm || v.y() > b.max_y_mm + kToleranceMm) {
      throw_input_error(
          root.source(), "obstacles",
          "the obstacle map's arena must lie within the field's bounds (" + field.describe() + ")",
          "arena vertex [" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + "]");
    }
  }
  return map;
}

std::shared_ptr<const planning::ObstacleMap> read_obstacles(const ConfigNode& root,
                                                            const std::filesystem::path& file,
                                                            const field::Field& field) {
  const nlohmann::json& j = root.json().at("obstacles");
  if (!j.is_string() && !j.is_object()) {
    throw_input_error(root.source(), "obstacles",
                      "must be an obstacle map file name, a floor map (.yaml), {\"map\": ...} or "
                      "an inline obstacle map object",
                      j.dump());
  }
  if (j.is_string()) {
    const std::filesystem::path named = j.get<std::string>();
    const std::filesystem::path resolved = named.is_relative() ? file.parent_path() / named : named;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(resolved, ec)) {
      throw_input_error(root.source(), "obstacles",
                        planning::names_floor_map(named) ? "floor map file not found"
                                                         : "obstacle map file not found",
                        resolved.string());
    }
  }
  auto map = std::make_shared<const planning::ObstacleMap>(
      planning::parse_obstacles(root, "obstacles", file.parent_path(), field_arena(field)));
  return checked_against_field(root, std::move(map), field);
}

/// The set's sensor: the file's, with the set's own keys over it, and --noise over both; null
/// when neither the file, the set nor the command line names one.
std::shared_ptr<const sensor::SensorModel> read_sensor(
    const ConfigNode& set, const std::optional<sensor::SensorConfig>& file_sensor,
    const std::string& noise_override, const field::Field& field,
    const std::filesystem::path& file) {
  std::optional<sensor::SensorConfig> config = file_sensor;
  if (set.has("sensor")) {
    config =
        sensor::parse_sensor_config(set.child("sensor"), config.value_or(sensor::SensorConfig{}));
  }
  if (!noise_override.empty()) {
    if (!config) config = sensor::SensorConfig{};
    sensor::apply_noise_override(*config, noise_override);
  }
  if (!config) return nullptr;
  const std::string prefix = set.has("sensor") ? set.path() + ".sensor" : std::string("sensor");
  const bool from_command_line = !noise_override.empty();
  return std::make_shared<const sensor::SensorModel>(
      *config, field, from_command_line ? std::string("command line") : file.string(),
      from_command_line ? std::string("--noise") : prefix + ".noise_db", prefix + ".model");
}

/// --map FILE.yaml: the floor map alone, its arena the field's bounds.
std::shared_ptr<const planning::ObstacleMap> floor_from_argument(const std::filesystem::path& map,
                                                                 const field::Field& field) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(map, ec)) {
    throw_input_error("--map", "", "floor map file not found", map.string());
  }
  if (!planning::names_floor_map(map)) {
    throw_input_error("--map", "", "must name a map_server YAML file (.yaml)", map.string());
  }
  return std::make_shared<const planning::ObstacleMap>(
      field_arena(field), std::vector<planning::Polygon>{}, map.string(),
      std::make_shared<const map::MapFile>(map::load_map_file(map)));
}

/// A set's obstacle_strategy. On a floor map targets in walls go to the nearest reachable free
/// point (0, the planner's "none") unless the set asks for Strategy 1; Bug 1 walks polygon rings
/// only. With polygon obstacles the set must choose 1 or 2.
int read_obstacle_strategy(const ConfigNode& node, bool on_floor) {
  if (on_floor) {
    const auto strategy = static_cast<int>(node.integer("obstacle_strategy", 0, 0, 2));
    if (strategy == 2) {
      node.fail("obstacle_strategy",
                "2 (Bug 1) walks polygon obstacles only; on a floor map use 0 (nearest "
                "reachable point) or 1 (random step) (got 2)");
    }
    return strategy;
  }
  if (!node.has("obstacle_strategy")) {
    node.fail("obstacle_strategy", "required when the file has obstacles (1 or 2)");
  }
  return static_cast<int>(node.integer("obstacle_strategy", std::nullopt, 1, 2));
}

}  // namespace

MoverFactory movers_for(const ExperimentSet& set) {
  if (!set.planning) return {};
  return obstacle_movers(set.planning, set.rssi_resolution_db);
}

field::FieldPtr field_from_argument(const std::string& argument) {
  if (argument == "default") return field::default_map();
  const std::filesystem::path path(argument);
  if (path.extension() == ".json") {
    const ConfigNode node = ConfigNode::load_file(path);
    return field::field_from_config(node, path.parent_path());
  }
  return field::load_survey(path);
}

ExperimentFile load_experiment(const std::filesystem::path& file,
                               const ExperimentOverrides& overrides) {
  return parse_experiment(ConfigNode::load_file(file), file, overrides);
}

ExperimentFile parse_experiment(const ConfigNode& root, const std::filesystem::path& file,
                                const ExperimentOverrides& overrides) {
  const field::FieldPtr& field_override = overrides.field;
  root.reject_unknown_keys({"title", "field", "runs", "seed", "success_tolerance_db",
                            "rssi_resolution_db", "sensor", "robot_speed_mm_s", "defaults",
                            "obstacles", "planning", "sets"});
  ExperimentFile out;
  out.path = file;
  out.title = root.string("title", file.filename().string());
  if (field_override) {
    out.field = field_override;
  } else if (root.has("field")) {
    out.field = field::field_from_config(root.child("field"), file.parent_path());
  } else {
    out.field = field::default_map();
  }
  if (!overrides.map.empty()) {
    out.obstacles = floor_from_argument(overrides.map, *out.field);
  } else if (root.has("obstacles")) {
    out.obstacles = read_obstacles(root, file, *out.field);
  }
  const bool on_floor = out.obstacles && out.obstacles->floor();
  planning::PlanningOptions file_planning;
  file_planning.collision_avoidance = false;  // point robots, as in the paper's simulations
  // A floor map's walls are real: robots keep their radius from them (still points to each other).
  if (on_floor) file_planning.point_clearance_mm = kFloorClearanceMm;
  if (root.has("planning")) {
    if (!out.obstacles) root.fail("planning", "planning options need the file's \"obstacles\"");
    read_planning(root.child("planning"), file_planning);
  }
  const int runs = static_cast<int>(root.integer("runs", 1000, 1, 100000000));
  const auto seed = static_cast<std::uint64_t>(root.integer("seed", 1, 0, INT64_MAX));
  const double tolerance = root.number("success_tolerance_db", 0.5, 0.0, 1000.0);
  const double resolution = root.number("rssi_resolution_db", 0.0, 0.0, 100.0);
  const double speed = root.number("robot_speed_mm_s", 200.0, 1.0, 10000.0);
  std::optional<sensor::SensorConfig> file_sensor;
  if (root.has("sensor")) file_sensor = sensor::parse_sensor_config(root.child("sensor"));

  std::vector<ConfigNode> layers_tail;
  if (root.has("defaults")) {
    const ConfigNode defaults = root.child("defaults");
    reject_unknown(defaults, with_params({}));
    layers_tail.push_back(defaults);
  }
  const auto sets = root.elements("sets");
  if (sets.empty()) root.fail("sets", "must list at least one set");
  const pso::Box box{{out.field->bounds().min_x_mm, out.field->bounds().min_y_mm},
                     {out.field->bounds().max_x_mm, out.field->bounds().max_y_mm}};
  std::set<int> ids;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const ConfigNode& node = sets[i];
    reject_unknown(node, with_params({"set", "label", "runs", "seed", "success_tolerance_db",
                                      "rssi_resolution_db", "sensor", "robot_speed_mm_s", "paper",
                                      "obstacle_strategy", "planning"}));
    ExperimentSet set;
    set.id = static_cast<int>(node.integer("set", static_cast<std::int64_t>(i + 1), 0, 1000000));
    if (!ids.insert(set.id).second) node.fail("set", "set number used twice in this file");
    std::vector<ConfigNode> layers{node};
    layers.insert(layers.end(), layers_tail.begin(), layers_tail.end());
    set.params = pso::params_from_config(layers, box);
    set.label = node.string("label", pso::describe(set.params));
    set.runs = static_cast<int>(node.integer("runs", runs, 1, 100000000));
    set.seed = static_cast<std::uint64_t>(
        node.integer("seed", static_cast<std::int64_t>(seed), 0, INT64_MAX));
    set.success_tolerance_db = node.number("success_tolerance_db", tolerance, 0.0, 1000.0);
    set.rssi_resolution_db = node.number("rssi_resolution_db", resolution, 0.0, 100.0);
    if (node.has("paper")) set.paper = read_paper(node.child("paper"));
    set.robot_speed_mm_s = node.number("robot_speed_mm_s", speed, 1.0, 10000.0);
    set.sensor = read_sensor(node, file_sensor, overrides.noise, *out.field, file);
    if (!out.obstacles) {
      for (const char* key : {"obstacle_strategy", "planning"}) {
        if (node.has(key)) node.fail(key, "needs obstacles: the file has no \"obstacles\"");
      }
    } else {
      set.obstacle_strategy = read_obstacle_strategy(node, on_floor);
      planning::PlanningOptions options = file_planning;
      if (node.has("planning")) read_planning(node.child("planning"), options);
      options.strategy = set.obstacle_strategy == 0   ? planning::StaticStrategy::kNone
                         : set.obstacle_strategy == 1 ? planning::StaticStrategy::kStrategy1
                                                      : planning::StaticStrategy::kStrategy2;
      set.planning = std::make_shared<const planning::PlanningProblem>(*out.obstacles, options);
      if (on_floor) set.strongest = world::strongest_reachable_spot(*out.field, *set.planning);
    }
    out.sets.push_back(std::move(set));
  }
  return out;
}

}  // namespace swarm::experiment
