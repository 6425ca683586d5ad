#include "swarm/map/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm::map {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution_mm, Eigen::Vector2d origin_mm,
                             std::vector<Cell> cells)
    : width_(width),
      height_(height),
      resolution_mm_(resolution_mm),
      origin_mm_(std::move(origin_mm)),
      cells_(std::move(cells)) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("OccupancyGrid: empty grid");
  if (!(resolution_mm > 0.0) || !std::isfinite(resolution_mm)) {
    throw std::invalid_argument("OccupancyGrid: resolution must be positive");
  }
  if (cells_.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("OccupancyGrid: cell count does not match width * height");
  }
}

Eigen::Vector2d OccupancyGrid::max_mm() const {
  return origin_mm_ + resolution_mm_ * Eigen::Vector2d(width_, height_);
}

std::optional<CellIndex> OccupancyGrid::cell_of(const Eigen::Vector2d& p_mm) const {
  const Eigen::Vector2d u = to_cell_units(p_mm);
  if (!std::isfinite(u.x()) || !std::isfinite(u.y())) return std::nullopt;
  const CellIndex c{static_cast<int>(std::floor(u.x())), static_cast<int>(std::floor(u.y()))};
  if (u.x() < 0.0 || u.y() < 0.0 || !contains(c)) return std::nullopt;
  return c;
}

Eigen::Vector2d OccupancyGrid::centre_of(CellIndex c) const {
  return origin_mm_ + resolution_mm_ * Eigen::Vector2d(c.col + 0.5, c.row + 0.5);
}

std::size_t OccupancyGrid::count(Cell state) const {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), state));
}

double clearance_mm(const OccupancyGrid& grid, const Eigen::Vector2d& p_mm, double up_to_mm,
                    bool unknown_is_free) {
  const double res = grid.resolution_mm();
  const Eigen::Vector2d u = grid.to_cell_units(p_mm);
  const double to_edge =
      res * std::min({u.x(), u.y(), grid.width() - u.x(), grid.height() - u.y()});
  if (!(to_edge > 0.0)) return 0.0;
  double best = std::min(up_to_mm, to_edge);
  const int reach = static_cast<int>(std::ceil(best / res)) + 1;
  const int c0 = static_cast<int>(std::floor(u.x()));
  const int r0 = static_cast<int>(std::floor(u.y()));
  for (int row = std::max(0, r0 - reach); row <= std::min(grid.height() - 1, r0 + reach); ++row) {
    for (int col = std::max(0, c0 - reach); col <= std::min(grid.width() - 1, c0 + reach); ++col) {
      const Cell s = grid.at({col, row});
      if (s == Cell::kFree || (s == Cell::kUnknown && unknown_is_free)) continue;
      const double dx = std::max(0.0, std::abs(u.x() - (col + 0.5)) - 0.5);
      const double dy = std::max(0.0, std::abs(u.y() - (row + 0.5)) - 0.5);
      best = std::min(best, res * std::hypot(dx, dy));
    }
  }
  return best;
}

}  // namespace swarm::map
