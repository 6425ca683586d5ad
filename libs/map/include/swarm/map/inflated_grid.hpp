#pragma once
// Where a robot's centre may be on an occupancy grid: the grid's occupied cells (and unknown ones,
// unless the map says they are free) and the space outside the grid, grown by the robot's radius
// plus a margin, as navigation2's inflation layer does.
//
// The margin defaults to half a cell's diagonal, which makes the test exact in one direction: a
// cell is blocked when its centre comes closer than radius + margin to an occupied cell's square,
// so every point of a free cell is at least `radius` from every occupied square. A segment whose
// cells (all of them it touches) are free therefore keeps the robot's whole body clear of the
// map's obstacles along its length.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "swarm/map/occupancy_grid.hpp"

namespace swarm::map {

struct InflationOptions {
  double robot_radius_mm = 80.0;
  /// Added to the radius; negative: half the cell's diagonal (see above).
  double margin_mm = -1.0;
  bool unknown_is_free = false;
};

class InflatedGrid {
 public:
  InflatedGrid(OccupancyGrid grid, InflationOptions options);

  const OccupancyGrid& grid() const { return grid_; }
  const InflationOptions& options() const { return options_; }
  /// radius + margin: how far a free cell's centre is from every occupied cell's square.
  double inflation_mm() const { return inflation_mm_; }

  /// An obstacle cell of the map: occupied, or unknown unless the map lets robots through those.
  bool obstacle(CellIndex c) const {
    const Cell s = grid_.at(c);
    return s == Cell::kOccupied || (s == Cell::kUnknown && !options_.unknown_is_free);
  }
  /// Outside the grid counts as blocked.
  bool blocked(CellIndex c) const { return !grid_.contains(c) || blocked_[grid_.index(c)] != 0; }
  bool point_free(const Eigen::Vector2d& p_mm) const;
  /// Every cell the segment touches is free (corners it passes exactly through count both
  /// neighbours).
  bool segment_free(const Eigen::Vector2d& a_mm, const Eigen::Vector2d& b_mm) const;
  std::size_t free_cell_count() const { return free_cells_; }

  /// Marks (in `overlay`, one byte per cell, resized and cleared) the cells whose points may come
  /// closer than radius_mm to one of the centres: other robots, for a search that must keep 2R
  /// from them (GridPlanner::reach).
  void stamp_discs(const std::vector<Eigen::Vector2d>& centres_mm, double radius_mm,
                   std::vector<std::uint8_t>& overlay) const;

  /// Connected regions of free cells (4-neighbours, the moves a path can make without cutting a
  /// corner): the label of c, or -1 when c is blocked. Label 0 is the largest region.
  int region_of(CellIndex c) const { return blocked(c) ? -1 : region_[grid_.index(c)]; }
  int region_of(const Eigen::Vector2d& p_mm) const;
  std::size_t region_count() const { return region_sizes_.size(); }
  std::size_t region_size(int label) const {
    return region_sizes_[static_cast<std::size_t>(label)];
  }

  /// The centre of the free cell of region `region` nearest to p (Euclidean, between centres),
  /// or nullopt when the region has no cell. p itself when it lies in that region.
  std::optional<Eigen::Vector2d> nearest_in_region(const Eigen::Vector2d& p_mm, int region) const;

 private:
  void label_regions();

  OccupancyGrid grid_;
  InflationOptions options_;
  double inflation_mm_ = 0.0;
  std::vector<std::uint8_t> blocked_;
  std::size_t free_cells_ = 0;
  std::vector<int> region_;
  std::vector<std::size_t> region_sizes_;
};

}  // namespace swarm::map
