#pragma once
// JSON formats (docs/planning.md): the obstacle map, the scenario swarm-plan reads, and the plan it
// writes; the planner service uses the same functions. Parsing goes through swarm::ConfigNode, so
// errors name the file, the JSON path and the value.
#include <Eigen/Core>
#include <filesystem>
#include <iosfwd>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "swarm/core/config.hpp"
#include "swarm/planning/plan.hpp"

namespace swarm::planning {

/// The built-in RSSI model swarm-plan samples for Strategy 2: the paper's eq. (1) in dB,
/// value = p0_dbm - 10 * exponent * log10(1 + d_m), d_m the distance to the source in metres.
struct FieldModel {
  Eigen::Vector2d source_mm{2500.0, 2500.0};
  double p0_dbm = -30.0;
  double exponent = 2.0;
  double rssi_dbm(const Eigen::Vector2d& p_mm) const;
};

struct RobotState {
  int id = 0;
  Eigen::Vector2d position_mm = Eigen::Vector2d::Zero();
  Eigen::Vector2d target_mm = Eigen::Vector2d::Zero();
};

struct Scenario {
  std::string source;  ///< file name, for messages
  ObstacleMap map;
  PlanningOptions options;
  std::uint64_t seed = 1;
  std::optional<FieldModel> field;
  std::vector<RobotState> robots;  ///< ids unique
};

/// Reads {"arena": ..., "obstacles": [...]} from a node (a map file or a scenario's top level).
ObstacleMap parse_obstacle_map(const ConfigNode& node);
ObstacleMap load_obstacle_map(const std::filesystem::path& file);
nlohmann::json obstacle_map_to_json(const ObstacleMap& map);

/// A world's "obstacles" (node[key]): a polygon file ("FILE.json"), a floor map ("FILE.yaml",
/// ROS map_server), an inline {"arena", "obstacles"} object, or both kinds together as
/// {"map": "FILE.yaml", "polygons": "FILE.json" | {inline}, "digest": "fnv1a64:..." (optional)}.
/// Relative paths resolve from base_dir; without polygons the arena is `default_arena`, or without
/// one the map's own extent. InputError names file, key and value.
ObstacleMap parse_obstacles(const ConfigNode& parent, std::string_view key,
                            const std::filesystem::path& base_dir,
                            const std::optional<Polygon>& default_arena);
/// A file name parse_obstacles() reads as a floor map (.yaml or .yml) rather than polygons.
bool names_floor_map(const std::filesystem::path& file);
/// What parse_obstacles() reads back to the same obstacles (paths absolute, polygons inline, the
/// map's digest, which parse_obstacles() then checks against the file).
nlohmann::json obstacles_to_json(const ObstacleMap& map);

/// A scenario file; "map_file" (instead of "arena"/"obstacles") is resolved relative to the file:
/// a polygon file, a floor map (.yaml; the arena is then the map's extent) or both as
/// {"map": "FILE.yaml", "polygons": ...} (as a world's "obstacles", see parse_obstacles()).
Scenario load_scenario(const std::filesystem::path& file);
Scenario parse_scenario(const ConfigNode& root, const std::filesystem::path& base_dir);
nlohmann::json scenario_to_json(const Scenario& scenario);

/// The plan as JSON, robots named by id (ids[i] for robot i).
nlohmann::json plan_to_json(const SwarmMoves& plan, const std::vector<int>& ids);
/// Reads a plan written by plan_to_json (ids returned in `ids`); InputError on malformed input.
SwarmMoves plan_from_json(const ConfigNode& root, std::vector<int>& ids);

/// Runs one scenario: plan_iteration with the scenario's seed and field (InputError messages name
/// the scenario file and the robots[i] entry).
SwarmMoves plan_scenario(const Scenario& scenario);

/// swarm-plan's work, without the command line: read the scenario (or only a map), plan, write
/// the plan JSON and optionally an SVG. Throws InputError for bad input, std::runtime_error when an
/// output cannot be written.
struct PlanCommand {
  std::filesystem::path scenario;     ///< empty when only a map is rendered
  std::filesystem::path map;          ///< --map: render this map (needs svg)
  std::filesystem::path out;          ///< plan JSON; empty: standard output
  std::filesystem::path svg;          ///< optional picture
  std::optional<std::uint64_t> seed;  ///< overrides the scenario's seed
  bool compact = false;               ///< one-line JSON
};
void run_plan_command(const PlanCommand& command, std::ostream& stdout_stream);

/// An SVG picture of a map, optionally with robots and a plan (paths, samples, end points).
std::string render_svg(const PlanningProblem& problem, const Scenario* scenario = nullptr,
                       const SwarmMoves* plan = nullptr);

}  // namespace swarm::planning
