#pragma once
// Pose-feedback controller for a differential-drive robot following a waypoint list: a pure
// function (pose + plan + progress + limits -> wheel speeds and (v, omega)). It steers with the
// go-to-point law of drive_law.hpp (the same law the firmware runs for kGoTo), slows down only
// for the last waypoint, and keeps |v|, |omega| and each wheel within the limits.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "swarm/devices/drive_law.hpp"

namespace swarm::devices {

struct ControllerLimits {
  double max_speed_mm_s = 150.0;
  double max_turn_rate_rad_s = 2.0;
  double max_wheel_mm_s = 150.0;
  double track_width_mm = 105.0;
  double heading_gain_per_s = 3.0;
  double slow_radius_mm = 80.0;         // ramp-down distance before the last waypoint
  double turn_in_place_rad = 1.0;       // heading error above which the robot turns on the spot
  double waypoint_tolerance_mm = 40.0;  // intermediate waypoints count as passed inside this
  double goal_tolerance_mm = 15.0;      // the last waypoint counts as reached inside this
};
/// Throws InputError naming the first bad limit.
void validate(const ControllerLimits& limits);

struct Pose2d {
  double x_mm = 0, y_mm = 0, heading_rad = 0;
};

struct ControlOutput {
  double v_mm_s = 0, omega_rad_s = 0;  // after wheel limiting (consistent with wheels)
  double left_mm_s = 0, right_mm_s = 0;
  std::size_t waypoint_index = 0;  // the waypoint being driven to (pass back in)
  bool finished = false;           // every waypoint reached: wheels are zero
  double distance_mm = 0;          // to the current waypoint
};

/// One control step. `waypoint_index` is the progress returned by the previous step (0 at first).
/// An empty plan is finished at once.
ControlOutput control_step(const Pose2d& pose, const std::vector<Eigen::Vector2d>& plan,
                           std::size_t waypoint_index, const ControllerLimits& limits);

}  // namespace swarm::devices
