#pragma once
// Pictures of one run, like the paper's Figs. 3-5: the robots' trajectories over the RSSI field,
// and Gbest per iteration.
#include <filesystem>
#include <optional>
#include <string>

#include "swarm/experiment/runner.hpp"
#include "swarm/field/field.hpp"
#include "swarm/planning/obstacle_map.hpp"
#include "swarm/planning/problem.hpp"

namespace swarm::experiment {

/// Heatmap of the field, one coloured path per robot (circle: start, square: end), the field's
/// maximum as a star. With `obstacles`: the obstacle polygons in grey, each robot's real route
/// (RunTrace::routes: detours and circumnavigations as driven) and its executed position per
/// iteration as a dot outlined in black (small plain dots are waypoints of a detour). Throws
/// std::runtime_error naming the file if it cannot be written. On a floor map (`planning` names
/// the set's problem): the map's walls and furniture, where robot centres stay out (the clearance
/// the runs kept), and the strongest reachable spot as a second star when it is not the field's.
void save_trajectories_svg(const field::Field& field, const RunTrace& trace,
                           const std::string& title, const std::filesystem::path& file,
                           const planning::ObstacleMap* obstacles = nullptr,
                           const planning::PlanningProblem* planning = nullptr,
                           const std::optional<field::StrongestSpot>& strongest = std::nullopt);

/// Gbest (positive dB) against iteration, with the field's maximum as a reference line.
void save_gbest_svg(const field::Field& field, const RunTrace& trace, const std::string& title,
                    const std::filesystem::path& file);

}  // namespace swarm::experiment
