#pragma once
// Hand-made occupancy grids for the map tests, drawn as text: '#' occupied, '.' free, '?' unknown;
// the first line of the picture is the top row (as in a map image).
#include <string>
#include <vector>

#include "swarm/map/occupancy_grid.hpp"

namespace swarm::map::test {

inline OccupancyGrid grid_from_picture(const std::vector<std::string>& rows, double resolution_mm,
                                       Eigen::Vector2d origin_mm = Eigen::Vector2d::Zero()) {
  const int h = static_cast<int>(rows.size());
  const int w = static_cast<int>(rows.front().size());
  std::vector<Cell> cells(static_cast<std::size_t>(w * h));
  for (int r = 0; r < h; ++r) {
    const std::string& line = rows[static_cast<std::size_t>(h - 1 - r)];
    for (int c = 0; c < w; ++c) {
      const char ch = line[static_cast<std::size_t>(c)];
      cells[static_cast<std::size_t>(r * w + c)] = ch == '#'   ? Cell::kOccupied
                                                   : ch == '?' ? Cell::kUnknown
                                                               : Cell::kFree;
    }
  }
  return OccupancyGrid(w, h, resolution_mm, origin_mm, std::move(cells));
}

/// A w x h grid (cells of `res` mm), all free, with a vertical wall at column `wall_col` that has
/// a doorway of `door_cells` cells centred on the middle row (0: no doorway).
inline OccupancyGrid wall_with_door(int w, int h, double res, int wall_col, int door_cells) {
  std::vector<Cell> cells(static_cast<std::size_t>(w * h), Cell::kFree);
  const int door_lo = h / 2 - door_cells / 2;
  for (int r = 0; r < h; ++r) {
    const bool door = door_cells > 0 && r >= door_lo && r < door_lo + door_cells;
    if (!door) cells[static_cast<std::size_t>(r * w + wall_col)] = Cell::kOccupied;
  }
  return OccupancyGrid(w, h, res, Eigen::Vector2d::Zero(), std::move(cells));
}

}  // namespace swarm::map::test
