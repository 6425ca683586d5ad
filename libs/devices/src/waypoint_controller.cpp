#include "swarm/devices/waypoint_controller.hpp"

#include <cmath>

#include "swarm/core/error.hpp"

namespace swarm::devices {

void validate(const ControllerLimits& l) {
  auto positive = [](double v, const char* field) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw_input_error("controller limits", field, "must be > 0", std::to_string(v));
  };
  positive(l.max_speed_mm_s, "max_speed_mm_s");
  positive(l.max_turn_rate_rad_s, "max_turn_rate_rad_s");
  positive(l.max_wheel_mm_s, "max_wheel_mm_s");
  positive(l.track_width_mm, "track_width_mm");
  positive(l.heading_gain_per_s, "heading_gain_per_s");
  positive(l.waypoint_tolerance_mm, "waypoint_tolerance_mm");
  positive(l.goal_tolerance_mm, "goal_tolerance_mm");
  positive(l.turn_in_place_rad, "turn_in_place_rad");
  if (l.slow_radius_mm < 0)
    throw_input_error("controller limits", "slow_radius_mm", "must be >= 0",
                      std::to_string(l.slow_radius_mm));
}

ControlOutput control_step(const Pose2d& pose, const std::vector<Eigen::Vector2d>& plan,
                           std::size_t index, const ControllerLimits& lim) {
  ControlOutput out;
  const Eigen::Vector2d p(pose.x_mm, pose.y_mm);
  while (index < plan.size()) {
    const bool last = index + 1 == plan.size();
    const double tol = last ? lim.goal_tolerance_mm : lim.waypoint_tolerance_mm;
    const double d = (plan[index] - p).norm();
    if (d > tol) {
      out.distance_mm = d;
      break;
    }
    ++index;
  }
  out.waypoint_index = index;
  if (index >= plan.size()) {
    out.finished = true;
    return out;
  }
  drive::DriveLimits<double> dl;
  dl.max_speed_mm_s = lim.max_speed_mm_s;
  dl.max_turn_rate_rad_s = lim.max_turn_rate_rad_s;
  dl.max_wheel_mm_s = lim.max_wheel_mm_s;
  dl.track_width_mm = lim.track_width_mm;
  dl.heading_gain_per_s = lim.heading_gain_per_s;
  dl.slow_radius_mm = index + 1 == plan.size() ? lim.slow_radius_mm : 0.0;
  dl.turn_in_place_rad = lim.turn_in_place_rad;
  const drive::Pose2<double> dp{pose.x_mm, pose.y_mm, pose.heading_rad};
  const auto twist = drive::go_to_point(dp, plan[index].x(), plan[index].y(), dl);
  const auto wheels = drive::twist_to_wheels(twist, dl);
  const auto limited = drive::wheels_to_twist(wheels, lim.track_width_mm);
  out.left_mm_s = wheels.left_mm_s;
  out.right_mm_s = wheels.right_mm_s;
  out.v_mm_s = limited.v_mm_s;
  out.omega_rad_s = limited.omega_rad_s;
  return out;
}

}  // namespace swarm::devices
