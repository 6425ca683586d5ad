#include "swarm/planner/iteration_planner.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>

#include "swarm/core/error.hpp"
#include "swarm/core/random.hpp"
#include "swarm/map/grid_path.hpp"
#include "swarm/planning/repairs.hpp"

namespace swarm::planner {
namespace {

using Vec2 = Eigen::Vector2d;

using swarm::core::splitmix64;

swarm::msg::Point2 point(const Vec2& p) {
  swarm::msg::Point2 q;
  q.x_mm(p.x());
  q.y_mm(p.y());
  return q;
}

std::string text(const Vec2& p) { return fmt::format("({:.1f}, {:.1f})", p.x(), p.y()); }

std::string fit_reason(std::string s) {
  constexpr std::size_t kMax = 255;  // string<256> in the IDL
  if (s.size() > kMax) s = s.substr(0, kMax - 3) + "...";
  return s;
}

Vec2 clamp_to(const field::Bounds& b, const Vec2& p) {
  return {std::clamp(p.x(), b.min_x_mm, b.max_x_mm), std::clamp(p.y(), b.min_y_mm, b.max_y_mm)};
}

/// Where the optimizer says the robot starts this move, when the target says so.
std::optional<Vec2> start_of(const swarm::msg::RobotTarget& t) {
  const Vec2 start(t.start().x_mm(), t.start().y_mm());
  if (!t.has_start() || !start.allFinite()) return std::nullopt;
  return start;
}

/// A robot's latest pose (clamped into the arena), else its world start, else nothing.
std::optional<Vec2> pose_of(const world::World& w, const Positions& poses, std::uint32_t id) {
  const auto it = poses.find(id);
  if (it != poses.end() && it->second.allFinite()) return clamp_to(w.arena, it->second);
  const int index = w.index_of(id);
  if (index >= 0) return w.robots[static_cast<std::size_t>(index)].start_mm;
  return std::nullopt;
}

/// One robot's row while planning: what was asked, where it is, and what it gets.
struct Entry {
  std::uint32_t robot_id = 0;
  Vec2 requested = Vec2::Zero();
  Vec2 current = Vec2::Zero();
  bool held = false;           // rejected: keeps its position
  std::string held_reason;     // "rejected: ..."
  std::size_t plan_index = 0;  // index into the plan_iteration inputs
};

swarm::msg::RobotPlan hold_plan(const Entry& e, const std::string& reason) {
  swarm::msg::RobotPlan p;
  p.robot_id(e.robot_id);
  p.requested(point(e.requested));
  p.goal(point(e.current));
  p.waypoints({point(e.current)});
  p.move_slot(0);
  p.decision(swarm::msg::DECISION_DIRECT);
  p.reason(fit_reason(reason));
  p.path_length_mm(0.0);
  return p;
}

swarm::msg::RobotPlan moving_plan(const Entry& e, const std::vector<Vec2>& waypoints,
                                  swarm::msg::PlanDecision decision, const std::string& reason) {
  swarm::msg::RobotPlan p;
  p.robot_id(e.robot_id);
  p.requested(point(e.requested));
  p.goal(point(waypoints.back()));
  std::vector<swarm::msg::Point2> w;
  for (const auto& q : waypoints) w.push_back(point(q));
  p.waypoints(std::move(w));
  p.move_slot(0);
  p.decision(decision);
  p.reason(fit_reason(reason));
  p.path_length_mm(swarm::map::path_length(waypoints));
  return p;
}

/// The targets as rows: one per robot (a second target dropped), each starting where its target
/// says, else at its pose; a target that cannot be followed holds its robot.
std::vector<Entry> rows_of(const world::World& w, const swarm::msg::IterationTargets& targets,
                           const Positions& poses, PlanOutcome& out) {
  auto reject = [&](std::string line) {
    ++out.rejected;
    out.problems.push_back(fmt::format("iteration {}: {}", targets.iteration(), line));
  };
  std::vector<Entry> entries;
  std::set<std::uint32_t> seen;
  for (const auto& t : targets.targets()) {
    Entry e;
    e.robot_id = t.robot_id();
    e.requested = {t.target().x_mm(), t.target().y_mm()};
    if (!seen.insert(e.robot_id).second) {
      reject(fmt::format("robot {}: second target in one iteration dropped", e.robot_id));
      continue;
    }
    const auto start = start_of(t);
    const auto current =
        start ? std::optional<Vec2>(clamp_to(w.arena, *start)) : pose_of(w, poses, e.robot_id);
    if (!current) {
      reject(fmt::format("robot {}: not in the world and never seen: target dropped", e.robot_id));
      continue;
    }
    e.current = *current;
    if (w.index_of(e.robot_id) < 0) {
      e.held = true;
      e.held_reason = fmt::format("rejected: robot {} is not in the world", e.robot_id);
    } else if (!e.requested.allFinite()) {
      e.held = true;
      e.held_reason = "rejected: target is not finite";
    } else if (!w.in_arena(e.requested)) {
      e.held = true;
      e.held_reason = "rejected: target " + text(e.requested) + " is outside the arena";
    }
    if (e.held) reject(fmt::format("robot {}: {}", e.robot_id, e.held_reason));
    entries.push_back(std::move(e));
  }
  return entries;
}

/// plan_iteration's inputs: the world's robots among the rows, then, with collision avoidance,
/// the world's robots without a target, standing still (they are obstacles).
struct SwarmInput {
  std::vector<Vec2> current, goal;
  std::vector<int> entry_of;       // input index -> row index, -1 for a robot without a target
  std::vector<std::uint32_t> ids;  // input index -> robot id
  std::vector<char> standing;      // input index -> does not move (no target, or held)
};

SwarmInput swarm_input(const PlannerConfig& config, std::vector<Entry>& entries,
                       const Positions& poses) {
  const world::World& w = config.world;
  SwarmInput in;
  auto add = [&](std::uint32_t id, const Vec2& current, const Vec2& goal, int entry, bool stands) {
    in.current.push_back(current);
    in.goal.push_back(goal);
    in.entry_of.push_back(entry);
    in.ids.push_back(id);
    in.standing.push_back(stands ? 1 : 0);
  };
  std::set<std::uint32_t> targeted;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    Entry& e = entries[i];
    targeted.insert(e.robot_id);
    if (w.index_of(e.robot_id) < 0) continue;  // not in the world: held outside planning
    e.plan_index = in.current.size();
    add(e.robot_id, e.current, e.held ? e.current : e.requested, static_cast<int>(i), e.held);
  }
  if (config.options.collision_avoidance) {
    for (const auto& r : w.robots) {
      if (targeted.count(r.id)) continue;
      const Vec2 at = *pose_of(w, poses, r.id);
      add(r.id, at, at, -1, true);
    }
  }
  return in;
}

/// The paths of the robots that move after robot k (sequential) or with it (simultaneous): a
/// measured walk may only end where it keeps 2R from them.
std::vector<const std::vector<Vec2>*> later_movers(const planning::StandingClearPlan& clear,
                                                   const planning::SingleTurnPlan& turns,
                                                   std::size_t k) {
  std::vector<const std::vector<Vec2>*> paths;
  const bool sequential = clear.plan.mode == planning::MoveMode::kSequential;
  for (std::size_t j = 0; j < turns.drive.size(); ++j) {
    if (j == k || turns.slot[j] == 0) continue;  // itself, or standing
    if (!sequential || turns.slot[j] > turns.slot[k]) paths.push_back(&turns.drive[j]);
  }
  return paths;
}

/// Strategy 2 on the robot's own sensor: the loop the path ends with, and the sample points the
/// robot may leave at (plan_iteration was given no field, so the rssi service measures them).
void add_walk(const planning::RobotMove& rp, const std::vector<const std::vector<Vec2>*>& later,
              double clearance_mm, swarm::msg::RobotPlan& msg) {
  const auto& path = msg.waypoints();
  if (!rp.leave_measured || !rp.walk || path.size() < rp.walk->loop.size()) return;
  const std::size_t start = path.size() - rp.walk->loop.size();
  for (std::size_t i = 0; i < rp.walk->loop.size(); ++i) {
    const auto& w = path[start + i];
    if (w.x_mm() != rp.walk->loop[i].x() || w.y_mm() != rp.walk->loop[i].y()) return;
  }
  // Without collision avoidance the clearance is 0, and every sample point stays.
  const planning::LoopWalk walk = planning::leave_points_clear_of(*rp.walk, later, clearance_mm);
  std::vector<swarm::msg::Point2> samples;
  for (const auto& p : walk.sample_points) samples.push_back(point(p));
  msg.sample_points(std::move(samples));
  msg.sample_arcs_mm(walk.sample_arcs_mm);
  msg.loop_start(static_cast<std::uint32_t>(start));
  msg.loop_length_mm(walk.length_mm);
}

/// Every row holds where it stands (planning failed as a whole).
std::vector<swarm::msg::RobotPlan> all_held(const std::vector<Entry>& entries,
                                            const std::string& reason) {
  std::vector<swarm::msg::RobotPlan> plans;
  for (const auto& e : entries) plans.push_back(hold_plan(e, e.held ? e.held_reason : reason));
  return plans;
}

/// The rows as message plans: the paths of the planned swarm, with the planner's repairs said in
/// each reason.
std::vector<swarm::msg::RobotPlan> robot_plans(const world::World& w,
                                               const std::vector<Entry>& entries,
                                               const planning::StandingClearPlan& clear,
                                               const planning::SingleTurnPlan& turns,
                                               double clearance_mm, PlanOutcome& out) {
  const auto& plan = clear.plan;
  const bool sequential = plan.mode == planning::MoveMode::kSequential;
  const std::uint32_t iteration = out.message.iteration();
  std::vector<swarm::msg::RobotPlan> plans;
  for (const auto& e : entries) {
    if (e.held) {
      if (w.index_of(e.robot_id) >= 0 &&
          (plan.robots[e.plan_index].final_target_mm - e.current).norm() > 1.0) {
        out.notes.push_back(fmt::format(
            "iteration {}: robot {} holds although the arrangement moved its end point to {}",
            iteration, e.robot_id, text(plan.robots[e.plan_index].final_target_mm)));
      }
      plans.push_back(hold_plan(e, e.held_reason));
      continue;
    }
    const std::size_t k = e.plan_index;
    const auto& rp = plan.robots[k];
    bool inside = true;
    for (const auto& p : turns.drive[k]) inside = inside && w.in_arena(p);
    if (!inside) {  // a map whose arena is larger than the field's: never leave the field
      ++out.rejected;
      out.problems.push_back(fmt::format("iteration {}: robot {}: plan leaves the arena: holds",
                                         iteration, e.robot_id));
      plans.push_back(hold_plan(e, "rejected: plan leaves the arena"));
      continue;
    }
    std::string reason = reason_of(rp);
    for (const auto* more : {&clear.pushed[k], &turns.dropped[k]}) {
      if (!more->empty()) reason = reason.empty() ? *more : reason + "; " + *more;
    }
    auto decision = decision_of(rp, sequential);
    if (!clear.pushed[k].empty() && decision == swarm::msg::DECISION_DIRECT)
      decision = swarm::msg::DECISION_REPELLED;
    auto msg = moving_plan(e, turns.drive[k], decision, reason);
    msg.move_slot(turns.slot[k]);
    if (turns.dropped[k].empty()) add_walk(rp, later_movers(clear, turns, k), clearance_mm, msg);
    plans.push_back(std::move(msg));
  }
  return plans;
}

}  // namespace

