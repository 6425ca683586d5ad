#pragma once
// The gateway core's own vocabulary, free of DDS: what a plan asks of a robot, what a robot
// reports, and the status the gateway publishes. The DDS shell (service.cpp) converts to and from
// the swarm::msg types, so every rule of the core is tested without a participant.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarm/planning/boundary_walk.hpp"

namespace swarm::gateway {

/// Mirrors swarm::msg::RobotState (idl/Robot.idl), same order.
enum class RobotState { kIdle, kWaiting, kMoving, kArrived, kStopped, kFault, kSampling };
const char* to_string(RobotState s);

struct Pose2d {
  double x_mm = 0, y_mm = 0, heading_rad = 0;
  Eigen::Vector2d position() const { return {x_mm, y_mm}; }
};

/// One robot's part of an IterationPlan.
struct RobotPlanInput {
  std::uint32_t robot_id = 0;
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> waypoints;  ///< in order; the goal is appended when not last
  std::uint32_t move_slot = 0;
  /// Strategy 2 on the robot's own sensor: the loop the waypoints end with (its first point is
  /// waypoints[loop_start]) and the sample points to stop at; the leave point follows from the
  /// readings (swarm/planning/boundary_walk.hpp).
  std::optional<planning::LoopWalk> walk;
  std::size_t loop_start = 0;
};

struct PlanInput {
  std::uint32_t iteration = 0;
  std::vector<RobotPlanInput> plans;
};

/// One RobotStatus to publish.
struct StatusUpdate {
  std::uint32_t robot_id = 0;
  std::uint32_t iteration = 0;
  RobotState state = RobotState::kIdle;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< executed position when Arrived
  double heading_rad = 0;
  double distance_mm = 0;        ///< driven for this iteration's plan so far
  double total_distance_mm = 0;  ///< driven since start
  std::string detail;
  std::uint16_t walk_point = 0;  ///< Sampling: the sample point it stands at, from 1
};

/// A reading taken at a stop of a measured walk (rt/swarm/boundary_rssi).
struct WalkReading {
  std::uint32_t robot_id = 0;
  std::uint32_t iteration = 0;
  std::uint16_t walk_point = 0;  ///< from 1
  double rssi_dbm = 0;
};

}  // namespace swarm::gateway
