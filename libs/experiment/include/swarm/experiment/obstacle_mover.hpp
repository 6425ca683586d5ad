#pragma once
// The obstacle-aware Mover (the paper's Table IV simulations): every iteration the whole swarm's
// targets go through swarm::planning::plan_iteration, the same entry point the planner service
// calls, and each robot ends where its plan ends:
//   Strategy 1 (Algorithm 1): the random step of length D_j when the PSO's step hits obstacle j;
//   Strategy 2 (Bug 1): after circumnavigating the obstacle, the strongest boundary sample (the
//     runner then samples there, which is exactly the value the robot measured on the boundary).
// Robots are points, as in the paper's simulations: PlanningOptions::collision_avoidance must be
// false (no end-point arrangement, no sequential moves; robots never block each other).
// The distance of a move is the plan's whole polyline (detours, circumnavigations, the way back
// along the boundary), so it counts in avgTotalD; Strategy 2's boundary samples count as extra
// samples. Deterministic: the planner's generator is seeded from begin_run's seed.
// One mover per worker thread (RunOptions::movers); the PlanningProblem is shared and immutable.
#include <memory>
#include <vector>

#include "swarm/experiment/mover.hpp"
#include "swarm/experiment/runner.hpp"
#include "swarm/planning/plan.hpp"
#include "swarm/planning/problem.hpp"

namespace swarm::experiment {

class ObstacleMover final : public Mover {
 public:
  /// rssi_resolution_db as in RunWorkspace: Strategy 2 ranks the boundary by the readings the
  /// robot gets, rounded the same way the runner rounds them. Throws InputError when the
  /// problem asks for collision avoidance (not what the paper simulated; see above).
  explicit ObstacleMover(std::shared_ptr<const planning::PlanningProblem> problem,
                         double rssi_resolution_db = 0.0);

  /// Robots drawn where a point robot may not stand (inside or within the clearance of an
  /// obstacle, or of the arena's wall) are put down at the nearest free point instead.
  void place(std::vector<Eigen::Vector2d>& initial) override;
  /// On a floor map: PlanningProblem::point_is_free (free, on the robots' floor) and
  /// step_along_path; empty with polygon obstacles only (the paper's strategies handle targets in
  /// obstacles there).
  Floor floor() const override;
  void begin_run(std::uint64_t seed, const std::vector<Eigen::Vector2d>& initial) override;
  void move(const MoveRequest& request, const field::Field& field, MoveOutcome& out) override;

  /// The plan of the last move (for tests and pictures).
  const planning::SwarmMoves& last_plan() const { return plan_; }
  /// Robots place() put down elsewhere than drawn, over the mover's life.
  long long relocated_placements() const { return relocated_; }
  /// plan_iteration refusals (never expected: every start is free); the robots then held
  /// their positions for that iteration instead of the worker thread dying.
  long long planning_failures() const { return failures_; }
  const planning::PlanningProblem& problem() const { return *problem_; }

 private:
  std::shared_ptr<const planning::PlanningProblem> problem_;
  double resolution_db_ = 0.0;
  planning::Rng rng_;
  planning::SwarmMoves plan_;
  std::vector<Eigen::Vector2d> from_, targets_;
  const field::Field* field_ = nullptr;  // the field of the current move(), for the sampler
  planning::Sampler sampler_;
  long long relocated_ = 0;
  long long failures_ = 0;
};

/// One ObstacleMover per call (per worker), all sharing `problem`.
MoverFactory obstacle_movers(std::shared_ptr<const planning::PlanningProblem> problem,
                             double rssi_resolution_db = 0.0);

/// The free point (PlanningProblem::point_is_free) nearest to p, searched on the expanded
/// obstacles' boundaries and the arena shrunk by the clearance (p itself when it is free).
Eigen::Vector2d nearest_free_point(const planning::PlanningProblem& problem,
                                   const Eigen::Vector2d& p);

}  // namespace swarm::experiment
