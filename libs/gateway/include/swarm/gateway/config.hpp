#pragma once
// Configuration of swarm-gateway (documented in gateway.example.json beside this service).
#include <string>
#include <vector>

#include "swarm/core/config.hpp"
#include "swarm/devices/unicycle_robot.hpp"
#include "swarm/gateway/clock_stepper.hpp"
#include "swarm/gateway/sim_backend.hpp"
#include "swarm/gateway/xbee_backend.hpp"
#include "swarm/world/world.hpp"

namespace swarm::gateway {

struct SimBackendConfig {
  swarm::devices::KinematicLimits limits;
  std::vector<InjectedFault> faults;
};

struct GatewayConfig {
  std::string backend = "sim";
  int domain = 0;
  std::string run_id;
  swarm::world::World world;            ///< robots, starts, arena and clock mode of the run
  double stale_pose_ms = 300.0;         ///< a robot's pose older than this stops every robot
  bool require_poses = true;            ///< robots without any pose yet may not move
  double ground_truth_rate_hz = 100.0;  ///< sim: ground truth per wall second
  double status_rate_hz = 5.0;          ///< progress RobotStatus of moving robots per wall second
  ClockTiming timing;                   ///< clock master stepping (sim backend)
  SimBackendConfig sim;
  XbeeBackendConfig xbee;          ///< backend "xbee": the "xbee" section (required then)
  double sim_pose_rate_hz = 50.0;  ///< mixed swarm: poses of the simulated robots per second
  /// Strategy 2's measured walk: how long (wall seconds) a robot stands at a sample point for its
  /// reading before it goes on without it.
  double walk_reading_timeout_s = 10.0;
};

/// Parses and validates; every bad field is an InputError naming file, field and value.
GatewayConfig parse_config(const swarm::ConfigNode& root);
/// Defaults without a file: the default world (five robots in a row, wall clock).
GatewayConfig default_config();

}  // namespace swarm::gateway
