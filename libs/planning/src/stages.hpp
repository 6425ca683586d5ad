#pragma once
// The stages of plan_iteration, each in its own file:
//   static_strategies.cpp  per robot: clamp, then Strategy 1 / Strategy 2 / routing ("none")
//   arrangement.cpp        Algorithm 2 over all end points, bounded, with a fallback
//   sequencing.cpp         simultaneous if paths keep 2R apart, else ordered sequential turns
#include <string>
#include <vector>

#include "swarm/planning/plan.hpp"
#include "workspace.hpp"

namespace swarm::planning::detail {

std::string point_text(const Vec2& p);
/// Appends pts to path, skipping a first point equal to path's last and zero-length steps.
void append_path(std::vector<Vec2>& path, const std::vector<Vec2>& pts);

/// Plans robot's static stage from start (exactly free) toward target; appends to
/// plan.waypoints_mm (which already holds the start) and fills decision, changes, samples.
void plan_static_stage(const Workspace& ws, const PlanningOptions& options, const Vec2& start,
                       const Vec2& target, const Sampler& sample, Rng& rng, RobotMove& plan);

struct ArrangementResult {
  int sweeps = 0;
  bool converged = true;  ///< Algorithm 2 alone separated the end points
  bool fallback = false;  ///< greedy placement used
  bool held = false;      ///< even that failed: every robot keeps its start
};
/// Algorithm 2 on `ends` (in place); `holds` are the positions used if everything fails.
ArrangementResult arrange_end_points(const Workspace& ws, const PlanningOptions& options,
                                     std::vector<Vec2>& ends, const std::vector<Vec2>& holds,
                                     Rng& rng);

/// Decides simultaneous vs sequential and, for sequential, the order and the repaired paths.
/// plans[i].waypoints_mm holds robot i's intended polyline (from its start); escape[i] marks a
/// first leg that leaves the clearance zone (not statically free by definition). A blocked turn
/// stops 2R + stop_gap from the standing robots where its path allows (back_off_stop).
void sequence_moves(const Workspace& ws, double robot_radius, double stop_gap,
                    const std::vector<char>& escape, SwarmMoves& plan);

}  // namespace swarm::planning::detail
