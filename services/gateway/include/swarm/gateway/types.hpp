#pragma once
// The gateway core's own vocabulary, free of DDS: what a plan asks of a robot, what a robot
// reports, and the status the gateway publishes. The DDS shell (service.cpp) converts to and from
// the swarm::msg types, so every rule of the core is tested without a participant.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace swarm::gateway {

/// Mirrors swarm::msg::RobotState (idl/Robot.idl), same order.
enum class RobotState { kIdle, kWaiting, kMoving, kArrived, kStopped, kFault };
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
};

}  // namespace swarm::gateway
