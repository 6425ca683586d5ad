#pragma once
// The project's one model of a robot's motion: a differential-drive robot as a unicycle, its true
// pose and an odometer of the path really driven. Two kinds of driver move the same body:
//  - a path (follow, step): the sim gateway's robots. Toward each waypoint the robot first rotates
//    at up to max_turn_rate_rad_s until it faces the waypoint, then drives at up to
//    max_speed_mm_s along the straight line. Intermediate waypoints are reached exactly (the path
//    bends there, so obstacle detours are followed as planned); the last one counts as reached at
//    the start of a step that finds the robot within arrival_tolerance_mm (a real controller's
//    acceptance radius), where it stops. With `ideal` the robot is then put exactly on the last
//    waypoint (bit for bit), which the consistency test against swarm-experiment needs; the
//    odometer includes that snap. With `instant` the robot is on its goal (bit for bit) at the
//    first step after `follow`, its odometer counting the whole path: benchmarks use it to measure
//    the DDS loop without motion.
//  - wheel speeds (drive_wheels): a controller outside the model, the Shield-Bot firmware's
//    behaviour in SimulatedShieldBot (the device emulator). The wheels' twist is integrated as an
//    exact arc (drive_law.hpp, the firmware's own kinematics); the limits do not apply, the
//    firmware keeps its own.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "swarm/devices/drive_law.hpp"

namespace swarm::devices {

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
  /// Throws InputError for bad limits.
  explicit UnicycleRobot(drive::Pose2<double> start, KinematicLimits limits = {});

  /// Drops any current path and follows `path` (mm, in order; the last point is the goal).
  void follow(std::vector<Eigen::Vector2d> path);
  /// Drops the path where the robot stands.
  void cancel();
  /// Advances along the path by dt_s seconds of simulated time.
  void step(double dt_s);

  /// Drops any path and moves for dt_s seconds at the twist of these wheel speeds.
  void drive_wheels(const drive::WheelSpeeds<double>& wheels, double track_width_mm, double dt_s);

  bool has_path() const { return next_ < path_.size(); }
  const drive::Pose2<double>& pose() const { return pose_; }
  Eigen::Vector2d position() const { return {pose_.x_mm, pose_.y_mm}; }
  double odometer_mm() const { return odometer_mm_; }
  const KinematicLimits& limits() const { return limits_; }

 private:
  void step_instant();
  void place_at(const Eigen::Vector2d& p);

  drive::Pose2<double> pose_;
  KinematicLimits limits_;
  std::vector<Eigen::Vector2d> path_;
  std::size_t next_ = 0;
  double odometer_mm_ = 0.0;
};

}  // namespace swarm::devices
