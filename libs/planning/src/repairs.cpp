#include "swarm/planning/repairs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "bg.hpp"
#include "stages.hpp"
#include "swarm/map/grid_path.hpp"

namespace swarm::planning {
namespace {

namespace bg = detail::bg;
using detail::BgLine;
using detail::point_text;
using detail::polyline_point_distance;
using detail::to_bg_line;
using detail::Vec2;

constexpr int kStandingPasses =
    3;  // plans of one iteration while pushing goals off standing robots

/// Whether one plan keeps the movers clear of the standing robots; pushes the goals that do not.
struct StandingCheck {
  bool violated = false;     // some mover ends or passes within 2R of a standing robot
  bool pushed_now = false;   // some goal was pushed this pass (planning again may fix it)
  std::string path_problem;  // the last path found passing a standing robot
};

StandingCheck check_standing(const SwarmMoves& plan, const std::vector<Vec2>& starts,
                             const std::vector<char>& standing, double two_r, double keep,
                             std::vector<Vec2>& goals, std::vector<std::string>& pushed) {
  StandingCheck c;
  for (std::size_t m = 0; m < starts.size(); ++m) {
    if (standing[m]) continue;
    for (std::size_t s = 0; s < starts.size(); ++s) {
      if (!standing[s]) continue;
      const Vec2 end = plan.robots[m].final_target_mm;
      if ((end - starts[s]).norm() < two_r) {
        Vec2 away = end - starts[s];
        if (away.norm() < 1e-9) away = starts[m] - starts[s];
        if (away.norm() < 1e-9) away = Vec2(1.0, 0.0);
        goals[m] = starts[s] + away.normalized() * keep;
        pushed[m] = "kept 2R from a standing robot at " + point_text(starts[s]);
        c.violated = c.pushed_now = true;
      } else if (polyline_point_distance(plan.robots[m].waypoints_mm, starts[s]) < two_r) {
        c.violated = true;
        c.path_problem = "a path passes a standing robot at " + point_text(starts[s]);
      }
    }
  }
  return c;
}

/// SlotRule::kParallel (repairs.hpp): in turn order, each robot one slot after the latest robot
/// before it whose drive comes within two_r of its own.
void assign_parallel_slots(const std::vector<std::vector<Vec2>>& drive,
                           const std::vector<std::size_t>& turn_order, double two_r,
                           std::vector<std::uint32_t>& slot) {
  std::vector<BgLine> lines;
  std::vector<detail::Box> boxes;  // each drive's bounding box grown by 2R: a quick reject
  for (const std::size_t k : turn_order) {
    lines.push_back(to_bg_line(drive[k]));
    boxes.push_back(detail::bounds(drive[k], two_r));
  }
  for (std::size_t b = 0; b < turn_order.size(); ++b) {
    std::uint32_t after = 0;
    for (std::size_t a = 0; a < b; ++a) {
      const std::uint32_t sa = slot[turn_order[a]];
      if (sa <= after || !detail::overlap(boxes[a], boxes[b])) continue;
      if (bg::distance(lines[a], lines[b]) < two_r) after = sa;
    }
    slot[turn_order[b]] = after + 1;
  }
}

}  // namespace

std::optional<StartOverlap> relax_overlapping_starts(const PlanningOptions& options,
                                                     const std::vector<Vec2>& starts,
                                                     double tolerance_mm) {
  if (!options.collision_avoidance) return std::nullopt;
  StartOverlap o;
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < starts.size(); ++p) {
    for (std::size_t q = p + 1; q < starts.size(); ++q) {
      const double d = (starts[p] - starts[q]).norm();
      if (d < closest) {
        closest = d;
        o.a = p;
        o.b = q;
      }
    }
  }
  const double two_r = 2.0 * options.robot_radius_mm;
  if (!(closest < two_r && two_r - closest <= tolerance_mm)) return std::nullopt;
  o.distance_mm = closest;
  o.options = options;
  o.options.robot_radius_mm = 0.5 * closest - 0.01;
  o.options.arrangement_slack_mm =
      std::min(o.options.arrangement_slack_mm, o.options.robot_radius_mm);
  o.options.arrangement_gap_mm =
      std::min(o.options.arrangement_gap_mm, 0.5 * o.options.arrangement_slack_mm);
  return o;
}

