#pragma once
// The optimizer without DDS: owns the PSO engine and runs the iteration protocol of
// docs/protocol.md on messages. Feed it samples, robot status and the run's clock; it answers with
// the messages to publish (swarm state, then the next targets). Single-threaded: the DDS shell
// queues what its readers receive and calls the core from one thread.
//
// Bit-exactness with swarm-experiment: the samples of an iteration are buffered and told to the
// engine in particle order once every live robot has reported (the order runner.cpp uses), with
// cost = -rssi_dbm and the sample's position as the executed one.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "swarm/msg/types.hpp"
#include "swarm/optimizer/config.hpp"
#include "swarm/planning/problem.hpp"
#include "swarm/pso/engine.hpp"

namespace swarm::optimizer {

/// The run's clock now, or nothing while it does not run yet (a SimClock before the first tick):
/// the barrier only counts time the clock has shown.
using ClockReading = std::optional<std::int64_t>;

struct CoreOptions {
  pso::Params params;
  pso::Box box;
  std::uint64_t seed = 0;  ///< the engine's seed (pso::run_seed(world seed, run index))
  std::vector<std::uint32_t> robot_ids;  ///< particle k is robot_ids[k]
  /// Where robot k stands before the placement (its start in the world), carried in the targets
  /// of iteration 0; later targets carry the position the robot last sampled at. Empty: the
  /// first targets carry no start (the planner then plans the placement from the poses).
  std::vector<Eigen::Vector2d> starts;
  /// The barrier's margin: a robot that has not reported is lost when the swarm has made no
  /// progress for this long (time since the targets went out, or since the gateway last reported a
  /// robot of this iteration waiting for its slot, moving or arriving, whichever is later). Long
  /// sequential moves of a large swarm keep the barrier open as long as robots still drive.
  std::int64_t barrier_timeout_ns = 30'000'000'000;
  /// Timing the plan (OptimizerConfig::robot_speed_mm_s, plan_time_factor); speed 0: untimed.
  double robot_speed_mm_s = 0.0;
  double plan_time_factor = 3.0;
  std::string run_id;
  /// The world's floor map with the robots' radius (null without one): the surrogate variant's
  /// targets stay on reachable floor and step toward their goals along the paths
  /// (pso::Engine::set_floor), as swarm-experiment --map runs them.
  std::shared_ptr<const planning::PlanningProblem> floor;
  /// A sample this far outside the arena (mm) is rejected; closer ones (localization noise at a
  /// wall) are clamped onto the arena's edge.
  double arena_slack_mm = 100.0;
};

/// The core's options for a configuration and the run id the service resolved: its PSO parameters,
/// the arena as the search box, the engine seed, the world's robots and starts, the barrier.
CoreOptions core_options(const OptimizerConfig& config, const std::string& run_id);

/// What happened to one input.
enum class Verdict {
  kAccepted,
  kUnknownRobot,    ///< robot id not in the world
  kWrongIteration,  ///< not the iteration whose targets are out
  kNotFinite,       ///< NaN or infinite position or RSSI
  kDuplicate,       ///< a second sample of the same robot in this iteration
  kRobotLost,       ///< the robot was marked lost
  kOutsideArena,    ///< position farther than arena_slack_mm outside the arena
  kOtherRun,        ///< header.run_id names another run
  kRunFinished,     ///< the run is over
};
std::string_view to_string(Verdict v);
/// Rejections are counted in health; accepted and run_finished are not rejections.
bool is_rejection(Verdict v);

/// Messages to publish, in this order (state before the targets it leads to), and what to log.
struct Output {
  std::optional<swarm::msg::SwarmState> state;
  std::optional<swarm::msg::Belief> belief;  ///< with every state: what the search believes now
  std::optional<swarm::msg::IterationTargets> targets;
  std::vector<std::string> losses;  ///< human-readable: which robot was lost, when and why (warn)
  std::vector<std::string> events;  ///< human-readable: run over, engine refusals (info)
  bool empty() const { return !state && !belief && !targets && losses.empty() && events.empty(); }
};

class OptimizerCore {
 public:
  /// Validates (InputError) and draws the initial swarm; nothing is published yet.
  explicit OptimizerCore(CoreOptions options);

