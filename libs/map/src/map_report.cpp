#include "swarm/map/map_report.hpp"

#include <cstdio>

namespace swarm::map {

FloorBoxes floor_boxes(const InflatedGrid& floor) {
  return {
      cell_runs(floor.grid(), [&](CellIndex c) { return floor.obstacle(c); }),
      cell_runs(floor.grid(), [&](CellIndex c) { return floor.blocked(c) && !floor.obstacle(c); })};
}

void draw_floor(plot::MapPlot& plot, const InflatedGrid& floor) {
  const FloorBoxes boxes = floor_boxes(floor);
  plot.boxes(boxes.kept_out, "#9aa5b1", 0.45, "inflation", "robot centres kept out");
  plot.boxes(boxes.obstacle, "#2b2b2b", 0.85, "map-obstacles",
             floor.options().unknown_is_free ? "occupied" : "occupied or unknown");
}

std::string describe(const MapFile& map, const InflatedGrid& floor) {
  const OccupancyGrid& g = map.grid;
  const double cell_area_m2 = g.resolution_mm() * g.resolution_mm() * 1e-6;
  char buf[512];
  std::string out;
  std::snprintf(buf, sizeof buf, "map:        %s (image %s)\n", map.yaml_path.string().c_str(),
                map.image_path.filename().string().c_str());
  out += buf;
  std::snprintf(buf, sizeof buf,
                "grid:       %d x %d cells of %g mm, from (%g, %g) to (%g, %g) mm\n", g.width(),
                g.height(), g.resolution_mm(), g.origin_mm().x(), g.origin_mm().y(), g.max_mm().x(),
                g.max_mm().y());
  out += buf;
  std::snprintf(buf, sizeof buf,
                "cells:      %zu free, %zu occupied, %zu unknown (counted as %s)\n",
                g.count(Cell::kFree), g.count(Cell::kOccupied), g.count(Cell::kUnknown),
                map.unknown_is_free ? "free" : "occupied");
  out += buf;
  std::snprintf(buf, sizeof buf, "inflation:  %.1f mm (robot radius %g mm + margin %.1f mm)\n",
                floor.inflation_mm(), floor.options().robot_radius_mm,
                floor.inflation_mm() - floor.options().robot_radius_mm);
  out += buf;
  std::snprintf(buf, sizeof buf,
                "floor:      %.2f m2 where a robot's centre may be, in %zu region%s",
                static_cast<double>(floor.free_cell_count()) * cell_area_m2, floor.region_count(),
                floor.region_count() == 1 ? "" : "s");
  out += buf;
  if (floor.region_count() > 0) {
    std::snprintf(buf, sizeof buf, " (largest %.2f m2)",
                  static_cast<double>(floor.region_size(0)) * cell_area_m2);
    out += buf;
  }
  out += "\ndigest:     " + map.digest + "\n";
  return out;
}

}  // namespace swarm::map
