#pragma once
// A simulated differential-drive robot as a unicycle that turns in place, then drives straight:
// toward each waypoint it first rotates at up to max_turn_rate_rad_s until it faces the waypoint,
// then drives at up to max_speed_mm_s along the straight line. Intermediate waypoints are reached
// exactly (the path bends there, so obstacle detours are followed as planned); the last one counts
// as reached at the start of a step that finds the robot within arrival_tolerance_mm (a real
// controller's acceptance radius), where it stops. With `ideal` the robot is then put exactly on
// the last waypoint (bit for bit), which the consistency test against swarm-experiment needs.
// The odometer adds up the length of the path really driven (including the ideal snap).
// With `instant` the robot is on its goal (bit for bit) at the first step after `follow`, its
// odometer counting the whole path: benchmarks use it to measure the DDS loop without motion.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "swarm/gateway/types.hpp"

namespace swarm::gateway {

struct KinematicLimits {
  double max_speed_mm_s = 200.0;
  double max_turn_rate_rad_s = 3.0;
  double arrival_tolerance_mm = 5.0;
  bool ideal = false;
  bool instant = false;
};
/// Throws InputError naming the first bad limit.
void validate(const KinematicLimits& limits);

class UnicycleRobot {
 public:
  UnicycleRobot(Pose2d start, KinematicLimits limits);

  /// Drops any current path and follows `path` (mm, in order; the last point is the goal).
  void follow(std::vector<Eigen::Vector2d> path);
  /// Drops the path where the robot stands.
  void cancel();
  /// Advances by dt_s seconds of simulated time.
  void step(double dt_s);

  bool has_path() const { return next_ < path_.size(); }
  const Pose2d& pose() const { return pose_; }
  double odometer_mm() const { return odometer_mm_; }
  const KinematicLimits& limits() const { return limits_; }

 private:
  Pose2d pose_;
  KinematicLimits limits_;
  std::vector<Eigen::Vector2d> path_;
  std::size_t next_ = 0;
  double odometer_mm_ = 0.0;
};

}  // namespace swarm::gateway
