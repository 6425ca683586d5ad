#include "swarm/foxglove/map_grid.hpp"

#include <algorithm>

namespace swarm::foxglove {

::foxglove::Grid map_grid(const map::InflatedGrid& floor, std::int64_t stamp_ns) {
  const map::OccupancyGrid& g = floor.grid();
  ::foxglove::Grid grid;
  const std::int64_t stamp = std::max<std::int64_t>(stamp_ns, 0);
  grid.timestamp().sec(static_cast<std::uint32_t>(stamp / 1'000'000'000));
  grid.timestamp().nsec(static_cast<std::uint32_t>(stamp % 1'000'000'000));
  grid.frame_id("arena");
  // The map's cells are squares from its origin, row 0 at the bottom: as Foxglove's grid lays
  // them out from its pose.
  grid.pose().position().x(g.origin_mm().x() / 1000.0);
  grid.pose().position().y(g.origin_mm().y() / 1000.0);
  grid.pose().orientation().w(1.0);
  grid.column_count(static_cast<std::uint32_t>(g.width()));
  grid.cell_size().x(g.resolution_mm() / 1000.0);
  grid.cell_size().y(g.resolution_mm() / 1000.0);
  grid.cell_stride(1);
  grid.row_stride(static_cast<std::uint32_t>(g.width()));
  ::foxglove::PackedElementField field;
  field.name("occupancy");
  field.offset(0);
  field.type(::foxglove::UINT8);
  grid.fields().push_back(field);
  grid.data().reserve(g.cells().size());
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) {
      const map::CellIndex c{col, row};
      grid.data().push_back(floor.obstacle(c)  ? kMapObstacle
                            : floor.blocked(c) ? kMapKeptOut
                                               : kMapFree);
    }
  }
  return grid;
}

}  // namespace swarm::foxglove
