#pragma once
// Every cell a straight segment touches, in order (Amanatides and Woo's traversal), tested with a
// caller's predicate: shared by the inflated grid's segment test and the planner's searches with
// robots stamped in.
#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "swarm/map/occupancy_grid.hpp"

namespace swarm::map::detail {

/// False as soon as `blocked(cell)` holds for a cell the segment touches; a segment through a
/// corner exactly touches the two cells beside it too. Points off the grid's low side are
/// blocked (the predicate is asked about the others, off-grid ones included).
template <typename Blocked>
bool segment_cells_clear(const OccupancyGrid& grid, const Eigen::Vector2d& a_mm,
                         const Eigen::Vector2d& b_mm, Blocked blocked) {
  const Eigen::Vector2d u0 = grid.to_cell_units(a_mm);
  const Eigen::Vector2d u1 = grid.to_cell_units(b_mm);
  if (!u0.allFinite() || !u1.allFinite()) return false;
  if (u0.x() < 0 || u0.y() < 0 || u1.x() < 0 || u1.y() < 0) return false;
  CellIndex c{static_cast<int>(std::floor(u0.x())), static_cast<int>(std::floor(u0.y()))};
  if (blocked(c)) return false;
  const Eigen::Vector2d d = u1 - u0;
  const int step_x = d.x() > 0 ? 1 : (d.x() < 0 ? -1 : 0);
  const int step_y = d.y() > 0 ? 1 : (d.y() < 0 ? -1 : 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double delta_x = step_x != 0 ? 1.0 / std::abs(d.x()) : kInf;
  const double delta_y = step_y != 0 ? 1.0 / std::abs(d.y()) : kInf;
  double next_x = step_x > 0   ? (c.col + 1 - u0.x()) * delta_x
                  : step_x < 0 ? (u0.x() - c.col) * delta_x
                               : kInf;
  double next_y = step_y > 0   ? (c.row + 1 - u0.y()) * delta_y
                  : step_y < 0 ? (u0.y() - c.row) * delta_y
                               : kInf;
  constexpr double kCorner = 1e-9;
  while (std::min(next_x, next_y) < 1.0) {
    if (std::abs(next_x - next_y) < kCorner) {
      if (blocked(CellIndex{c.col + step_x, c.row}) || blocked(CellIndex{c.col, c.row + step_y})) {
        return false;
      }
      c.col += step_x;
      c.row += step_y;
      next_x += delta_x;
      next_y += delta_y;
    } else if (next_x < next_y) {
      c.col += step_x;
      next_x += delta_x;
    } else {
      c.row += step_y;
      next_y += delta_y;
    }
    if (blocked(c)) return false;
  }
  return true;
}

}  // namespace swarm::map::detail
