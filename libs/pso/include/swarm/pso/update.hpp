#pragma once
// The update equations and the two robot constraints as pure functions: the random numbers come
// in as arguments, so each equation can be checked against values computed by hand, and the
// engine is only bookkeeping around them. Inline: they run millions of times per experiment.
#include <Eigen/Core>
#include <cmath>

#include "swarm/pso/params.hpp"

namespace swarm::pso {

/// Per-dimension uniform draws in [0, 1) for the cognitive (r1) and social (r2) terms.
struct Draws {
  Eigen::Vector2d r1;
  Eigen::Vector2d r2;
};

/// Eq. (3) with an inertia weight (eq. 5); the original PSO is w = 1:
/// v' = w v + U(0,c1) (p - x) + U(0,c2) (l - x), with U(0,c) = c r per dimension.
inline Eigen::Vector2d velocity_inertia(const Eigen::Vector2d& v, const Eigen::Vector2d& x,
                                        const Eigen::Vector2d& p, const Eigen::Vector2d& l,
                                        double w, double c1, double c2, const Draws& r) {
  return {w * v.x() + c1 * r.r1.x() * (p.x() - x.x()) + c2 * r.r2.x() * (l.x() - x.x()),
          w * v.y() + c1 * r.r1.y() * (p.y() - x.y()) + c2 * r.r2.y() * (l.y() - x.y())};
}

/// Eq. (7): v' = K [v + U(0,c1) (p - x) + U(0,c2) (l - x)].
inline Eigen::Vector2d velocity_constriction(const Eigen::Vector2d& v, const Eigen::Vector2d& x,
                                             const Eigen::Vector2d& p, const Eigen::Vector2d& l,
                                             double k, double c1, double c2, const Draws& r) {
  return k * velocity_inertia(v, x, p, l, 1.0, c1, c2, r);
}

/// SPSO 2006: v'_d = w v_d + U(0,c) (p_d - x_d) + U(0,c) (l_d - x_d).
inline Eigen::Vector2d velocity_spso2006(const Eigen::Vector2d& v, const Eigen::Vector2d& x,
                                         const Eigen::Vector2d& p, const Eigen::Vector2d& l,
                                         double w, double c, const Draws& r) {
  return velocity_inertia(v, x, p, l, w, c, c, r);
}

/// SPSO 2011's centre of gravity G = x + c (p + l - 2x) / 3, or x + c (p - x) / 2 when the
/// particle is its own best informant (l is p).
inline Eigen::Vector2d spso2011_centre(const Eigen::Vector2d& x, const Eigen::Vector2d& p,
                                       const Eigen::Vector2d& l, double c, bool own_best) {
  if (own_best) return x + c * (p - x) / 2.0;
  return x + c * (p + l - 2.0 * x) / 3.0;
}

/// SPSO 2011: v' = w v + x' - x, with x' a uniform point of the disc of centre G and radius
/// |G - x|; `unit_disc` is a uniform point of the unit disc.
inline Eigen::Vector2d velocity_spso2011(const Eigen::Vector2d& v, const Eigen::Vector2d& x,
                                         const Eigen::Vector2d& g, double w,
                                         const Eigen::Vector2d& unit_disc) {
  const double radius = (g - x).norm();
  const Eigen::Vector2d x_prime = g + radius * unit_disc;
  return w * v + x_prime - x;
}

/// Constraint 2: if |v| > v_max, |v| = v_max with the direction of v unchanged.
inline Eigen::Vector2d limit_speed(const Eigen::Vector2d& v, double v_max) {
  const double n2 = v.squaredNorm();
  if (n2 <= v_max * v_max) return v;
  return v * (v_max / std::sqrt(n2));
}

/// Constraint 1: x + v, or, when that leaves the box, the boundary point of the box on the ray
/// from x in the direction of v; then v becomes the step actually taken (a robot's velocity is its
/// step). x is expected inside the box; if it is not (a robot that ended outside), the result is
/// additionally clamped into the box.
inline Eigen::Vector2d confine_along_ray(const Eigen::Vector2d& x, Eigen::Vector2d& v,
                                         const Box& box) {
  Eigen::Vector2d y = x + v;
  if (y.x() >= box.lo.x() && y.x() <= box.hi.x() && y.y() >= box.lo.y() && y.y() <= box.hi.y()) {
    return y;
  }
  double t = 1.0;  // largest fraction of v that stays in the box
  for (int d = 0; d < 2; ++d) {
    if (v[d] > 0.0 && x[d] + v[d] > box.hi[d]) t = std::fmin(t, (box.hi[d] - x[d]) / v[d]);
    if (v[d] < 0.0 && x[d] + v[d] < box.lo[d]) t = std::fmin(t, (box.lo[d] - x[d]) / v[d]);
  }
  if (t < 0.0) t = 0.0;
  y = x + t * v;
  for (int d = 0; d < 2; ++d) y[d] = std::fmin(std::fmax(y[d], box.lo[d]), box.hi[d]);
  v = y - x;
  return y;
}

/// Clerc's confinement: clamp each coordinate of x + v into the box; on a clamped coordinate
/// the velocity is multiplied by `velocity_factor` (-0.5 in SPSO 2011, 0 in SPSO 2006).
inline Eigen::Vector2d confine_clamp(const Eigen::Vector2d& x, Eigen::Vector2d& v, const Box& box,
                                     double velocity_factor) {
  Eigen::Vector2d y = x + v;
  for (int d = 0; d < 2; ++d) {
    if (y[d] < box.lo[d]) {
      y[d] = box.lo[d];
      v[d] *= velocity_factor;
    } else if (y[d] > box.hi[d]) {
      y[d] = box.hi[d];
      v[d] *= velocity_factor;
    }
  }
  return y;
}

}  // namespace swarm::pso
