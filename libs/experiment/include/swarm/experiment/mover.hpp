#pragma once
// The "move" step of the experiment loop (ask -> move -> sample at the executed position -> tell):
// how the robots get from where they are to the engine's targets. The default is ideal robots on
// an empty floor (executed = target, distance = |target - current|); the obstacle planner plugs
// in a mover that diverts robots, drives detours and takes extra samples on the way, and the
// engine receives whatever position was actually reached.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "swarm/field/field.hpp"
#include "swarm/pso/surrogate.hpp"
#include "swarm/pso/topology.hpp"

namespace swarm::experiment {

/// One iteration's moves. Vectors are indexed by particle (robot); only `active` ones move.
struct MoveRequest {
  int iteration = 0;  ///< the engine's iteration (>= 1; iteration 0 is the placement)
  const std::vector<Eigen::Vector2d>* from = nullptr;     ///< where each robot is
  const std::vector<Eigen::Vector2d>* targets = nullptr;  ///< where the engine wants it
  pso::Mask active;                                       ///< bit k: robot k moves now
};

/// What the mover did; sized to the swarm by the runner before the first call (no allocation
/// in the loop). Only entries of active robots are read.
struct MoveOutcome {
  std::vector<Eigen::Vector2d> executed;  ///< where each robot ended (sampled and told there)
  std::vector<double> distance_mm;        ///< path length each robot drove in this iteration
  int extra_samples = 0;                  ///< RSSI readings taken on the way (e.g. Bug-1 sweeps)
  /// Set by the runner when it records a trace (pictures): a mover that drives more than a
  /// straight line may then put each active robot's polyline (from its position to the executed
  /// one) in `waypoints[k]`; the runner clears the entries before each move and sizes the vector
  /// to the swarm. Left empty: the robot drove straight.
  bool record_waypoints = false;
  std::vector<std::vector<Eigen::Vector2d>> waypoints;
};

class Mover {
 public:
  virtual ~Mover() = default;
  /// Called before each run with a seed derived from the run's (so a randomised mover is
  /// reproducible too) and the swarm's initial positions (the placement is not a move).
  virtual void begin_run(std::uint64_t seed, const std::vector<Eigen::Vector2d>& initial) {
    (void)seed;
    (void)initial;
  }
  /// Called before begin_run with the engine's initial draw: a mover may put a robot down
  /// elsewhere when the drawn spot is not allowed (inside an obstacle); the engine is told the
  /// adjusted positions. The placement is not a move: nothing is driven or counted. Default: as
  /// drawn.
  virtual void place(std::vector<Eigen::Vector2d>& initial) { (void)initial; }
  /// A floor with walls, for a search that chooses among candidates (the surrogate): where a
  /// robot can stand, how it steps toward a goal, how far it drives. All empty: an open box.
  using Floor = pso::SurrogatePlanner::Floor;
  virtual Floor floor() const { return {}; }
  /// Moves the active robots. `field` is there for movers that sample on the way.
  virtual void move(const MoveRequest& request, const field::Field& field, MoveOutcome& out) = 0;
};

/// Ideal robots on an empty floor: each reaches its target in a straight line.
class IdealMover final : public Mover {
 public:
  void move(const MoveRequest& request, const field::Field& field, MoveOutcome& out) override {
    (void)field;
    const auto& from = *request.from;
    const auto& targets = *request.targets;
    request.active.for_each([&](int k) {
      out.executed[k] = targets[k];
      out.distance_mm[k] = (targets[k] - from[k]).norm();
    });
  }
};

}  // namespace swarm::experiment
