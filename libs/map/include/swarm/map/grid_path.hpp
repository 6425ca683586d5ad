#pragma once
// Any-angle shortest paths on an inflated grid: Lazy Theta* (Nash, Koenig and Tovey, AAAI 2010)
// over the centres of the free cells, from an exact start point to an exact goal, then every
// corner that a straight segment can skip is dropped. Paths run through doorways and along walls
// without the cell-by-cell zig-zag of A*, and every segment of a returned path is free on the
// grid (InflatedGrid::segment_free), so the robot's body keeps clear of the map's obstacles.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "swarm/map/inflated_grid.hpp"

namespace swarm::map {

/// Length of a polyline.
double path_length(const std::vector<Eigen::Vector2d>& points);

class GridPlanner {
 public:
  /// `grid` must outlive the planner. A planner keeps scratch memory for its searches: use one
  /// per thread.
  explicit GridPlanner(const InflatedGrid& grid);

  /// The path a..b (both included), or nullopt when a or b is blocked or b lies in another free
  /// region than a (nothing connects them).
  std::optional<std::vector<Eigen::Vector2d>> path(const Eigen::Vector2d& a_mm,
                                                   const Eigen::Vector2d& b_mm);

  struct Reach {
    std::vector<Eigen::Vector2d> points;  ///< from a; empty when a itself is blocked
    bool reached = false;                 ///< points end at b
  };
  /// The path a..b; when b cannot be reached, the path to the reachable cell centre nearest to b.
  /// `extra` (one byte per cell, nonzero: blocked as well, e.g. robots stamped in with
  /// InflatedGrid::stamp_discs) narrows the free cells for this search; may be null.
  Reach reach(const Eigen::Vector2d& a_mm, const Eigen::Vector2d& b_mm,
              const std::vector<std::uint8_t>* extra = nullptr);

  /// Cells expanded by the last search (for benchmarks).
  std::size_t last_expansions() const { return expansions_; }

 private:
  /// The parent of the start cell: the exact start point.
  static constexpr std::int32_t kStartPoint = -1;

  Eigen::Vector2d position(std::int32_t node) const;
  /// Neighbour k (0-3 straight, 4-7 diagonal) of c may not be entered diagonally past a blocked
  /// corner.
  bool diagonal_blocked(CellIndex c, int k) const;
  /// Lazy Theta*'s check on expansion: s's assumed parent is not visible from s, so s takes the
  /// closed neighbour that gives it the shortest path.
  void adopt_best_closed_neighbour(std::size_t s);
  /// The path from the start to `end` (and on to b when the search reached it), start first.
  std::vector<Eigen::Vector2d> trace_back(std::int32_t end, bool reached,
                                          const Eigen::Vector2d& b_mm) const;
  bool blocked(CellIndex c) const {
    return grid_.blocked(c) || (extra_ != nullptr && (*extra_)[grid_.grid().index(c)] != 0);
  }
  bool segment_clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  std::vector<Eigen::Vector2d> shortcut(const std::vector<Eigen::Vector2d>& path) const;
  void reset_scratch();
  bool seen(std::size_t i) const { return stamp_[i] == generation_; }

  const InflatedGrid& grid_;
  std::vector<double> g_;
  std::vector<std::int32_t> parent_;
  std::vector<std::uint32_t> stamp_;  ///< == generation_: g_ and parent_ hold this search's
  std::vector<std::uint8_t> closed_;  ///< valid only where seen()
  std::uint32_t generation_ = 0;
  Eigen::Vector2d start_ = Eigen::Vector2d::Zero();
  const std::vector<std::uint8_t>* extra_ = nullptr;  ///< this search's extra blocked cells
  std::size_t expansions_ = 0;
};

}  // namespace swarm::map
