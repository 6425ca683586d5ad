#pragma once
// The page's picture of a run's world, built once per run from the RunConfig topic (which holds
// the resolved world): the arena, the obstacles, the robots' radius (the page draws each obstacle's
// expansion by R as a round-joined outline of width 2R, the exact Minkowski sum) and the field as
// a coarse grid for the heatmap, sampled here with libs/field so the browser gets numbers only.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "swarm/field/field.hpp"

namespace swarm::dashboard {

/// From RunConfig.config_json: {"arena", "obstacles", "robot_radius_mm", "robot_ids", "field"}.
/// "field" is {"cols", "rows", "min_x", "min_y", "step_mm", "min_dbm", "max_dbm", "max_at",
/// "describe", "dbm": [row-major, y up]} with at most `max_cells` cells on the longer side.
/// A configuration without a usable world gives {"error": why} (the page then fits the view to
/// the robots); it never throws.
/// What a run's estimate is judged by: the world's field when the run senses it in simulation,
/// and the spot a search should end at (on a floor map the strongest one a robot can reach).
struct Truth {
  swarm::field::FieldPtr field;  ///< null: the run senses a real floor, nothing to judge by
  swarm::field::StrongestSpot strongest;
  bool reachable = false;  ///< strongest is the strongest reachable spot of a floor map
};
/// With `truth` given, it is filled when the run senses its field in simulation ("sim_sensing" in
/// the configuration).
nlohmann::json world_view(const std::string& config_json, std::size_t max_cells,
                          Truth* truth = nullptr);

}  // namespace swarm::dashboard
