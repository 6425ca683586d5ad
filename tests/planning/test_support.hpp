#pragma once
// Helpers for the planning tests: seeded random maps and robots, and a plan checker written with
// plain vector arithmetic (independent of the Boost.Geometry code under test).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "swarm/core/error.hpp"
#include "swarm/planning/plan.hpp"

namespace swarm::planning::testing {

using V = Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846;

/// The message of the InputError f throws, "" when it throws none.
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// U from x 2000..3000, y 2000..3000 with 200 mm walls, open at the top.
inline Polygon u_trap() {
  return Polygon{"U",
                 {{2000, 2000},
                  {3000, 2000},
                  {3000, 3000},
                  {2800, 3000},
                  {2800, 2200},
                  {2200, 2200},
                  {2200, 3000},
                  {2000, 3000}}};
}

inline double u01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * u01(rng);
}

inline double cross(const V& a, const V& b) { return a.x() * b.y() - a.y() * b.x(); }

inline double point_segment(const V& p, const V& a, const V& b) {
  const V d = b - a;
  const double l2 = d.squaredNorm();
  double s = l2 > 0 ? (p - a).dot(d) / l2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return (p - (a + s * d)).norm();
}

inline bool segments_cross(const V& a, const V& b, const V& c, const V& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

inline double segment_segment(const V& a, const V& b, const V& c, const V& d) {
  if (segments_cross(a, b, c, d)) return 0.0;
  return std::min({point_segment(a, c, d), point_segment(b, c, d), point_segment(c, a, b),
                   point_segment(d, a, b)});
}

inline bool inside(const V& p, const std::vector<V>& poly) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const V& a = poly[i];
    const V& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

inline double segment_polygon(const V& a, const V& b, const std::vector<V>& poly) {
  if (inside(a, poly) || inside(b, poly)) return 0.0;
  double best = 1e300;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    best = std::min(best, segment_segment(a, b, poly[i], poly[(i + 1) % poly.size()]));
  }
  return best;
}

/// A random obstacle around centre: convex (a polygon through sorted random angles), or concave
/// (a star with alternating radii, an L or a U).
inline Polygon random_obstacle(std::mt19937_64& rng, const V& c, double size, std::string name) {
  Polygon p;
  p.name = std::move(name);
  const int kind = static_cast<int>(u01(rng) * 4.0);
  const double r = size;
  if (kind == 0) {
    const int n = 3 + static_cast<int>(u01(rng) * 6);
    // One angle per sector keeps every gap below pi, so the ring cannot cross itself.
    std::vector<double> angles;
    for (int i = 0; i < n; ++i) angles.push_back(2 * kPi * (i + uniform(rng, 0.0, 0.8)) / n);
    for (double a : angles)
      p.vertices_mm.push_back(c + r * uniform(rng, 0.6, 1.0) * V(std::cos(a), std::sin(a)));
  } else if (kind == 1) {
    const int n = 5 + static_cast<int>(u01(rng) * 4);
    for (int i = 0; i < 2 * n; ++i) {
      const double a = kPi * i / n;
      const double rr = (i % 2 == 0) ? r : r * uniform(rng, 0.3, 0.6);
      p.vertices_mm.push_back(c + rr * V(std::cos(a), std::sin(a)));
    }
  } else if (kind == 2) {  // L
    const double w = r * uniform(rng, 0.3, 0.5);
    p.vertices_mm = {c + V(-r, -r),         c + V(r, -r),     c + V(r, -r + w),
                     c + V(-r + w, -r + w), c + V(-r + w, r), c + V(-r, r)};
  } else {  // U opening upwards
    const double w = r * uniform(rng, 0.25, 0.4);
    p.vertices_mm = {c + V(-r, -r),        c + V(r, -r),          c + V(r, r),      c + V(r - w, r),
                     c + V(r - w, -r + w), c + V(-r + w, -r + w), c + V(-r + w, r), c + V(-r, r)};
  }
  return p;
}

inline std::vector<Polygon> random_obstacles(std::mt19937_64& rng, int count, double arena) {
  std::vector<Polygon> out;
  for (int k = 0; k < count; ++k) {
    const V c(uniform(rng, 0.1 * arena, 0.9 * arena), uniform(rng, 0.1 * arena, 0.9 * arena));
    out.push_back(
        random_obstacle(rng, c, uniform(rng, 0.03, 0.09) * arena, "o" + std::to_string(k)));
  }
  return out;
}

/// Starts that are free and pairwise >= 2R (+ margin) apart; fewer than n if the arena is full.
inline std::vector<V> random_starts(std::mt19937_64& rng, const PlanningProblem& problem, int n,
                                    double arena, double separation) {
  std::vector<V> starts;
  for (int attempt = 0; attempt < 200 * n && static_cast<int>(starts.size()) < n; ++attempt) {
    const V p(uniform(rng, 0, arena), uniform(rng, 0, arena));
    if (!problem.point_is_free(p)) continue;
    bool ok = true;
    for (const auto& q : starts) ok = ok && (p - q).norm() >= separation;
    if (ok) starts.push_back(p);
  }
  return starts;
}

