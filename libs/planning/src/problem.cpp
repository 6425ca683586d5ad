#include "swarm/planning/problem.hpp"

#include <cmath>
#include <sstream>

#include "swarm/core/error.hpp"
#include "workspace.hpp"

namespace swarm::planning {
namespace {

std::string number_text(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

void check_range(const char* field, double value, double lo, double hi, bool lo_open) {
  const bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!ok) {
    std::ostringstream range;
    range << "must be in " << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
    throw_input_error("planning options", field, range.str(), number_text(value));
  }
}

void validate(const PlanningOptions& o) {
  check_range("robot_radius_mm", o.robot_radius_mm, 0.0, 10000.0, true);
  check_range("point_clearance_mm", o.point_clearance_mm, 0.0, 1000.0, true);
  check_range("repulsion_scale", o.repulsion_scale, 0.0, 1.0, true);
  check_range("arrangement_slack_mm", o.arrangement_slack_mm, 0.0, o.robot_radius_mm, true);
  if (!(o.arrangement_gap_mm >= 0.0 && o.arrangement_gap_mm < o.arrangement_slack_mm)) {
    throw_input_error(
        "planning options", "arrangement_gap_mm",
        "must be in [0, arrangement_slack_mm = " + number_text(o.arrangement_slack_mm) + ")",
        number_text(o.arrangement_gap_mm));
  }
  check_range("arrangement_max_sweeps", o.arrangement_max_sweeps, 1, 1e6, false);
  check_range("strategy1_max_tries", o.strategy1_max_tries, 1, 1e6, false);
  check_range("boundary_sample_spacing_mm", o.boundary_sample_spacing_mm, 0.0, 1e6, true);
  check_range("boundary_max_samples", o.boundary_max_samples, 3, 1e6, false);
}

}  // namespace

std::string to_string(StaticStrategy s) {
  switch (s) {
    case StaticStrategy::kNone:
      return "none";
    case StaticStrategy::kRandomStep:
      return "strategy1";
    case StaticStrategy::kBug1:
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