swarm::msg::PlanDecision decision_of(const planning::RobotMove& plan, bool sequential) {
  using planning::ChangeReason;
  auto has = [&](ChangeReason r) {
    for (const auto& c : plan.changes) {
      if (c.reason == r) return true;
    }
    return false;
  };
  if (has(ChangeReason::kUnreachable)) return swarm::msg::DECISION_UNREACHABLE;
  if (plan.decision == planning::StaticDecision::kStrategy1)
    return swarm::msg::DECISION_RANDOM_STEP;
  if (plan.decision == planning::StaticDecision::kStrategy2)
    return swarm::msg::DECISION_CIRCUMNAVIGATE;
  if (has(ChangeReason::kEndPointArranged) || has(ChangeReason::kArrangementFallback)) {
    return swarm::msg::DECISION_REPELLED;
  }
  if (plan.decision == planning::StaticDecision::kRouted) return swarm::msg::DECISION_DETOUR;
  // A sequential mover whose path bends went round a stationary robot.
  const std::size_t straight = has(ChangeReason::kStartRepaired) ? 3 : 2;
  if (sequential && plan.waypoints_mm.size() > straight) return swarm::msg::DECISION_DETOUR;
  return swarm::msg::DECISION_DIRECT;
}

std::string reason_of(const planning::RobotMove& plan) {
  std::string s;
  for (const auto& c : plan.changes) {
    if (!s.empty()) s += "; ";
    s += planning::to_string(c.reason) + ": " + c.text;
  }
  return fit_reason(s);
}

