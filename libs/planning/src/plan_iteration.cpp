// plan_iteration: input checks, then the stages in the paper's order: static strategy per robot,
// Algorithm 2 on the end points, then simultaneous or sequential moves.
#include <algorithm>
#include <cmath>

#include "stages.hpp"
#include "swarm/core/error.hpp"
#include "swarm/map/grid_path.hpp"
#include "visibility.hpp"

namespace swarm::planning {

std::string to_string(ChangeReason r) {
  switch (r) {
    case ChangeReason::kClampedToArena:
      return "clamped_to_arena";
    case ChangeReason::kTargetInObstacle:
      return "target_in_obstacle";
    case ChangeReason::kStrategy1RandomStep:
      return "strategy1_random_step";
    case ChangeReason::kStrategy1Fallback:
      return "strategy1_fallback";
    case ChangeReason::kStrategy2BoundaryMax:
      return "strategy2_boundary_max";
    case ChangeReason::kEndPointArranged:
      return "end_point_arranged";
    case ChangeReason::kArrangementFallback:
      return "arrangement_fallback";
    case ChangeReason::kUnreachable:
      return "unreachable";
    case ChangeReason::kStartRepaired:
      return "start_repaired";
  }
  return "?";
}

std::string to_string(StaticDecision d) {
  switch (d) {
    case StaticDecision::kClear:
      return "clear";
    case StaticDecision::kStrategy1:
      return "strategy1";
    case StaticDecision::kStrategy2:
      return "strategy2";
    case StaticDecision::kRouted:
      return "routed";
  }
  return "?";
}

std::string to_string(MoveMode m) {
  return m == MoveMode::kSimultaneous ? "simultaneous" : "sequential";
}

namespace {

using detail::point_text;
using detail::Vec2;

void check_inputs(const PlanningProblem& problem, const std::vector<Vec2>& current,
                  const std::vector<Vec2>& targets) {
  const auto& ws = problem.workspace();
  if (current.size() != targets.size()) {
    throw_input_error("plan_iteration", "targets",
                      "must have one entry per robot (" + std::to_string(current.size()) + ")",
                      std::to_string(targets.size()));
  }
  for (std::size_t i = 0; i < current.size(); ++i) {
    const std::string robot = "robots[" + std::to_string(i) + "]";
    if (!current[i].allFinite()) {
      throw_input_error("plan_iteration", robot + ".position_mm", "must be finite",
                        point_text(current[i]));
    }
    if (!targets[i].allFinite()) {
      throw_input_error("plan_iteration", robot + ".target_mm", "must be finite",
                        point_text(targets[i]));
    }
    if (!ws.inside_arena(current[i])) {
      throw_input_error("plan_iteration", robot + ".position_mm", "is outside the arena",
                        point_text(current[i]));
    }
    const int j = ws.obstacle_containing(current[i]);
    if (j >= 0) {
      throw_input_error("plan_iteration", robot + ".position_mm",
                        "is inside " + problem.map().obstacle_label(static_cast<std::size_t>(j)),
                        point_text(current[i]));
    }
  }
  if (!problem.options().collision_avoidance) return;
  const double two_r = 2.0 * problem.options().robot_radius_mm;
  for (std::size_t p = 0; p < current.size(); ++p) {
    for (std::size_t q = p + 1; q < current.size(); ++q) {
      const double d = (current[p] - current[q]).norm();
      if (d < two_r - detail::Workspace::kToleranceMm) {
        throw_input_error("plan_iteration",
                          "robots[" + std::to_string(p) + "], robots[" + std::to_string(q) + "]",
                          "start closer than 2R = " + std::to_string(two_r) + " mm (overlapping)",
                          std::to_string(d) + " mm");
      }
    }
  }
}

/// The robot's path ends with its whole loop, as Strategy 2 planned it.
bool ends_with_loop(const RobotMove& rp) {
  if (!rp.walk) return false;
  const auto& path = rp.waypoints_mm;
  const std::size_t start = rp.walk_loop_start;
  const auto& loop = rp.walk->loop;
  return start + loop.size() == path.size() &&
         std::equal(loop.begin(), loop.end(), path.begin() + static_cast<std::ptrdiff_t>(start));
}

/// The figures of a robot's move once every stage is done with its path.
void finish(RobotMove& rp) {
  rp.final_target_mm = rp.waypoints_mm.back();
  rp.driven_mm = map::path_length(rp.waypoints_mm);
  rp.target_changed = (rp.final_target_mm - rp.requested_target_mm).norm() > 1e-9;
  // The PSO may only be told the sampled value if the robot really ends at that sample.
  if (rp.final_value_dbm) {
    bool at_sample = false;
    for (const auto& s : rp.boundary_samples) {
      at_sample = at_sample || (s.position_mm - rp.final_target_mm).norm() < 1e-6;
    }
    if (!at_sample) rp.final_value_dbm.reset();
  }
  // A measured walk needs the loop intact at the path's end; a repair that moved the end point
  // leaves the robot there, unmeasured.
  if (rp.leave_measured && !ends_with_loop(rp)) rp.leave_measured = false;
}

}  // namespace

SwarmMoves plan_iteration(const PlanningProblem& problem, const std::vector<Vec2>& current_mm,
                          const std::vector<Vec2>& targets_mm, const Sampler& sample, Rng& rng) {
  check_inputs(problem, current_mm, targets_mm);
  const auto& ws = problem.workspace();
  const PlanningOptions& o = problem.options();
  const std::size_t n = current_mm.size();

  SwarmMoves plan;
  plan.notes = problem.map().repairs();
  plan.robots.resize(n);
  std::vector<char> escape(n, 0);

  // Static stage, robot by robot in index order (the rng is drawn in that order).
  for (std::size_t i = 0; i < n; ++i) {
    RobotMove& rp = plan.robots[i];
    rp.requested_target_mm = targets_mm[i];
    rp.waypoints_mm = {current_mm[i]};
    Vec2 start = current_mm[i];
    if (!ws.point_free(start)) {  // inside the clearance zone (touching an obstacle or a wall)
      start = ws.project_to_free(start);
      rp.waypoints_mm.push_back(start);
      escape[i] = 1;
      rp.changes.push_back({ChangeReason::kStartRepaired,
                            "start " + point_text(current_mm[i]) +
                                " is within the clearance of an obstacle or wall: first leg to " +
                                point_text(start)});
    }
    detail::plan_static_stage(ws, o, start, targets_mm[i], sample, rng, rp);
  }

  if (o.collision_avoidance && n > 1) {
    std::vector<Vec2> ends(n);
    std::vector<Vec2> holds(n);
    for (std::size_t i = 0; i < n; ++i) {
      ends[i] = plan.robots[i].waypoints_mm.back();
      holds[i] = plan.robots[i].waypoints_mm[escape[i] ? 1 : 0];
    }
    const std::vector<Vec2> before = ends;
    const detail::ArrangementResult arranged = detail::arrange_end_points(ws, o, ends, holds, rng);
    plan.arrangement_sweeps = arranged.sweeps;
    if (arranged.fallback) {
      plan.notes.push_back(
          "Algorithm 2 did not separate the end points within " +
          std::to_string(o.arrangement_max_sweeps) + " sweeps: " +
          (arranged.held ? "every robot holds its position" : "greedy placement used"));
    }
    const detail::Router static_router(ws);
    for (std::size_t i = 0; i < n; ++i) {
      if ((ends[i] - before[i]).norm() <= 0.0) continue;
      RobotMove& rp = plan.robots[i];
      const ChangeReason why =
          arranged.fallback ? ChangeReason::kArrangementFallback : ChangeReason::kEndPointArranged;
      rp.changes.push_back({why, "end point moved " + detail::point_text(before[i]) + " -> " +
                                     point_text(ends[i]) + " to keep 2R from the others"});
      rp.final_value_dbm.reset();
      if (arranged.held) {
        rp.waypoints_mm.resize(escape[i] ? 2 : 1);
        continue;
      }
      // A straight step is re-aimed at the new end point; a longer path gets an extra leg.
      Vec2 from = rp.waypoints_mm.back();
      if (rp.waypoints_mm.size() == 2 + static_cast<std::size_t>(escape[i]) &&
          rp.decision != StaticDecision::kStrategy2) {
        rp.waypoints_mm.pop_back();
        from = rp.waypoints_mm.back();
      }
      const detail::Router::Reach leg = static_router.path_or_nearest(from, ends[i]);
      detail::append_path(rp.waypoints_mm, leg.path);
      if (!leg.reached) {
        rp.changes.push_back(
            {ChangeReason::kUnreachable, "arranged end point " + point_text(ends[i]) +
                                             " is not reachable: nearest reachable point " +
                                             point_text(rp.waypoints_mm.back())});
      }
    }
    detail::sequence_moves(ws, o.robot_radius_mm, o.arrangement_gap_mm, escape, plan);
  } else {
    plan.mode = MoveMode::kSimultaneous;
    for (std::size_t i = 0; i < n; ++i) {
      plan.turn_order.push_back(i);
      plan.robots[i].turn_ends = {plan.robots[i].waypoints_mm.size() - 1};
    }
  }

  for (auto& rp : plan.robots) finish(rp);
  return plan;
}

}  // namespace swarm::planning
