#include "swarm/devices/unicycle_robot.hpp"

#include <cmath>
#include <string>

#include "swarm/core/error.hpp"

namespace swarm::devices {
namespace {

// std::remainder, not drive::wrap_angle: the path driver's arithmetic is the one the sim
// gateway's results were computed with (they are compared bit for bit).
double wrap_angle(double a) { return std::remainder(a, 2.0 * M_PI); }

// Intermediate waypoints closer than this count as reached (they are reached exactly anyway).
constexpr double kSameSpotMm = 1e-9;
// Heading errors below this need no turn.
constexpr double kAlignedRad = 1e-12;

}  // namespace

void validate(const KinematicLimits& limits) {
  const auto check = [](double v, double lo, double hi, const char* field) {
    if (!std::isfinite(v) || v < lo || v > hi) {
      throw_input_error("robot kinematics", field,
                        "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
                        std::to_string(v));
    }
  };
  check(limits.max_speed_mm_s, 1.0, 5000.0, "max_speed_mm_s");
  check(limits.max_turn_rate_rad_s, 0.01, 100.0, "max_turn_rate_rad_s");
  check(limits.arrival_tolerance_mm, 0.0, 500.0, "arrival_tolerance_mm");
}

UnicycleRobot::UnicycleRobot(drive::Pose2<double> start, KinematicLimits limits)
    : pose_(start), limits_(limits) {
  validate(limits_);
  pose_.heading_rad = wrap_angle(pose_.heading_rad);
}

void UnicycleRobot::follow(std::vector<Eigen::Vector2d> path) {
  path_ = std::move(path);
  next_ = 0;
}

void UnicycleRobot::cancel() {
  path_.clear();
  next_ = 0;
}

void UnicycleRobot::place_at(const Eigen::Vector2d& p) {
  pose_.x_mm = p.x();  // copied, not computed: bit for bit the plan's point
  pose_.y_mm = p.y();
}

void UnicycleRobot::step_instant() {
  for (; next_ < path_.size(); ++next_) {
    odometer_mm_ += (path_[next_] - position()).norm();
    place_at(path_[next_]);
  }
  cancel();
}

void UnicycleRobot::step(double dt_s) {
  if (limits_.instant && has_path()) return step_instant();
  double budget = dt_s;  // seconds of this step still to spend
  while (has_path()) {
    const Eigen::Vector2d target = path_[next_];
    const bool last = next_ + 1 == path_.size();
    const Eigen::Vector2d here = position();
    const Eigen::Vector2d delta = target - here;
    const double dist = delta.norm();
    if (last && dist <= limits_.arrival_tolerance_mm) {
      if (limits_.ideal) {
        odometer_mm_ += dist;
        place_at(target);
      }
      cancel();
      return;
    }
    if (!last && dist <= kSameSpotMm) {
      ++next_;
      continue;
    }
    if (budget <= 0) return;
    // Turn in place toward the waypoint.
    const double bearing = std::atan2(delta.y(), delta.x());
    const double error = wrap_angle(bearing - pose_.heading_rad);
    if (std::abs(error) > kAlignedRad) {
      const double max_turn = limits_.max_turn_rate_rad_s * budget;
      if (std::abs(error) > max_turn) {
        pose_.heading_rad = wrap_angle(pose_.heading_rad + std::copysign(max_turn, error));
        return;
      }
      budget -= std::abs(error) / limits_.max_turn_rate_rad_s;
    }
    pose_.heading_rad = bearing;
    // Then drive straight.
    const double reach = limits_.max_speed_mm_s * budget;
    if (reach < dist) {
      place_at(here + delta * (reach / dist));
      odometer_mm_ += reach;
      return;
    }
    place_at(target);
    odometer_mm_ += dist;
    budget -= dist / limits_.max_speed_mm_s;
    if (!last) ++next_;
    // The last waypoint reached exactly: the next pass through the loop finds it within tolerance.
    if (last) budget = 0;
  }
}

void UnicycleRobot::drive_wheels(const drive::WheelSpeeds<double>& wheels, double track_width_mm,
                                 double dt_s) {
  cancel();
  const auto twist = drive::wheels_to_twist(wheels, track_width_mm);
  pose_ = drive::integrate_unicycle(pose_, twist, dt_s);
  odometer_mm_ += std::abs(twist.v_mm_s) * dt_s;  // an arc's length: |v| t
}

}  // namespace swarm::devices
