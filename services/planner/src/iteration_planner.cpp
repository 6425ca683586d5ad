#include "swarm/planner/iteration_planner.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <tuple>

#include "swarm/core/error.hpp"

namespace swarm::planner {
namespace {

using Vec2 = Eigen::Vector2d;

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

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

double polyline_length(const std::vector<Vec2>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

double segment_point_distance(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double polyline_point_distance(const std::vector<Vec2>& line, const Vec2& p) {
  if (line.size() == 1) return (line[0] - p).norm();
  double d = INFINITY;
  for (std::size_t i = 1; i < line.size(); ++i)
    d = std::min(d, segment_point_distance(line[i - 1], line[i], p));
  return d;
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
  p.path_length_mm(polyline_length(waypoints));
  return p;
}

}  // namespace

swarm::msg::PlanDecision decision_of(const planning::RobotPlan& plan, bool sequential) {
  using planning::ChangeReason;
  auto has = [&](ChangeReason r) {
    for (const auto& c : plan.changes) {
      if (c.reason == r) return true;
    }
    return false;
  };
  if (has(ChangeReason::kUnreachable)) return swarm::msg::DECISION_UNREACHABLE;
  if (plan.decision == planning::StaticDecision::kRandomStep)
    return swarm::msg::DECISION_RANDOM_STEP;
  if (plan.decision == planning::StaticDecision::kBug1) return swarm::msg::DECISION_CIRCUMNAVIGATE;
  if (has(ChangeReason::kEndPointArranged) || has(ChangeReason::kArrangementFallback)) {
    return swarm::msg::DECISION_REPELLED;
  }
  if (plan.decision == planning::StaticDecision::kRouted) return swarm::msg::DECISION_DETOUR;
  // A sequential mover whose path bends went round a stationary robot.
  const std::size_t straight = has(ChangeReason::kStartRepaired) ? 3 : 2;
  if (sequential && plan.waypoints_mm.size() > straight) return swarm::msg::DECISION_DETOUR;
  return swarm::msg::DECISION_DIRECT;
}

std::string reason_of(const planning::RobotPlan& plan) {
  std::string s;
  for (const auto& c : plan.changes) {
    if (!s.empty()) s += "; ";
    s += planning::to_string(c.reason) + ": " + c.text;
  }
  return fit_reason(s);
}

IterationPlanner::IterationPlanner(PlannerConfig config)
    : config_((check_runnable(config, "planner config"), std::move(config))),
      problem_(*config_.world.obstacles, config_.options) {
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
  auto reject = [&](std::string line) {
    ++out.rejected;
    out.problems.push_back(fmt::format("iteration {}: {}", targets.iteration(), line));
  };
  auto current_of = [&](std::uint32_t id, const Vec2* start) -> std::optional<Vec2> {
    const auto it = poses.find(id);
    if (it != poses.end() && it->second.allFinite()) return clamp_to(w.arena, it->second);
    if (start) return *start;
    return std::nullopt;
  };

  // 1. Sort the targets into planned and held rows.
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
    const int index = w.index_of(e.robot_id);
    const auto current =
        start_of(t) ? std::optional<Vec2>(clamp_to(w.arena, *start_of(t)))
                    : current_of(e.robot_id, index >= 0 ? &w.robots[index].start_mm : nullptr);
    if (!current) {
      reject(fmt::format("robot {}: not in the world and never seen: target dropped", e.robot_id));
      continue;
    }
    e.current = *current;
    if (index < 0) {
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

  auto publish_all_held = [&](const std::string& reason) {
    out.message.sequential(false);
    std::vector<swarm::msg::RobotPlan> plans;
    for (const auto& e : entries) plans.push_back(hold_plan(e, e.held ? e.held_reason : reason));
    out.message.plans(std::move(plans));
  };

  // 2. The paper's simulations: point robots on an empty floor go straight to their targets.
  if (pass_through_) {
    std::vector<swarm::msg::RobotPlan> plans;
    for (const auto& e : entries) {
      plans.push_back(
          e.held ? hold_plan(e, e.held_reason)
                 : moving_plan(e, {e.current, e.requested}, swarm::msg::DECISION_DIRECT, ""));
    }
    out.message.sequential(false);
    out.message.plans(std::move(plans));
    return out;
  }

  // 3. plan_iteration over the world's robots in the targets (within the world), plus, with
  // collision avoidance, the world's robots without a target standing still: they are obstacles.
  std::vector<Vec2> current, goal;
  std::vector<int> entry_of;       // plan input index -> entry index, -1 for a standing robot
  std::vector<std::uint32_t> ids;  // plan input index -> robot id
  for (std::size_t i = 0; i < entries.size(); ++i) {
    Entry& e = entries[i];
    if (w.index_of(e.robot_id) < 0) continue;  // not in the world: held outside planning
    e.plan_index = current.size();
    current.push_back(e.current);
    goal.push_back(e.held ? e.current : e.requested);
    entry_of.push_back(static_cast<int>(i));
    ids.push_back(e.robot_id);
  }
  if (config_.options.collision_avoidance) {
    for (const auto& r : w.robots) {
      if (seen.count(r.id)) continue;
      current.push_back(*current_of(r.id, &r.start_mm));
      goal.push_back(current.back());
      entry_of.push_back(-1);
      ids.push_back(r.id);
    }
  }

  // Standing robots (held for a bad target, or without a target) do not move, but
  // plan_iteration's Algorithm 2 may move their end points like anyone's. So a mover whose goal
  // comes within 2R of a standing robot's real position has its target pushed out to 2R and the
  // iteration is planned again (same seed); a path through a standing robot, or no fix within
  // kPasses, holds every robot.
  std::vector<char> standing(current.size(), 0);
  for (std::size_t k = 0; k < current.size(); ++k) {
    standing[k] = entry_of[k] < 0 || entries[static_cast<std::size_t>(entry_of[k])].held;
  }
  std::vector<std::string> pushed(current.size());
  // Robots that stop within a tolerance of their goals can stand slightly closer than 2R, and
  // plan_iteration refuses such starts. Holding every robot would not help (the same starts come
  // back next iteration, and the swarm would stand still until the run stalls), so an iteration
  // whose starts overlap by at most start_overlap_tolerance_mm is planned with R just below half
  // the closest distance; robots overlapping by more hold, as before.
  std::optional<planning::PlanningProblem> relaxed;
  if (config_.options.collision_avoidance) {
    double closest = std::numeric_limits<double>::infinity();
    std::size_t a = 0, b = 0;
    for (std::size_t p = 0; p < current.size(); ++p) {
      for (std::size_t q = p + 1; q < current.size(); ++q) {
        const double d = (current[p] - current[q]).norm();
        if (d < closest) std::tie(closest, a, b) = std::tie(d, p, q);
      }
    }
    const double r = config_.options.robot_radius_mm;
    if (closest < 2.0 * r && 2.0 * r - closest <= config_.start_overlap_tolerance_mm) {
      planning::PlanningOptions o = config_.options;
      o.robot_radius_mm = 0.5 * closest - 0.01;
      o.arrangement_slack_mm = std::min(o.arrangement_slack_mm, o.robot_radius_mm);
      o.arrangement_gap_mm = std::min(o.arrangement_gap_mm, 0.5 * o.arrangement_slack_mm);
      relaxed.emplace(*w.obstacles, o);
      out.problems.push_back(
          fmt::format("iteration {}: robots {} and {} start {:.1f} mm apart, closer than 2R = "
                      "{:.0f} mm: planned "
                      "with R = {:.2f} mm",
                      targets.iteration(), ids[a], ids[b], closest, 2.0 * r, o.robot_radius_mm));
    }
  }
  const planning::PlanningProblem& problem = relaxed ? *relaxed : problem_;
  const double two_r = 2.0 * problem.options().robot_radius_mm - 1e-6;
  const double keep =
      2.0 * config_.options.robot_radius_mm + config_.options.arrangement_slack_mm + 2.0;
  constexpr int kPasses = 3;
  planning::IterationPlan plan;
  for (int pass = 0;; ++pass) {
    try {
      planning::Rng rng(iteration_seed(targets.iteration()));
      const field::FieldPtr field = w.field;
      plan = planning::plan_iteration(
          problem, current, goal, [field](const Vec2& p) { return field->rssi_dbm(p); }, rng);
    } catch (const std::exception& e) {
      out.fallback = true;
      reject(std::string("planning failed, every robot holds: ") + e.what());
      publish_all_held(std::string("rejected: planning failed: ") + e.what());
      return out;
    }
    if (!config_.options.collision_avoidance) break;
    bool violated = false, pushed_now = false;
    std::string what;
    for (std::size_t m = 0; m < current.size(); ++m) {
      if (standing[m]) continue;
      for (std::size_t s = 0; s < current.size(); ++s) {
        if (!standing[s]) continue;
        const Vec2 end = plan.robots[m].final_target_mm;
        if ((end - current[s]).norm() < two_r) {
          Vec2 away = end - current[s];
          if (away.norm() < 1e-9) away = current[m] - current[s];
          if (away.norm() < 1e-9) away = Vec2(1.0, 0.0);
          goal[m] = current[s] + away.normalized() * keep;
          pushed[m] = "kept 2R from a standing robot at " + text(current[s]);
          violated = pushed_now = true;
        } else if (polyline_point_distance(plan.robots[m].waypoints_mm, current[s]) < two_r) {
          violated = true;
          what = "a path passes a standing robot at " + text(current[s]);
        }
      }
    }
    if (!violated) break;
    if (!pushed_now || pass + 1 == kPasses) {
      if (what.empty()) what = "goals still within 2R of a standing robot";
      out.fallback = true;
      reject("no plan keeps clear of the standing robots (" + what + "): every robot holds");
      publish_all_held("rejected: no plan keeps clear of the standing robots");
      return out;
    }
  }
  const bool sequential = plan.mode == planning::MoveMode::kSequential;

  // 4. Per robot: the polyline it drives in its (first) turn. The message has one move slot per
  // robot, so a robot the planner gave a second turn stops where its first turn ends.
  std::vector<std::vector<Vec2>> drive(current.size());
  std::vector<std::string> extra(current.size());
  for (std::size_t k = 0; k < current.size(); ++k) {
    const auto& rp = plan.robots[k];
    drive[k] = rp.waypoints_mm;
    if (sequential && rp.turn_ends.size() > 1) {
      drive[k].resize(rp.turn_ends.front() + 1);
      extra[k] = "second turn dropped (one move slot per robot): stops at " + text(drive[k].back());
    }
  }
  std::vector<std::uint32_t> slot(current.size(), 0);
  if (sequential) {
    std::uint32_t next = 1;
    std::vector<std::size_t> first_turn;
    for (const std::size_t k : plan.turn_order) {
      const bool moves = entry_of[k] >= 0 && !entries[static_cast<std::size_t>(entry_of[k])].held;
      if (!moves || slot[k] != 0) continue;
      slot[k] = next++;
      first_turn.push_back(k);
    }
    // A dropped second turn leaves its robot where later movers were planned to pass: check every
    // later mover keeps 2R from it, else nobody moves this iteration.
    for (std::size_t a = 0; a < first_turn.size(); ++a) {
      const std::size_t r = first_turn[a];
      if (extra[r].empty()) continue;
      for (std::size_t b = a + 1; b < first_turn.size(); ++b) {
        const std::size_t q = first_turn[b];
        if (polyline_point_distance(drive[q], drive[r].back()) < two_r) {
          out.fallback = true;
          reject(
              fmt::format("sequential plan needs a second turn of robot {} that a plan message "
                          "cannot express: every robot holds",
                          entries[static_cast<std::size_t>(entry_of[r])].robot_id));
          publish_all_held(
              "rejected: sequential plan needs a second turn (one move slot per robot)");
          return out;
        }
      }
    }
  }

  std::vector<swarm::msg::RobotPlan> plans;
  for (const auto& e : entries) {
    if (e.held) {
      if (w.index_of(e.robot_id) >= 0 &&
          (plan.robots[e.plan_index].final_target_mm - e.current).norm() > 1.0) {
        out.notes.push_back(fmt::format(
            "iteration {}: robot {} holds although the arrangement moved its end point to {}",
            targets.iteration(), e.robot_id, text(plan.robots[e.plan_index].final_target_mm)));
      }
      plans.push_back(hold_plan(e, e.held_reason));
      continue;
    }
    const std::size_t k = e.plan_index;
    const auto& rp = plan.robots[k];
    bool inside = true;
    for (const auto& p : drive[k]) inside = inside && w.in_arena(p);
    if (!inside) {  // a map whose arena is larger than the field's: never leave the field
      reject(fmt::format("robot {}: plan leaves the arena: holds", e.robot_id));
      plans.push_back(hold_plan(e, "rejected: plan leaves the arena"));
      continue;
    }
    std::string reason = reason_of(rp);
    for (const auto* more : {&pushed[k], &extra[k]}) {
      if (!more->empty()) reason = reason.empty() ? *more : reason + "; " + *more;
    }
    auto decision = decision_of(rp, sequential);
    if (!pushed[k].empty() && decision == swarm::msg::DECISION_DIRECT)
      decision = swarm::msg::DECISION_REPELLED;
    auto msg = moving_plan(e, drive[k], decision, reason);
    msg.move_slot(slot[k]);
    if (extra[k].empty()) {
      std::vector<swarm::msg::Point2> samples;
      for (const auto& s : rp.boundary_samples) samples.push_back(point(s.position_mm));
      msg.sample_points(std::move(samples));
    }
    plans.push_back(std::move(msg));
  }
  for (const auto& note : plan.notes) {
    out.notes.push_back(fmt::format("iteration {}: {}", targets.iteration(), note));
  }
  out.message.sequential(sequential);
  out.message.plans(std::move(plans));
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
