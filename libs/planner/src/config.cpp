#include "swarm/planner/config.hpp"

#include <filesystem>

#include "swarm/core/error.hpp"
#include "swarm/core/service_keys.hpp"
#include "swarm/planning/options_config.hpp"

namespace swarm::planner {

PlannerConfig default_config() {
  PlannerConfig c;
  c.world = world::default_world();
  c.options.robot_radius_mm = c.world.robot_radius_mm;
  return c;
}

PlannerConfig parse_config(const ConfigNode& root) {
  swarm::reject_unknown_service_keys(
      root, {"strategy", "collision_avoidance", "point_clearance_mm", "repulsion_scale",
             "arrangement_slack_mm", "arrangement_gap_mm", "arrangement_max_sweeps",
             "strategy1_max_tries", "boundary_sample_spacing_mm", "boundary_max_samples",
             "pose_wait_ms", "start_overlap_tolerance_mm", "moves", "seed"});
  PlannerConfig c;
  c.world = world::world_of(root, std::filesystem::path(root.source()).parent_path());
  // The numbers' ranges are the planning library's own (swarm/planning/options_config.hpp).
  c.options.robot_radius_mm = c.world.robot_radius_mm;
  planning::read_planning_options(
      root,
      {"strategy", "collision_avoidance", "point_clearance_mm", "repulsion_scale",
       "arrangement_slack_mm", "arrangement_gap_mm", "arrangement_max_sweeps",
       "strategy1_max_tries", "boundary_sample_spacing_mm", "boundary_max_samples"},
      c.options);
  c.pose_wait_ms = static_cast<int>(root.integer("pose_wait_ms", 1000, 0, 600000));
  c.start_overlap_tolerance_mm = root.number("start_overlap_tolerance_mm", 20.0, 0.0, 1000.0);
  c.moves = root.string("moves", std::string("parallel"), {"parallel", "sequential"}) == "parallel"
                ? planning::SlotRule::kParallel
                : planning::SlotRule::kOnePerTurn;
  c.seed = static_cast<std::uint64_t>(root.integer("seed", 0, 0, INT64_MAX));
  const auto service = swarm::parse_service_keys(root);
  c.domain = service.domain;
  c.run_id = service.run_id;
  return c;
}

}  // namespace swarm::planner
