#pragma once
// Robot centres bucketed in a uniform grid, so that "which robots are near this point or this
// segment" costs the few cells around it instead of a pass over the whole swarm (issue 13: the
// planner's neighbour tests made one iteration quadratic in the robot count).
//
// The grid only narrows the candidates; every caller still applies its exact distance test, so
// results are those of the full pass. Candidates come in ascending index order, the order of the
// pass they replace, so sums and first-found choices are bit-for-bit the same.
//
// Points move (Algorithm 2's sweeps, a robot after its turn): move() re-buckets one point. A
// point outside the grid's box is kept in the nearest border cell, which only adds candidates.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bg.hpp"

namespace swarm::planning::detail {

class PointGrid {
 public:
  /// Buckets points[i] as index i, in cells of about cell_mm (larger when the points are spread so
  /// wide that the grid would have many more cells than points).
  PointGrid(const std::vector<Vec2>& points, double cell_mm);

  std::size_t size() const { return points_.size(); }
  const Vec2& point(std::size_t i) const { return points_[i]; }

  void move(std::size_t i, const Vec2& to);

  /// Indices of the points that may lie within `reach` of the box spanned by a and b (a superset),
  /// ascending; `out` is cleared first.
  void candidates(const Vec2& a, const Vec2& b, double reach, std::vector<std::size_t>& out) const;
  std::vector<std::size_t> candidates(const Vec2& a, const Vec2& b, double reach) const {
    std::vector<std::size_t> out;
    candidates(a, b, reach, out);
    return out;
  }

 private:
  std::size_t cell_of(const Vec2& p) const;
  int column(double x) const;
  int row(double y) const;

  std::vector<Vec2> points_;
  std::vector<std::size_t> cell_;                  ///< cell_[i]: the cell point i is in
  std::vector<std::vector<std::uint32_t>> cells_;  ///< row-major, columns_ x rows_
  Vec2 origin_ = Vec2::Zero();
  double cell_mm_ = 1.0;
  int columns_ = 1;
  int rows_ = 1;
};

}  // namespace swarm::planning::detail
