// Algorithm 2 of the paper: end points closer than 2R push each other apart,
// x_k += t * sum_j d (2R' - |d|) / |d|, d = x_k - x_j, swept over the robots in order (each robot
// sees the others' latest positions, as in the paper's nested loop) until no pair is closer than
// 2R (2R + gap with a gap option, for robots that stop within a tolerance of their goals). Three
// additions make it safe to run unattended:
//  - the repulsion reaches 2R' = 2R + slack, beyond 2R + gap, so the gap closes in finitely many
//    sweeps;
//  - after every move the point is put back into the free space (nearest free point), so an end
//    point never lands in an obstacle or outside the arena;
//  - the loop is capped; if it has not separated everyone by then, a greedy placement moves each
//    conflicting end point to the nearest free spot on rings around it, and if even that fails
//    every robot holds its position.
#include <algorithm>
#include <cmath>

#include "point_grid.hpp"
#include "stages.hpp"

namespace swarm::planning::detail {
namespace {

bool any_conflict(const PointGrid& grid, double separation) {
  const double limit2 = separation * separation;
  std::vector<std::size_t> near;
  for (std::size_t p = 0; p < grid.size(); ++p) {
    grid.candidates(grid.point(p), grid.point(p), separation, near);
    for (std::size_t q : near) {
      if (q > p && (grid.point(p) - grid.point(q)).squaredNorm() < limit2) return true;
    }
  }
  return false;
}

bool clear_of(const Vec2& p, const std::vector<Vec2>& placed, double two_r) {
  for (const auto& q : placed) {
    if ((p - q).norm() < two_r) return false;
  }
  return true;
}

bool greedy_placement(const Workspace& ws, std::vector<Vec2>& ends, double radius, double reach) {
  std::vector<Vec2> placed;
  const double step = 0.5 * radius;
  // Rings out to the size of the free region: beyond it there is nothing to find.
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (const auto& ring : ws.free_rings()) {
    for (const auto& p : ring.pts) {
      lo_x = std::min(lo_x, p.x());
      lo_y = std::min(lo_y, p.y());
      hi_x = std::max(hi_x, p.x());
      hi_y = std::max(hi_y, p.y());
    }
  }
  const double span = std::hypot(hi_x - lo_x, hi_y - lo_y);
  const int rings = static_cast<int>(std::min(4000.0, std::ceil(span / step)));
  for (auto& e : ends) {
    if (!clear_of(e, placed, reach)) {
      bool found = false;
      for (int m = 1; m <= rings && !found; ++m) {
        const int angles = std::min(8 * m, 64);
        for (int a = 0; a < angles && !found; ++a) {
          const double angle = 2.0 * M_PI * a / angles;
          const Vec2 c = e + m * step * Vec2(std::cos(angle), std::sin(angle));
          if (!ws.point_free(c)) continue;
          if (clear_of(c, placed, reach)) {
            e = c;
            found = true;
          }
        }
      }
      if (!found) return false;
    }
    placed.push_back(e);
  }
  return true;
}

}  // namespace

ArrangementResult arrange_end_points(const Workspace& ws, const PlanningOptions& o,
                                     std::vector<Vec2>& ends, const std::vector<Vec2>& holds,
                                     Rng& rng) {
  ArrangementResult result;
  const double separation = 2.0 * o.robot_radius_mm + o.arrangement_gap_mm;  // kept between ends
  const double reach = 2.0 * o.robot_radius_mm + o.arrangement_slack_mm;
  // Neighbours come from a grid, in index order, so the sums are those of the paper's full loop.
  PointGrid grid(ends, std::max(reach, separation));
  std::vector<std::size_t> near;
  while (any_conflict(grid, separation)) {
    if (result.sweeps >= o.arrangement_max_sweeps) break;
    ++result.sweeps;
    for (std::size_t k = 0; k < ends.size(); ++k) {
      Vec2 force = Vec2::Zero();
      grid.candidates(ends[k], ends[k], reach, near);
      for (std::size_t j : near) {
        if (j == k) continue;
        const Vec2 d = ends[k] - ends[j];
        const double n = d.norm();
        if (n >= reach) continue;
        if (n < 1e-9) {  // coincident: the direction is undefined, draw one
          const double angle = 2.0 * M_PI * uniform01(rng);
          force += reach * Vec2(std::cos(angle), std::sin(angle));
        } else {
          force += d * ((reach - n) / n);
        }
      }
      if (force.squaredNorm() == 0.0) continue;
      ends[k] += o.repulsion_scale * force;
      if (!ws.point_free(ends[k])) ends[k] = ws.project_to_free(ends[k]);
      grid.move(k, ends[k]);
    }
  }
  result.converged = !any_conflict(grid, separation);
  if (result.converged) return result;
  result.fallback = true;
  if (greedy_placement(ws, ends, o.robot_radius_mm, reach)) return result;
  result.held = true;
  ends = holds;
  return result;
}

}  // namespace swarm::planning::detail
