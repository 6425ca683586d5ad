#pragma once
// One PSO iteration's planning (paper section IV): per-robot static obstacle strategy, the
// repulsive end-point arrangement (Algorithm 2) and, when paths cross robots, sequential moves over
// a reduced visibility graph. The single entry point both the experiment runner and the planner
// service call, so that simulations and the lab execute the same plans.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "swarm/planning/boundary_walk.hpp"
#include "swarm/planning/problem.hpp"

namespace swarm::planning {

/// RSSI (dBm) at a point (mm); Strategy 2 samples it along obstacle boundaries. Must not throw.
/// An empty Sampler plans Strategy 2 for robots that measure on their walk
/// (RobotMove::leave_measured).
using Sampler = std::function<double(const Eigen::Vector2d&)>;
using Rng = std::mt19937_64;

/// Uniform in [0, 1) from 53 random bits: defined by the project, identical on every platform.
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Why a robot's final target differs from the one it was given (several may apply, in order).
enum class ChangeReason {
  kClampedToArena,    ///< requested target outside the arena (less clearance): nearest free point
  kTargetInObstacle,  ///< strategy "none": target in an expanded obstacle: nearest free point
  kStrategy1RandomStep,   ///< Algorithm 1: step replaced by a random step of length D_j
  kStrategy1Fallback,     ///< Algorithm 1 found no clear step within the cap: stopped short
  kStrategy2BoundaryMax,  ///< Bug 1: circumnavigated, went to the strongest boundary sample
  kEndPointArranged,      ///< Algorithm 2 moved the end point to keep 2R from the others
  kArrangementFallback,   ///< Algorithm 2 did not converge within its cap: greedy placement
  kUnreachable,           ///< no path (enclosed, or blocked by robots): nearest reachable point
  kStartRepaired,         ///< start was within the clearance zone: first leg moves out of it
};
std::string to_string(ChangeReason r);  ///< snake_case names used in the JSON plan

struct TargetChange {
  ChangeReason reason;
  std::string text;  ///< one sentence with the numbers (which obstacle, how far moved, ...)
};

/// What the static stage decided for this robot's step.
enum class StaticDecision {
  kClear,      ///< the straight step was clear
  kStrategy1,  ///< Strategy 1 applied (DECISION_RANDOM_STEP on the bus)
  kStrategy2,  ///< Strategy 2 applied (DECISION_CIRCUMNAVIGATE on the bus)
  kRouted,     ///< strategy "none": routed around obstacles over the visibility graph
};
std::string to_string(StaticDecision d);

struct BoundarySample {
  Eigen::Vector2d position_mm;
  double value_dbm;
  double arc_mm;  ///< arc length from the hit point, in the circumnavigation direction
};

/// One robot's move of an iteration, as planned (the planner service sends it on as a
/// msg::RobotPlan).
struct RobotMove {
  Eigen::Vector2d requested_target_mm;
  Eigen::Vector2d final_target_mm;  ///< where the robot ends this iteration (its executed position)
  bool target_changed = false;      ///< final differs from requested
  std::vector<TargetChange> changes;  ///< why, in the order the stages applied them
  StaticDecision decision = StaticDecision::kClear;
  int hit_obstacle = -1;    ///< index of the obstacle the step hit (-1: none / the arena wall)
  int strategy1_tries = 0;  ///< random steps drawn by Algorithm 1
  /// Polyline the robot drives, starting at its current position and ending at final_target_mm.
  std::vector<Eigen::Vector2d> waypoints_mm;
  /// For each of the robot's turns (see SwarmMoves::turn_order), the index in waypoints_mm
  /// where that turn ends; a robot in a simultaneous plan has one turn ending at the last point.
  std::vector<std::size_t> turn_ends;
  double driven_mm = 0.0;  ///< length of waypoints_mm (counts in the run's total distance)
  /// Strategy 2: the field sampled along the expanded boundary, in driving order.
  std::vector<BoundarySample> boundary_samples;
  /// Strategy 2: the value at final_target_mm the PSO is told (the strongest sample), if sampled
  /// there and the end point was not moved afterwards.
  std::optional<double> final_value_dbm;
  /// Strategy 2: the loop round the obstacle, which starts at waypoints_mm[walk_loop_start], so a
  /// robot on the real sensor can drive it leg by leg (boundary_walk.hpp).
  std::optional<LoopWalk> walk;
  std::size_t walk_loop_start = 0;
  /// Strategy 2 planned without a sampler: waypoints_mm ends at the loop's end, and the robot
  /// leaves at the strongest reading it measures on the walk (boundary_samples' values are NaN).
  bool leave_measured = false;
};

enum class MoveMode {
  kSimultaneous,  ///< every robot drives its whole path at once (paths keep 2R apart)
  kSequential,    ///< one robot at a time, in turn_order, the others stand still
};
std::string to_string(MoveMode m);

/// The whole swarm's moves of one iteration (the planner service publishes them as a
/// msg::IterationPlan).
struct SwarmMoves {
  MoveMode mode = MoveMode::kSimultaneous;
  /// Robot indices in the order they move; in sequential mode a robot may appear twice (a second
  /// turn once the robots that blocked it have moved). Simultaneous: every robot once, in index
  /// order.
  std::vector<std::size_t> turn_order;
  std::vector<RobotMove> robots;   ///< same order as the inputs
  int arrangement_sweeps = 0;      ///< Algorithm 2 sweeps used (0: not needed)
  std::vector<std::string> notes;  ///< map repairs, fallbacks, anything a reader should know
};

/// Plans one iteration. current_mm[i] is robot i's position, targets_mm[i] where the PSO wants it.
/// Throws InputError (field "robots[i]...") for inputs that cannot be repaired: sizes differ,
/// non-finite coordinates, a start outside the arena or inside an obstacle (its un-expanded
/// polygon), starts closer than 2R with collision avoidance. Everything else is planned: targets
/// anywhere (repaired and reported), enclosed targets (nearest reachable point). Deterministic:
/// same inputs and same rng state, same plan bit for bit. `sample` is called only by Strategy 2
/// (and may be empty, see Sampler).
SwarmMoves plan_iteration(const PlanningProblem& problem,
                          const std::vector<Eigen::Vector2d>& current_mm,
                          const std::vector<Eigen::Vector2d>& targets_mm, const Sampler& sample,
                          Rng& rng);

}  // namespace swarm::planning
