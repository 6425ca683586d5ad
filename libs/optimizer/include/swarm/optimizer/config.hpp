#pragma once
// Configuration of swarm-optimizer (documented in optimizer.example.json beside this service).
#include <cstdint>
#include <string>

#include "swarm/core/config.hpp"
#include "swarm/pso/params.hpp"
#include "swarm/world/world.hpp"

namespace swarm::optimizer {

struct OptimizerConfig {
  /// The PSO parameters; swarm_size is the number of robots in the world.
  pso::Params params;
  /// The run's world: robots (particle k is world.robots[k]), arena (= the search box), clock,
  /// seed.
  world::World world;
  /// Robots that have not reported this long after the targets went out (on the run's clock)
  /// are marked lost.
  double barrier_timeout_s = 30.0;
  /// The robots' nominal driving speed (mm/s on the run's clock), to time the moves of each
  /// iteration's plan: the barrier closes at the latest plan_time_factor times what the plan's
  /// moves take at this speed, plus barrier_timeout_s, after the targets went out, however much
  /// progress is reported. 0: the moves are not timed and only progress keeps the barrier open.
  /// The launcher sets it from the gateway's max_speed_mm_s.
  double robot_speed_mm_s = 0.0;
  double plan_time_factor = 3.0;
  /// Which run of world.seed this is: engine seed = pso::run_seed(world.seed, run_index), the
  /// seed swarm-experiment uses for its run `run_index`.
  std::uint64_t run_index = 0;
  /// Exit (code 0) shortly after publishing the final state; false: stay up, idle, publishing
  /// health, until SIGINT/SIGTERM or --duration.
  bool exit_when_done = true;
  /// Optional file where the latest swarm state is kept (atomically replaced every iteration), so a
  /// killed optimizer can resume even when no other participant still holds the transient-local
  /// swarm state. "" = off.
  std::string state_file;
  int domain = 0;
  std::string run_id;

  /// The engine's seed for this run.
  std::uint64_t engine_seed() const;
  /// The search box: the arena.
  pso::Box box() const;
};

/// Parses and validates; every bad field is an InputError naming file, field and value.
OptimizerConfig parse_config(const swarm::ConfigNode& root);
/// Defaults without a file: the default world (5 robots), inertia PSO with the paper's defaults.
OptimizerConfig default_config();

}  // namespace swarm::optimizer