  /// Continues the run of `state` instead of starting over, when it is this run's (same run id)
  /// and its engine matches this configuration (parameters, swarm size, robots). Returns why it
  /// cannot be used, or nothing when the core now holds that state. A finished state is adopted
  /// too (the run is over: finished() is true and final_state() re-issues it).
  std::optional<std::string> resume(const swarm::msg::SwarmState& state);
  bool resumed() const { return resumed_; }

  /// The targets of the current iteration (for the first publication and after a resume); starts
  /// the barrier at `now`.
  swarm::msg::IterationTargets issue_targets(ClockReading now);

  Verdict on_sample(const swarm::msg::RssiSample& sample, ClockReading now, Output& out);
  /// ROBOT_FAULT marks the robot lost at once; WAITING, MOVING and ARRIVED of a live robot for the
  /// current iteration are progress that keeps the barrier open; other states are ignored.
  Verdict on_status(const swarm::msg::RobotStatus& status, ClockReading now, Output& out);
  /// The planner's plan of the current iteration: with a robot speed, its moves' duration sets
  /// the latest the barrier may close (plan_moves_ns). Plans of other iterations or runs: ignored.
  Verdict on_plan(const swarm::msg::IterationPlan& plan);
  /// Checks the barrier: robots not reported barrier_timeout_ns after the targets went out, and
  /// after the swarm's last progress, are marked lost; so are they, progress or not, once the
  /// timed plan is overdue (its moves' duration times plan_time_factor, plus barrier_timeout_ns).
  void on_time(ClockReading now, Output& out);

  bool finished() const { return engine_.finished(); }
  int iteration() const { return engine_.iteration(); }
  const pso::Engine& engine() const { return engine_; }
  int live_count() const;
  /// Samples in hand for the current iteration.
  int reported_count() const;
  /// The state as it is now (termination filled in once finished), stamped `now`.
  swarm::msg::SwarmState state(ClockReading now) const;
  /// The search's belief as it is now (swarm/optimizer/belief.hpp), stamped `now`.
  swarm::msg::Belief belief(ClockReading now) const;
  const std::vector<std::uint32_t>& robot_ids() const { return options_.robot_ids; }
  int index_of(std::uint32_t robot_id) const;

 private:
  /// Hands options_.floor to the engine (after construction and after a restore).
  void attach_floor();
  struct Pending {
    Eigen::Vector2d position;
    double cost;
  };
  bool foreign_run(const std::string& run_id) const;
  void lose(int k, const std::string& why, Output& out);
  /// Tells the buffered samples when every live robot has reported; then emits state + targets.
  void try_complete(ClockReading now, Output& out);
  void after_iteration(ClockReading now, Output& out);
  void start_barrier(ClockReading now);

  CoreOptions options_;
  pso::Engine engine_;
  std::vector<std::optional<Pending>> pending_;  // by particle, for the current iteration
  std::vector<int> lost_at_;                     // iteration a particle was lost at, -1 if live
  std::optional<std::int64_t> barrier_start_ns_;
  std::optional<std::int64_t> last_progress_ns_;  // of any robot, this iteration
  std::optional<std::int64_t> plan_moves_ns_;     // the timed plan's moves, this iteration
  bool barrier_armed_ = false;  // targets are out and the barrier waits for the clock
  bool resumed_ = false;
  std::string termination_detail_;
};

/// How long (ns) the moves of `plan` take at `speed_mm_s`: its paths at that speed, each sample
/// point of a measured walk one second; robots with move_slot 0 move together, sequential slots
/// one after another.
std::int64_t plan_moves_ns(const swarm::msg::IterationPlan& plan, double speed_mm_s);

/// The IDL enum of an engine stop reason.
swarm::msg::TerminationReason termination_of(pso::StopReason r);

}  // namespace swarm::optimizer
