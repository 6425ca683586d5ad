#pragma once
// How far apart two places of a floor are for a robot: the length of the shortest way between them
// through the free cells (doorways included), not the straight line through a wall. Dijkstra
// (Boost.Graph) over a coarse grid laid on an InflatedGrid's region, from many sources at once, so
// that one search answers "how far is each of these points from the nearest of those" (a robot to
// every candidate of a search, every sample so far to every candidate).
//
// Accuracy: a coarse cell is free when any of its fine cells lies on the region; moves go to the
// 16 neighbours (the 8 around and the knight's moves, only past free cells), so in the open a
// distance is the straight line's or up to 2.7 % longer, plus at most a coarse cell's half
// diagonal at each end; round corners the coarse cells add a little more (on the flat's map,
// within 5 % of GridPlanner's path plus two coarse cells, tests/map/floor_distances_test.cpp).
// Meant for costs and cover rules; the paths the robots drive come from GridPlanner.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "swarm/map/inflated_grid.hpp"

namespace swarm::map {

class FloorDistances {
 public:
  /// The coarse grid over `grid`'s region `region`, cells of about cell_mm (a whole number of the
  /// grid's cells, at least one). Immutable afterwards: from() may run on several threads at once.
  FloorDistances(const InflatedGrid& grid, int region, double cell_mm);
  ~FloorDistances();
  FloorDistances(const FloorDistances&) = delete;
  FloorDistances& operator=(const FloorDistances&) = delete;

  /// For each target, the length (mm) of the shortest way to it from the nearest source; +inf
  /// for a target off the region or where no source connects (sources off the region are left out).
  std::vector<double> from(const std::vector<Eigen::Vector2d>& sources,
                           const std::vector<Eigen::Vector2d>& targets) const;

  double cell_mm() const { return cell_mm_; }
  std::size_t free_cells() const;

 private:
  struct Graph;
  /// The coarse cell's vertex, or -1 when p is off the grid or its coarse cell is not free.
  long vertex_of(const Eigen::Vector2d& p_mm) const;
  Eigen::Vector2d centre_of(long vertex) const;

  Eigen::Vector2d origin_mm_;
  double cell_mm_ = 0.0;
  int cols_ = 0;
  int rows_ = 0;
  std::vector<long> vertex_;  ///< per coarse cell (row by row): its vertex, or -1
  std::vector<int> cell_;     ///< per vertex: its coarse cell
  std::unique_ptr<Graph> graph_;
};

}  // namespace swarm::map
