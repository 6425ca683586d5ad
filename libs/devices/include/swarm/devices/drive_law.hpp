#pragma once
// Differential-drive kinematics and the go-to-point steering law, shared by the host waypoint
// controller (double) and the Shield-Bot firmware (float; double is 32-bit on AVR anyway).
// Same subset as robot_protocol.hpp: gnu++11, no STL, no exceptions, no heap; <math.h> only.
// Units: mm, mm/s, rad, rad/s, s. Heading 0 = +x, counter-clockwise positive.
#include <math.h>

namespace swarm {
namespace devices {
namespace drive {

template <typename Real>
struct Pose2 {
  Real x_mm;
  Real y_mm;
  Real heading_rad;
};

template <typename Real>
struct Twist {
  Real v_mm_s;       // forward speed
  Real omega_rad_s;  // turn rate, counter-clockwise positive
};

template <typename Real>
struct WheelSpeeds {
  Real left_mm_s;
  Real right_mm_s;
};

template <typename Real>
struct DriveLimits {
  Real max_speed_mm_s;       // |v| limit
  Real max_turn_rate_rad_s;  // |omega| limit
  Real max_wheel_mm_s;       // |each wheel| limit (a servo's top speed)
  Real track_width_mm;       // distance between the wheels' contact points
  Real heading_gain_per_s;   // omega = gain * heading error, before the limit
  Real slow_radius_mm;       // v ramps down linearly inside this distance of the target
  Real turn_in_place_rad;    // heading error above which the robot turns without moving
};

template <typename Real>
inline Real clamp_abs(Real v, Real limit) {
  return v > limit ? limit : (v < -limit ? -limit : v);
}

/// Angle folded into [-pi, pi).
template <typename Real>
inline Real wrap_angle(Real a) {
  const Real two_pi = static_cast<Real>(6.283185307179586);
  const Real pi = static_cast<Real>(3.141592653589793);
  return a - two_pi * static_cast<Real>(floor((a + pi) / two_pi));
}

/// Wheel speeds for a twist; if a wheel would exceed max_wheel_mm_s both are scaled by the same
/// factor, which keeps the path's curvature and only ever lowers |v| and |omega|.
template <typename Real>
inline WheelSpeeds<Real> twist_to_wheels(const Twist<Real>& t, const DriveLimits<Real>& lim) {
  const Real half = lim.track_width_mm / 2;
  WheelSpeeds<Real> w;
  w.left_mm_s = t.v_mm_s - t.omega_rad_s * half;
  w.right_mm_s = t.v_mm_s + t.omega_rad_s * half;
  const Real big = fabs(w.left_mm_s) > fabs(w.right_mm_s) ? static_cast<Real>(fabs(w.left_mm_s))
                                                          : static_cast<Real>(fabs(w.right_mm_s));
  if (big > lim.max_wheel_mm_s && big > 0) {
    const Real s = lim.max_wheel_mm_s / big;
    w.left_mm_s *= s;
    w.right_mm_s *= s;
  }
  return w;
}

template <typename Real>
inline Twist<Real> wheels_to_twist(const WheelSpeeds<Real>& w, Real track_width_mm) {
  Twist<Real> t;
  t.v_mm_s = (w.left_mm_s + w.right_mm_s) / 2;
  t.omega_rad_s = (w.right_mm_s - w.left_mm_s) / track_width_mm;
  return t;
}

/// Steering toward a point: turn rate proportional to the heading error (limited), forward speed
/// scaled by cos(error) (zero beyond turn_in_place_rad) and ramped down inside slow_radius_mm.
/// The result respects max_speed_mm_s and max_turn_rate_rad_s; twist_to_wheels then keeps both
/// wheels within max_wheel_mm_s.
template <typename Real>
inline Twist<Real> go_to_point(const Pose2<Real>& pose, Real target_x_mm, Real target_y_mm,
                               const DriveLimits<Real>& lim) {
  const Real dx = target_x_mm - pose.x_mm;
  const Real dy = target_y_mm - pose.y_mm;
  const Real dist = static_cast<Real>(sqrt(dx * dx + dy * dy));
  Twist<Real> t;
  t.v_mm_s = 0;
  t.omega_rad_s = 0;
  if (dist <= 0) return t;
  const Real err = wrap_angle(static_cast<Real>(atan2(dy, dx)) - pose.heading_rad);
  t.omega_rad_s = clamp_abs(lim.heading_gain_per_s * err, lim.max_turn_rate_rad_s);
  if (fabs(err) < lim.turn_in_place_rad) {
    const Real ramp = (lim.slow_radius_mm > 0 && dist < lim.slow_radius_mm)
                          ? dist / lim.slow_radius_mm
                          : static_cast<Real>(1);
    const Real align = static_cast<Real>(cos(err));
    t.v_mm_s = lim.max_speed_mm_s * ramp * (align > 0 ? align : static_cast<Real>(0));
  }
  t.v_mm_s = clamp_abs(t.v_mm_s, lim.max_speed_mm_s);
  return t;
}

/// Unicycle motion over dt seconds at a constant twist (exact arc).
template <typename Real>
inline Pose2<Real> integrate_unicycle(const Pose2<Real>& p, const Twist<Real>& t, Real dt_s) {
  Pose2<Real> n;
  const Real dth = t.omega_rad_s * dt_s;
  if (fabs(dth) < static_cast<Real>(1e-6)) {
    const Real mid = p.heading_rad + dth / 2;
    n.x_mm = p.x_mm + t.v_mm_s * dt_s * static_cast<Real>(cos(mid));
    n.y_mm = p.y_mm + t.v_mm_s * dt_s * static_cast<Real>(sin(mid));
  } else {
    const Real r = t.v_mm_s / t.omega_rad_s;
    n.x_mm = p.x_mm + r * static_cast<Real>(sin(p.heading_rad + dth) - sin(p.heading_rad));
    n.y_mm = p.y_mm - r * static_cast<Real>(cos(p.heading_rad + dth) - cos(p.heading_rad));
  }
  n.heading_rad = wrap_angle(p.heading_rad + dth);
  return n;
}

}  // namespace drive
}  // namespace devices
}  // namespace swarm
