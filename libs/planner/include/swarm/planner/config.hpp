#pragma once
// Configuration of swarm-planner (documented in planner.example.json beside this service).
#include <cstdint>
#include <string>

#include "swarm/core/config.hpp"
#include "swarm/planning/problem.hpp"
#include "swarm/planning/repairs.hpp"
#include "swarm/world/world.hpp"

namespace swarm::planner {

struct PlannerConfig {
  /// strategy, collision_avoidance and the caps of docs/planning.md; robot_radius_mm is always the
  /// world's robots.radius_mm.
  planning::PlanningOptions options;
  /// How long to wait for the first pose of a robot whose target carries no start before
  /// planning it from its world start.
  int pose_wait_ms = 1000;
  /// Starts closer than 2R by at most this much (robots stopped within their arrival tolerance)
  /// are planned with a radius just below half their distance; closer starts hold every robot.
  double start_overlap_tolerance_mm = 20.0;
  /// "moves": how a sequential plan's turns become move slots. kParallel (the default): robots
  /// whose drives keep 2R apart move at once, crossing ones still one after the other; an
  /// iteration then takes about its longest chain of crossing moves. kOnePerTurn ("sequential"):
  /// the paper's one robot at a time. Both drive the same paths to the same end points.
  planning::SlotRule moves = planning::SlotRule::kParallel;
  std::uint64_t seed = 0;  ///< offset mixed into the per-iteration seed (with world.seed)
  int domain = 0;
  std::string run_id;
  world::World world;
};

/// Parses and validates; every bad field is an InputError naming file, field and value.
/// `config` may carry "world" (else the default world).
PlannerConfig parse_config(const ConfigNode& config);
/// Defaults without a file: the default world (no obstacles), strategy 1, collision avoidance.
PlannerConfig default_config();

}  // namespace swarm::planner
