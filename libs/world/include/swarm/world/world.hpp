#pragma once
// The world of a run, shared by every service of it: the field (and so the arena), the robots and
// where they start, the obstacles, the clock, the seed. swarm-launch writes one "world" object into
// every service's configuration, so all of them agree; a service started by hand reads the same
// object from its own --config (defaults: the default map, five robots in a row, no obstacles,
// wall clock).
//
//   "world": {
//     "field": {"type": "default"},          see swarm/field/field_config.hpp
//     "arena": {"min_mm": [0, 0], "max_mm": [8000, 8000]},   optional; must hold the field's bounds
//     "robots": {"count": 5, "radius_mm": 80, "start": "row"} or
//               {"count": 100, "radius_mm": 80, "start": "grid", "gap_mm": 20,
//                "start_area": {"min_mm": [0, 0], "max_mm": [3000, 3000]}} or
//               {"radius_mm": 80, "start": [{"id": 1, "x_mm": 500, "y_mm": 300, "heading_rad": 0},
//               ...]}
//       count 1..1024; "row": evenly across the start area (default: the arena), max(2R, 200 mm)
//       above its lower edge; "grid": spacing 2R + gap_mm, centred in the start area; a layout
//       that cannot hold the robots at >= 2R apart with their bodies in the area is refused.
//     "obstacles": null | "deploy/maps/default-obstacles.json" | {obstacle map object},
//     "clock": {"mode": "wall" | "scaled" | "afap", "scale": 10},
//     "seed": 1
//   }
// The arena is the field's bounds unless "arena" makes it larger (the field is then extended by
// its value at the nearest point of its bounds, see swarm/field/field.hpp).
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "swarm/core/config.hpp"
#include "swarm/field/field.hpp"
#include "swarm/planning/obstacle_map.hpp"

namespace swarm::world {

/// Largest swarm of a world (the PSO engine's kMaxSwarmSize).
inline constexpr int kMaxRobots = 1024;
/// The grid layout's default gap between robots' bodies (spacing 2R + gap).
inline constexpr double kDefaultStartGapMm = 20.0;

enum class ClockMode { kWall, kScaled, kAfap };
std::string to_string(ClockMode m);

struct ClockSettings {
  ClockMode mode = ClockMode::kWall;
  double scale = 1.0;  ///< sim seconds per wall second (Scaled)
};

struct RobotSpec {
  std::uint32_t id = 0;
  Eigen::Vector2d start_mm = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
};

struct World {
  nlohmann::json field_config;  ///< as given, survey paths made absolute
  field::FieldPtr field;
  field::Bounds arena;  ///< = field->bounds()
  std::vector<RobotSpec> robots;
  double robot_radius_mm = 80.0;
  nlohmann::json obstacles_config;  ///< null when there are none; else the map object (inline)
  std::shared_ptr<const planning::ObstacleMap> obstacles;  ///< arena + obstacles (never null)
  ClockSettings clock;
  std::uint64_t seed = 1;

  /// Index of robot `id` in robots, or -1.
  int index_of(std::uint32_t id) const;
  bool in_arena(const Eigen::Vector2d& p_mm) const { return arena.contains(p_mm); }
};

/// Parses a "world" object; relative paths are relative to base_dir. Every problem is an
/// InputError naming file, JSON path and value (robots outside the arena, inside obstacles or
/// overlapping each other among them).
World parse_world(const ConfigNode& node, const std::filesystem::path& base_dir);
/// The world of `config["world"]`, or the default world when the key is absent.
World world_of(const ConfigNode& config, const std::filesystem::path& base_dir);
World default_world();
/// The world as a self-contained JSON object (paths absolute, obstacles inline, starts listed),
/// which parse_world() reads back to the same world.
nlohmann::json world_to_json(const World& world);

}  // namespace swarm::world
