#pragma once
// The surrogate's view of a floor with walls from whatever plans paths on it (the planning
// library's PlanningProblem, which this library does not depend on): where a robot can stand, its
// step toward a goal along the path, and how far it drives to each candidate.
#include <memory>

#include "swarm/pso/surrogate.hpp"

namespace swarm::pso {

/// `Plan` has point_is_free(p), step_along_path(a, b, max_mm) and path_distances(sources,
/// targets); the returned functions share it (and may run on several threads at once when it
/// allows that, as PlanningProblem does).
template <class Plan>
SurrogatePlanner::Floor floor_of(std::shared_ptr<const Plan> plan) {
  SurrogatePlanner::Floor floor;
  floor.reachable = [plan](const Eigen::Vector2d& p) { return plan->point_is_free(p); };
  floor.stepper = [plan](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double max_mm) {
    return plan->step_along_path(a, b, max_mm);
  };
  floor.distances = [plan](const std::vector<Eigen::Vector2d>& sources,
                           const std::vector<Eigen::Vector2d>& targets) {
    return plan->path_distances(sources, targets);
  };
  return floor;
}

}  // namespace swarm::pso