IterationPlanner::IterationPlanner(PlannerConfig config)
    : config_(std::move(config)), problem_(*config_.world.obstacles, config_.options) {
  pass_through_ =
      !config_.options.collision_avoidance && config_.world.obstacles->obstacles().empty();
}

std::uint64_t IterationPlanner::iteration_seed(std::uint32_t iteration) const {
  return splitmix64(splitmix64(config_.world.seed ^ splitmix64(config_.seed)) ^ iteration);
}

PlanOutcome IterationPlanner::plan(const swarm::msg::IterationTargets& targets,
                                   const Positions& poses) const {
  const world::World& w = config_.world;
  PlanOutcome out;
  out.message.iteration(targets.iteration());
  out.message.sequential(false);
  std::vector<Entry> entries = rows_of(w, targets, poses, out);
  auto fail = [&](const std::string& problem, const std::string& reason) {
    out.fallback = true;
    ++out.rejected;
    out.problems.push_back(fmt::format("iteration {}: {}", targets.iteration(), problem));
    out.message.sequential(false);
    out.message.plans(all_held(entries, "rejected: " + reason));
    return out;
  };

  // The paper's simulations: point robots on an empty floor go straight to their targets.
  if (pass_through_) {
    std::vector<swarm::msg::RobotPlan> plans;
    for (const auto& e : entries) {
      plans.push_back(
          e.held ? hold_plan(e, e.held_reason)
                 : moving_plan(e, {e.current, e.requested}, swarm::msg::DECISION_DIRECT, ""));
    }
    out.message.plans(std::move(plans));
    return out;
  }

  const SwarmInput in = swarm_input(config_, entries, poses);
  std::optional<planning::PlanningProblem> relaxed;
  if (const auto overlap = planning::relax_overlapping_starts(config_.options, in.current,
                                                              config_.start_overlap_tolerance_mm)) {
    relaxed.emplace(*w.obstacles, overlap->options);
    out.problems.push_back(fmt::format(
        "iteration {}: robots {} and {} start {:.1f} mm apart, closer than 2R = {:.0f} mm: "
        "planned with R = {:.2f} mm",
        targets.iteration(), in.ids[overlap->a], in.ids[overlap->b], overlap->distance_mm,
        2.0 * config_.options.robot_radius_mm, overlap->options.robot_radius_mm));
  }
  const planning::PlanningProblem& problem = relaxed ? *relaxed : problem_;
  planning::StandingClearPlan clear;
  try {
    // No sampler: Strategy 2's robots measure on their walk (the planner never reads the field).
    clear =
        planning::plan_clear_of_standing(problem, config_.options, in.current, in.goal, in.standing,
                                         planning::Sampler{}, iteration_seed(targets.iteration()));
  } catch (const std::exception& e) {
    return fail(std::string("planning failed, every robot holds: ") + e.what(),
                std::string("planning failed: ") + e.what());
  }
  if (!clear.failure.empty()) {
    return fail(
        "no plan keeps clear of the standing robots (" + clear.failure + "): every robot holds",
        "no plan keeps clear of the standing robots");
  }

  std::vector<char> moves(in.standing.size());
  for (std::size_t k = 0; k < moves.size(); ++k) moves[k] = in.standing[k] ? 0 : 1;
  const double two_r = 2.0 * problem.options().robot_radius_mm - 1e-6;
  const auto turns = planning::one_turn_per_robot(clear.plan, moves, two_r, config_.moves);
  if (turns.blocking) {
    return fail(fmt::format("sequential plan needs a second turn of robot {} that a plan message "
                            "cannot express: every robot holds",
                            in.ids[*turns.blocking]),
                "sequential plan needs a second turn (one move slot per robot)");
  }
  const double leave_clearance = config_.options.collision_avoidance ? two_r : 0.0;
  out.message.plans(robot_plans(w, entries, clear, turns, leave_clearance, out));
  for (const auto& note : clear.plan.notes) {
    out.notes.push_back(fmt::format("iteration {}: {}", targets.iteration(), note));
  }
  out.message.sequential(clear.plan.mode == planning::MoveMode::kSequential);
  return out;
}

IterationGate::Verdict IterationGate::check(const std::string& run_id,
                                            std::uint32_t iteration) const {
  const auto it = latest_.find(run_id);
  if (it == latest_.end() || iteration > it->second) return Verdict::kPlan;
  return iteration == it->second ? Verdict::kAlreadyPlanned : Verdict::kStale;
}

void IterationGate::mark_planned(const std::string& run_id, std::uint32_t iteration) {
  latest_[run_id] = iteration;
}

}  // namespace swarm::planner