/// Everything the issue asks of a plan; returns "" or a description of the first violation.
inline std::string check_plan(const PlanningProblem& problem, const std::vector<V>& starts,
                              const SwarmMoves& plan, double arena_min, double arena_max) {
  const double c = problem.clearance_mm();
  const double tol = 1e-6;
  const bool dynamic = problem.options().collision_avoidance;
  const double two_r = 2.0 * problem.options().robot_radius_mm;
  const auto& obstacles = problem.map().obstacles();
  if (plan.robots.size() != starts.size()) return "robot count";
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const auto& rp = plan.robots[i];
    const auto& w = rp.waypoints_mm;
    if (w.empty() || (w.front() - starts[i]).norm() > 1e-9)
      return "robot " + std::to_string(i) + ": path does not start at its position";
    if ((w.back() - rp.final_target_mm).norm() > 1e-9)
      return "robot " + std::to_string(i) + ": path does not end at final target";
    double length = 0.0;
    for (std::size_t k = 0; k + 1 < w.size(); ++k) length += (w[k + 1] - w[k]).norm();
    if (std::abs(length - rp.driven_mm) > 1e-6)
      return "robot " + std::to_string(i) + ": driven distance";
    for (std::size_t k = 0; k < w.size(); ++k) {
      const V& p = w[k];
      if (p.x() < arena_min + c - tol || p.x() > arena_max - c + tol ||
          p.y() < arena_min + c - tol || p.y() > arena_max - c + tol) {
        return "robot " + std::to_string(i) + ": waypoint " + std::to_string(k) +
               " leaves the arena";
      }
      if (k + 1 == w.size()) break;
      for (std::size_t j = 0; j < obstacles.size(); ++j) {
        const double d = segment_polygon(w[k], w[k + 1], obstacles[j].vertices_mm);
        if (d < c - tol) {
          return "robot " + std::to_string(i) + ": segment " + std::to_string(k) +
                 " enters expanded obstacle " + std::to_string(j) + " (distance " +
                 std::to_string(d) + ")";
        }
      }
    }
    if (rp.turn_ends.empty() || rp.turn_ends.back() != w.size() - 1)
      return "robot " + std::to_string(i) + ": turn ends";
  }
  if (!dynamic) return "";
  for (std::size_t p = 0; p < starts.size(); ++p) {
    for (std::size_t q = p + 1; q < starts.size(); ++q) {
      const double d = (plan.robots[p].final_target_mm - plan.robots[q].final_target_mm).norm();
      if (d < two_r - tol)
        return "end points of " + std::to_string(p) + " and " + std::to_string(q) + " are " +
               std::to_string(d) + " apart";
    }
  }
  if (plan.mode == MoveMode::kSimultaneous) {
    for (std::size_t p = 0; p < starts.size(); ++p) {
      for (std::size_t q = p + 1; q < starts.size(); ++q) {
        const auto& a = plan.robots[p].waypoints_mm;
        const auto& b = plan.robots[q].waypoints_mm;
        for (std::size_t i = 0; i < std::max<std::size_t>(1, a.size() - 1); ++i) {
          for (std::size_t j = 0; j < std::max<std::size_t>(1, b.size() - 1); ++j) {
            const V& a1 = a.size() > 1 ? a[i + 1] : a[i];
            const V& b1 = b.size() > 1 ? b[j + 1] : b[j];
            if (segment_segment(a[i], a1, b[j], b1) < two_r - tol) {
              return "simultaneous paths of " + std::to_string(p) + " and " + std::to_string(q) +
                     " come within 2R";
            }
          }
        }
      }
    }
    return "";
  }
  // Sequential: replay the turns; the mover keeps 2R from every robot standing still.
  std::vector<V> pos = starts;
  std::vector<std::size_t> next_turn(starts.size(), 0), from(starts.size(), 0);
  for (std::size_t p : plan.turn_order) {
    const auto& rp = plan.robots[p];
    if (next_turn[p] >= rp.turn_ends.size())
      return "turn order names robot " + std::to_string(p) + " too often";
    const std::size_t end = rp.turn_ends[next_turn[p]++];
    for (std::size_t k = from[p]; k < end; ++k) {
      for (std::size_t q = 0; q < starts.size(); ++q) {
        if (q == p) continue;
        const double d = point_segment(pos[q], rp.waypoints_mm[k], rp.waypoints_mm[k + 1]);
        if (d < two_r - tol) {
          return "robot " + std::to_string(p) + " passes within " + std::to_string(d) +
                 " of stationary robot " + std::to_string(q);
        }
      }
    }
    from[p] = end;
    pos[p] = rp.waypoints_mm[end];
  }
  for (std::size_t p = 0; p < starts.size(); ++p) {
    if (next_turn[p] != plan.robots[p].turn_ends.size())
      return "robot " + std::to_string(p) + " has turns not in the order";
  }
  return "";
}

}  // namespace swarm::planning::testing
