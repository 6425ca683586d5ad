#pragma once
// A planning problem: an obstacle map plus the options of the paper's section IV, validated and
// pre-processed once (Minkowski-expanded obstacles, the free region, graph nodes), then shared by
// every iteration of a run. Cheap to copy (the pre-processed geometry is shared, immutable and
// safe to use from several threads at once).
#include <memory>
#include <string>
#include <vector>

#include "swarm/planning/obstacle_map.hpp"

namespace swarm::planning {

namespace detail {
class Workspace;
}

/// What a robot does when the PSO's next step hits a static obstacle (paper section IV-A).
enum class StaticStrategy {
  kNone,       ///< no PSO strategy: targets in obstacles are moved out, paths routed around
  kStrategy1,  ///< Strategy 1 (Algorithm 1): random direction, length D_j, until clear
  kStrategy2,  ///< Strategy 2 (Bug 1): circumnavigate sampling the field, go to the strongest point
};
std::string to_string(StaticStrategy s);  ///< "none", "strategy1", "strategy2"

struct PlanningOptions {
  StaticStrategy strategy = StaticStrategy::kStrategy1;
  /// true: real robots of radius robot_radius_mm (obstacles expanded by R, Algorithm 2, sequential
  /// moves). false: point robots as in the paper's simulations (Table IV): obstacles are kept at
  /// point_clearance_mm, robots never interact, moves are simultaneous.
  bool collision_avoidance = true;
  double robot_radius_mm = 80.0;  ///< R
  /// Clearance kept from obstacles and arena walls by point robots (so that "touching" and
  /// "entering" stay distinguishable in floating point).
  double point_clearance_mm = 1.0;
  double repulsion_scale = 0.5;  ///< t of Algorithm 2, in (0, 1]
  /// Algorithm 2 repels to 2R + slack so that it terminates in finitely many sweeps (with the
  /// paper's exact 2R the gap only halves each sweep and never closes).
  double arrangement_slack_mm = 1.0;
  /// Algorithm 2 separates end points to at least 2R + gap (the paper: 2R, gap 0). Robots that
  /// stop within a tolerance of their goals need a gap of twice that tolerance, or two of them can
  /// end closer than 2R. Must be below the slack, so that the repulsion still closes it.
  double arrangement_gap_mm = 0.0;
  int arrangement_max_sweeps = 200;  ///< cap on Algorithm 2's while loop (then a fallback)
  int strategy1_max_tries = 100;     ///< cap on Algorithm 1's repeat loop (then a fallback)
  double boundary_sample_spacing_mm = 100.0;  ///< Strategy 2: arc length between samples
  int boundary_max_samples = 2000;  ///< Strategy 2: spacing grows if a boundary needs more
};

class PlanningProblem {
 public:
  /// Validates the options (InputError naming the option and value) and pre-processes the map
  /// (InputError if the obstacles leave no free space for a robot).
  PlanningProblem(ObstacleMap map, PlanningOptions options);
  ~PlanningProblem();
  PlanningProblem(const PlanningProblem&);
  PlanningProblem& operator=(const PlanningProblem&);

  const ObstacleMap& map() const;
  const PlanningOptions& options() const;
  /// Distance every robot centre keeps from obstacles and walls: R with collision avoidance,
  /// point_clearance_mm without.
  double clearance_mm() const;
  /// D_j: diameter (largest vertex-to-vertex distance) of obstacle j expanded by clearance_mm().
  double expanded_diameter_mm(std::size_t obstacle) const;
  /// True when p is at least clearance_mm() from every obstacle and from the arena's boundary; on
  /// a floor map also on the floor region robots start on (a pocket of free cells walled off from
  /// it is out of reach, so not free).
  bool point_is_free(const Eigen::Vector2d& p_mm) const;
  /// The point max_mm along the shortest path among the static obstacles from a toward b: on
  /// the straight segment when it is free, else along the route the planner would drive (to b's
  /// nearest free point when b is not free, to the nearest reachable point when b is walled off);
  /// the path's end when it is shorter. For a search stepping toward a goal (v_max per iteration).
  Eigen::Vector2d step_along_path(const Eigen::Vector2d& a_mm, const Eigen::Vector2d& b_mm,
                                  double max_mm) const;
  /// For each target, how far a robot drives to it from the nearest source: on a floor map the
  /// length of the way through the floor's free space (map::FloorDistances: within 5 % of the
  /// planner's path; +inf for a target off the robots' floor or walled off from every source);
  /// without a floor map the straight line (polygon obstacles are not routed round here).
  std::vector<double> path_distances(const std::vector<Eigen::Vector2d>& sources,
                                     const std::vector<Eigen::Vector2d>& targets) const;
  /// True when every point of segment a-b is (the exact Minkowski test, not a polygon
  /// approximation).
  bool segment_is_free(const Eigen::Vector2d& a_mm, const Eigen::Vector2d& b_mm) const;
  /// Vertices of the expanded obstacles as used for planning (a polygonal superset of the true
  /// Minkowski sum), one ring per obstacle part; for plots.
  std::vector<std::vector<Eigen::Vector2d>> expanded_obstacle_rings() const;

  const detail::Workspace& workspace() const { return *workspace_; }

 private:
  struct State;
  std::shared_ptr<const State> state_;
  const detail::Workspace* workspace_ = nullptr;
};

}  // namespace swarm::planning
