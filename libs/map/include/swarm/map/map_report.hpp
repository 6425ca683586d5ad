#pragma once
// A floor map for people: its summary in text (what swarm-mapinfo prints) and its picture (the
// cells as merged runs on a MapPlot, under whatever else a picture shows: a field's heatmap below,
// paths and robots above).
#include <array>
#include <string>
#include <vector>

#include "swarm/map/inflated_grid.hpp"
#include "swarm/map/map_file.hpp"
#include "swarm/plot/svg.hpp"

namespace swarm::map {

/// Cells for which `pick` is true, merged along rows into boxes {min_x, min_y, max_x, max_y} mm.
template <typename Pick>
std::vector<std::array<double, 4>> cell_runs(const OccupancyGrid& grid, Pick pick) {
  std::vector<std::array<double, 4>> boxes;
  const double res = grid.resolution_mm();
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width();) {
      if (!pick(CellIndex{col, row})) {
        ++col;
        continue;
      }
      const int start = col;
      while (col < grid.width() && pick(CellIndex{col, row})) ++col;
      boxes.push_back({grid.origin_mm().x() + start * res, grid.origin_mm().y() + row * res,
                       grid.origin_mm().x() + col * res, grid.origin_mm().y() + (row + 1) * res});
    }
  }
  return boxes;
}

/// A floor's cells as boxes {min_x, min_y, max_x, max_y} mm (cell_runs): the map's obstacle cells
/// (InflatedGrid::obstacle), and the other cells where robot centres stay out (the inflation).
struct FloorBoxes {
  std::vector<std::array<double, 4>> obstacle;
  std::vector<std::array<double, 4>> kept_out;
};
FloorBoxes floor_boxes(const InflatedGrid& floor);

/// Obstacles dark (occupied, and unknown cells unless the map lets robots through them), the
/// inflation around them light, with legend entries.
void draw_floor(plot::MapPlot& plot, const InflatedGrid& floor);

/// Lines of text: the file, its size and cells, the inflation, the free floor and its regions,
/// the digest.
std::string describe(const MapFile& map, const InflatedGrid& floor);

}  // namespace swarm::map