StandingClearPlan plan_clear_of_standing(const PlanningProblem& problem,
                                         const PlanningOptions& nominal,
                                         const std::vector<Vec2>& starts, std::vector<Vec2> goals,
                                         const std::vector<char>& standing, const Sampler& sample,
                                         std::uint64_t seed) {
  const double two_r = 2.0 * problem.options().robot_radius_mm - 1e-6;
  const double keep = 2.0 * nominal.robot_radius_mm + nominal.arrangement_slack_mm + 2.0;
  StandingClearPlan out;
  out.pushed.assign(starts.size(), std::string());
  for (int pass = 0;; ++pass) {
    Rng rng(seed);  // every pass plans with the same draws: only the pushed goals differ
    out.plan = plan_iteration(problem, starts, goals, sample, rng);
    if (!nominal.collision_avoidance) return out;
    const StandingCheck c =
        check_standing(out.plan, starts, standing, two_r, keep, goals, out.pushed);
    if (!c.violated) return out;
    if (!c.pushed_now || pass + 1 == kStandingPasses) {
      out.failure =
          c.path_problem.empty() ? "goals still within 2R of a standing robot" : c.path_problem;
      return out;
    }
  }
}

SingleTurnPlan one_turn_per_robot(const SwarmMoves& plan, const std::vector<char>& moves,
                                  double two_r_mm, SlotRule rule) {
  const std::size_t n = plan.robots.size();
  const bool sequential = plan.mode == MoveMode::kSequential;
  SingleTurnPlan out;
  out.drive.resize(n);
  out.dropped.resize(n);
  out.slot.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& rp = plan.robots[k];
    out.drive[k] = rp.waypoints_mm;
    if (sequential && rp.turn_ends.size() > 1) {
      out.drive[k].resize(rp.turn_ends.front() + 1);
      out.dropped[k] = "second turn dropped (one move slot per robot): stops at " +
                       point_text(out.drive[k].back());
    }
  }
  if (!sequential) return out;
  std::vector<std::size_t> first_turn;
  std::vector<char> seen(n, 0);
  for (const std::size_t k : plan.turn_order) {
    if (!moves[k] || seen[k]) continue;
    seen[k] = 1;
    first_turn.push_back(k);
  }
  if (rule == SlotRule::kParallel) {
    assign_parallel_slots(out.drive, first_turn, two_r_mm, out.slot);
  } else {
    std::uint32_t next = 1;
    for (const std::size_t k : first_turn) out.slot[k] = next++;
  }
  // A dropped second turn leaves its robot where later movers were planned to pass.
  for (std::size_t a = 0; a < first_turn.size(); ++a) {
    const std::size_t r = first_turn[a];
    if (out.dropped[r].empty()) continue;
    for (std::size_t b = a + 1; b < first_turn.size(); ++b) {
      if (polyline_point_distance(out.drive[first_turn[b]], out.drive[r].back()) < two_r_mm) {
        out.blocking = r;
        return out;
      }
    }
  }
  return out;
}

double slot_makespan_s(const SingleTurnPlan& plan, double speed_mm_s) {
  std::map<std::uint32_t, double> longest;  // by slot: its longest drive (mm)
  for (std::size_t k = 0; k < plan.drive.size(); ++k) {
    double& l = longest[plan.slot[k]];
    l = std::max(l, map::path_length(plan.drive[k]));
  }
  double total = 0.0;
  for (const auto& [slot, length] : longest) total += length;
  return total / speed_mm_s;
}

}  // namespace swarm::planning
