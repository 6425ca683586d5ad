#include "swarm/planning/problem.hpp"

#include <algorithm>
#include <limits>

#include "swarm/core/error.hpp"
#include "swarm/planning/options_config.hpp"
#include "visibility.hpp"
#include "workspace.hpp"

namespace swarm::planning {
namespace {

void validate(const PlanningOptions& o) { check_planning_options(o, "planning options"); }

}  // namespace

std::string to_string(StaticStrategy s) {
  switch (s) {
    case StaticStrategy::kNone:
      return "none";
    case StaticStrategy::kStrategy1:
      return "strategy1";
    case StaticStrategy::kStrategy2:
      return "strategy2";
  }
  return "?";
}

struct PlanningProblem::State {
  ObstacleMap map;
  PlanningOptions options;
  detail::Workspace workspace;
  State(ObstacleMap m, PlanningOptions o, double clearance)
      : map(std::move(m)), options(o), workspace(map, clearance) {}
};

PlanningProblem::PlanningProblem(ObstacleMap map, PlanningOptions options) {
  validate(options);
  if (map.floor() && options.strategy == StaticStrategy::kStrategy2) {
    // Bug 1 walks the boundary rings of polygon obstacles; a map's walls have none yet.
    throw_input_error("planning options", "strategy",
                      "strategy2 (the Bug 1 boundary walk) works on polygon obstacles only; on a "
                      "floor map use none or strategy1",
                      "strategy2");
  }
  const double clearance =
      options.collision_avoidance ? options.robot_radius_mm : options.point_clearance_mm;
  auto state = std::make_shared<const State>(std::move(map), options, clearance);
  workspace_ = &state->workspace;
  state_ = std::move(state);
}

PlanningProblem::~PlanningProblem() = default;
PlanningProblem::PlanningProblem(const PlanningProblem&) = default;
PlanningProblem& PlanningProblem::operator=(const PlanningProblem&) = default;

const ObstacleMap& PlanningProblem::map() const { return state_->map; }
const PlanningOptions& PlanningProblem::options() const { return state_->options; }
double PlanningProblem::clearance_mm() const { return workspace_->clearance(); }

double PlanningProblem::expanded_diameter_mm(std::size_t obstacle) const {
  return workspace_->obstacle(obstacle).diameter;
}

bool PlanningProblem::point_is_free(const Eigen::Vector2d& p_mm) const {
  return workspace_->point_free(p_mm);
}

Eigen::Vector2d PlanningProblem::step_along_path(const Eigen::Vector2d& a_mm,
                                                 const Eigen::Vector2d& b_mm, double max_mm) const {
  std::vector<detail::Vec2> path{a_mm, b_mm};
  if (!workspace_->segment_free(a_mm, b_mm)) {
    const detail::Vec2 goal =
        workspace_->point_free(b_mm) ? b_mm : workspace_->project_to_free(b_mm);
    path = detail::Router(*workspace_).path_or_nearest(a_mm, goal).path;
    if (path.empty()) return a_mm;
  }
  double left = max_mm;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const detail::Vec2 leg = path[i] - path[i - 1];
    const double length = leg.norm();
    if (length >= left)
      return length > 0 ? detail::Vec2(path[i - 1] + leg * (left / length)) : path[i];
    left -= length;
  }
  return path.back();
}

std::vector<double> PlanningProblem::path_distances(
    const std::vector<Eigen::Vector2d>& sources,
    const std::vector<Eigen::Vector2d>& targets) const {
  if (const auto* floor = workspace_->floor_distances()) return floor->from(sources, targets);
  std::vector<double> out(targets.size(), std::numeric_limits<double>::infinity());
  for (std::size_t t = 0; t < targets.size(); ++t) {
    for (const auto& s : sources) out[t] = std::min(out[t], (targets[t] - s).norm());
  }
  return out;
}

bool PlanningProblem::segment_is_free(const Eigen::Vector2d& a_mm,
                                      const Eigen::Vector2d& b_mm) const {
  return workspace_->segment_free(a_mm, b_mm);
}

std::vector<std::vector<Eigen::Vector2d>> PlanningProblem::expanded_obstacle_rings() const {
  std::vector<std::vector<Eigen::Vector2d>> rings;
  for (std::size_t j = 0; j < workspace_->obstacle_count(); ++j) {
    for (const auto& poly : workspace_->obstacle(j).expanded) {
      std::vector<Eigen::Vector2d> ring;
      for (const auto& p : poly.outer()) ring.push_back(detail::to_vec(p));
      rings.push_back(std::move(ring));
    }
  }
  return rings;
}

}  // namespace swarm::planning
