#pragma once
// The stages a swarm of real robots needs around plan_iteration, each pure and deterministic:
//   relax_overlapping_starts   robots that stopped a little closer than 2R can still be planned
//   plan_clear_of_standing     robots that must not move (no target, a bad one) stay unmoved
//   one_turn_per_robot         a plan with one move slot per robot cannot give a robot two turns;
//                              robots whose drives keep 2R apart may share a slot (parallel)
// The planner service runs them in this order (libs/planner/src/iteration_planner.cpp);
// what they cannot repair is returned as a reason for every robot to hold this iteration.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarm/planning/plan.hpp"

namespace swarm::planning {

/// The closest pair of starts, when it is closer than 2R by at most the tolerance, and the options
/// to plan that iteration with.
struct StartOverlap {
  std::size_t a = 0, b = 0;  ///< indices of the closest pair (the first such pair, a < b)
  double distance_mm = 0.0;  ///< their distance, below 2R
  PlanningOptions options;   ///< R just below half that distance, slack and gap shrunk to fit
};

/// Robots stop within a tolerance of their goals, so two can stand slightly closer than 2R, and
/// plan_iteration refuses such starts. Holding every robot would not help (the same starts come
/// back next iteration, and the swarm would stand still until the run stalls), so starts that
/// overlap by at most `tolerance_mm` are planned with a radius just below half their distance.
/// Nothing when there is no overlap, collision avoidance is off, or the overlap is larger (then
/// plan_iteration refuses the starts and every robot holds).
std::optional<StartOverlap> relax_overlapping_starts(const PlanningOptions& options,
                                                     const std::vector<Eigen::Vector2d>& starts,
                                                     double tolerance_mm);

/// A plan that keeps every moving robot 2R from the standing ones, or why there is none.
struct StandingClearPlan {
  SwarmMoves plan;                  ///< the plan of the last pass (valid when failure is empty)
  std::vector<std::string> pushed;  ///< per robot: why its goal was pushed, "" when it was not
  std::string failure;              ///< not empty: no pass kept clear; every robot should hold
};

/// plan_iteration with standing robots (standing[i] != 0: robot i does not move). Their goals are
/// their starts, but Algorithm 2 may move their end points like anyone's; so a mover whose end
/// point comes within 2R of a standing robot's start has its goal pushed out to
/// 2R + slack + 2 mm (of `nominal`, the options without relax_overlapping_starts) and the
/// iteration is planned again with the same seed, at most three passes. A path through a standing
/// robot, or no fix within the passes, is a failure. Without collision avoidance the first plan is
/// returned as it is. Throws what plan_iteration throws.
StandingClearPlan plan_clear_of_standing(const PlanningProblem& problem,
                                         const PlanningOptions& nominal,
                                         const std::vector<Eigen::Vector2d>& starts,
                                         std::vector<Eigen::Vector2d> goals,
                                         const std::vector<char>& standing, const Sampler& sample,
                                         std::uint64_t seed);

/// How the turns of a sequential plan become move slots (the gateway starts a slot's robots
/// together once every robot of the slots before it has arrived).
enum class SlotRule {
  kOnePerTurn,  ///< the paper: one robot at a time, in turn order (slots 1..k)
  /// A robot's slot is one after the highest slot of the robots before it in turn order whose
  /// drives come within 2R of its drive (start and end included); robots whose drives keep 2R
  /// apart share a slot and move at once. Safe whatever the robots' speeds: two robots that move
  /// at the same time never come within 2R wherever each is on its drive, and every drive was
  /// planned with the robots before it at their ends and the robots after it at their starts.
  kParallel,
};

/// A sequential plan cut to one turn per robot, with its move slots.
struct SingleTurnPlan {
  std::vector<std::vector<Eigen::Vector2d>> drive;  ///< per robot: the polyline of its turn
  std::vector<std::string> dropped;  ///< per robot: "second turn dropped ...", "" if not cut
  std::vector<std::uint32_t> slot;   ///< per robot: 0 (simultaneous, standing), else 1..k
  /// A robot whose dropped second turn leaves it where a later mover was planned to pass (within
  /// 2R): the plan cannot be executed, every robot should hold.
  std::optional<std::size_t> blocking;
};

/// When the library gives a robot a second turn (two robots swapping places in a corridor), the
/// robot stops where its first turn ends. moves[i] != 0: robot i moves (standing robots get no
/// slot); two_r_mm is the distance later movers must keep from a robot cut short, and the
/// distance apart of drives that share a slot (SlotRule::kParallel).
SingleTurnPlan one_turn_per_robot(const SwarmMoves& plan, const std::vector<char>& moves,
                                  double two_r_mm, SlotRule rule = SlotRule::kOnePerTurn);

/// How long the slots of `plan` take at `speed_mm_s` (seconds): each slot its longest drive, one
/// slot after another; slot 0 (standing robots, simultaneous plans) as one slot. The makespan of
/// an iteration, for comparing the slot rules.
double slot_makespan_s(const SingleTurnPlan& plan, double speed_mm_s);

}  // namespace swarm::planning
