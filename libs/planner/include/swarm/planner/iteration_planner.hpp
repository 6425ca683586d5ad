#pragma once
// The planner service's core, without DDS: IterationTargets (with the robots' starts) in,
// IterationPlan (the DDS message) out, through libs/planning's plan_iteration and its swarm
// repairs (swarm/planning/repairs.hpp): this class only translates messages. Pure and
// deterministic: the rng is seeded from (world.seed, config.seed, iteration), so planning the same
// iteration again (a restarted planner) gives the same plan bit for bit.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "swarm/msg/types.hpp"
#include "swarm/planner/config.hpp"
#include "swarm/planning/plan.hpp"

namespace swarm::planner {

/// Latest known position (mm) per robot id, from localization.
using Positions = std::map<std::uint32_t, Eigen::Vector2d>;

struct PlanOutcome {
  swarm::msg::IterationPlan message;  ///< header left for the shell to stamp
  std::vector<std::string> problems;  ///< one line per rejected target or fallback, for the log
  std::vector<std::string> notes;     ///< the planning library's notes (map repairs, fallbacks)
  std::uint64_t rejected = 0;         ///< targets rejected (bad input)
  bool fallback = false;              ///< planning failed as a whole: every robot holds
};

class IterationPlanner {
 public:
  /// Builds the planning problem once (obstacles expanded); throws InputError for options or a
  /// map that cannot be planned on, or strategy 2 without a field model.
  explicit IterationPlanner(PlannerConfig config);

  /// Plans one iteration. Each robot with a target starts where its target says (the
  /// optimizer's position of it, RobotTarget.start); a target without a finite start falls back
  /// to the robot's pose in `poses` (the latest localization positions), then to its world start.
  /// Robots of the world without a target stand at their pose, else their world start.
  /// Never throws for bad targets or positions: a bad
  /// target holds its robot (goal = current, reason "rejected: ..."); a failure of the planning
  /// library holds every robot.
  PlanOutcome plan(const swarm::msg::IterationTargets& targets, const Positions& poses) const;

  /// The seed of the rng used for `iteration`.
  std::uint64_t iteration_seed(std::uint32_t iteration) const;

  const PlannerConfig& config() const { return config_; }
  const planning::PlanningProblem& problem() const { return problem_; }
  /// True when targets pass through unchanged (point robots, no obstacles): the paper's
  /// simulations, so the DDS loop reproduces the in-process experiment exactly.
  bool pass_through() const { return pass_through_; }

 private:
  PlannerConfig config_;
  planning::PlanningProblem problem_;
  bool pass_through_ = false;
};

/// Which iterations have been planned: an iteration is planned once per run id; older iterations
/// of the same run are stale (the transient-local history can deliver them late).
class IterationGate {
 public:
  enum class Verdict { kPlan, kAlreadyPlanned, kStale };
  Verdict check(const std::string& run_id, std::uint32_t iteration) const;
  void mark_planned(const std::string& run_id, std::uint32_t iteration);

 private:
  std::map<std::string, std::uint32_t> latest_;  // run id -> latest planned iteration
};

/// Maps a planning RobotPlan's decision and changes to the message's PlanDecision.
swarm::msg::PlanDecision decision_of(const planning::RobotMove& plan, bool sequential);
/// The changes' sentences joined with "; ", cut to fit the message's 255 characters.
std::string reason_of(const planning::RobotMove& plan);

}  // namespace swarm::planner
