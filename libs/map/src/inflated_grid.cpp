#include "swarm/map/inflated_grid.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>

#include "traversal.hpp"

namespace swarm::map {
namespace {

/// Offsets (in cells) of the cells whose centre is closer than `reach` cells to the square of the
/// cell at (0, 0).
std::vector<CellIndex> stamp_offsets(double reach) {
  std::vector<CellIndex> offsets;
  const int n = static_cast<int>(std::ceil(reach + 0.5));
  for (int dy = -n; dy <= n; ++dy) {
    for (int dx = -n; dx <= n; ++dx) {
      const double gx = std::max(0.0, std::abs(dx) - 0.5);
      const double gy = std::max(0.0, std::abs(dy) - 0.5);
      if (gx * gx + gy * gy < reach * reach) offsets.push_back({dx, dy});
    }
  }
  return offsets;
}

}  // namespace

InflatedGrid::InflatedGrid(OccupancyGrid grid, InflationOptions options)
    : grid_(std::move(grid)), options_(options) {
  const double res = grid_.resolution_mm();
  const double margin = options_.margin_mm < 0.0 ? grid_.half_diagonal_mm() : options_.margin_mm;
  inflation_mm_ = options_.robot_radius_mm + margin;
  const double reach = inflation_mm_ / res;  // in cells
  const int w = grid_.width();
  const int h = grid_.height();
  blocked_.assign(grid_.cells().size(), 0);
  auto is_obstacle = [&](CellIndex c) { return grid_.contains(c) && obstacle(c); };
  // Only an obstacle cell with a non-obstacle neighbour can be the nearest obstacle of a free
  // point, so stamping those covers everything the interior ones would.
  const std::vector<CellIndex> offsets = stamp_offsets(reach);
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const CellIndex c{col, row};
      if (!is_obstacle(c)) continue;
      blocked_[grid_.index(c)] = 1;
      const bool edge = !is_obstacle({col - 1, row}) || !is_obstacle({col + 1, row}) ||
                        !is_obstacle({col, row - 1}) || !is_obstacle({col, row + 1});
      if (!edge) continue;
      for (const CellIndex& d : offsets) {
        const CellIndex t{col + d.col, row + d.row};
        if (grid_.contains(t)) blocked_[grid_.index(t)] = 1;
      }
    }
  }
  // Beyond the grid nothing is known: its border is a wall too (a centre within the inflation of
  // the border would put the robot's body off the map).
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const double to_wall = std::min({col + 0.5, row + 0.5, w - col - 0.5, h - row - 0.5});
      if (to_wall < reach)
        blocked_[static_cast<std::size_t>(row) * static_cast<std::size_t>(w) +
                 static_cast<std::size_t>(col)] = 1;
    }
  }
  free_cells_ = static_cast<std::size_t>(std::count(blocked_.begin(), blocked_.end(), 0));
  label_regions();
}

bool InflatedGrid::point_free(const Eigen::Vector2d& p_mm) const {
  const auto c = grid_.cell_of(p_mm);
  return c && !blocked(*c);
}

bool InflatedGrid::segment_free(const Eigen::Vector2d& a_mm, const Eigen::Vector2d& b_mm) const {
  return detail::segment_cells_clear(grid_, a_mm, b_mm, [this](CellIndex c) { return blocked(c); });
}

void InflatedGrid::stamp_discs(const std::vector<Eigen::Vector2d>& centres_mm, double radius_mm,
                               std::vector<std::uint8_t>& overlay) const {
  overlay.assign(grid_.cells().size(), 0);
  const double res = grid_.resolution_mm();
  const double reach =
      radius_mm + grid_.half_diagonal_mm();  // every point of a free cell keeps radius
  for (const Eigen::Vector2d& centre : centres_mm) {
    const Eigen::Vector2d u = grid_.to_cell_units(centre);
    const int r = static_cast<int>(std::ceil(reach / res)) + 1;
    const int c0 = static_cast<int>(std::floor(u.x()));
    const int r0 = static_cast<int>(std::floor(u.y()));
    for (int row = std::max(0, r0 - r); row <= std::min(grid_.height() - 1, r0 + r); ++row) {
      for (int col = std::max(0, c0 - r); col <= std::min(grid_.width() - 1, c0 + r); ++col) {
        if ((grid_.centre_of({col, row}) - centre).norm() < reach)
          overlay[grid_.index({col, row})] = 1;
      }
    }
  }
}

void InflatedGrid::label_regions() {
  region_.assign(blocked_.size(), -1);
  std::vector<std::size_t> sizes;
  std::deque<std::size_t> queue;
  for (std::size_t start = 0; start < blocked_.size(); ++start) {
    if (blocked_[start] || region_[start] >= 0) continue;
    const int label = static_cast<int>(sizes.size());
    std::size_t size = 0;
    region_[start] = label;
    queue.push_back(start);
    while (!queue.empty()) {
      const std::size_t i = queue.front();
      queue.pop_front();
      ++size;
      const CellIndex c = grid_.cell_at_index(i);
      for (const CellIndex n : {CellIndex{c.col - 1, c.row}, CellIndex{c.col + 1, c.row},
                                CellIndex{c.col, c.row - 1}, CellIndex{c.col, c.row + 1}}) {
        if (blocked(n)) continue;
        const std::size_t j = grid_.index(n);
        if (region_[j] >= 0) continue;
        region_[j] = label;
        queue.push_back(j);
      }
    }
    sizes.push_back(size);
  }
  // Relabel by size, largest first, so that label 0 is the main floor.
  std::vector<int> order(sizes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return sizes[static_cast<std::size_t>(a)] > sizes[static_cast<std::size_t>(b)];
  });
  std::vector<int> rank(sizes.size());
  region_sizes_.resize(sizes.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    rank[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
    region_sizes_[k] = sizes[static_cast<std::size_t>(order[k])];
  }
  for (int& label : region_) {
    if (label >= 0) label = rank[static_cast<std::size_t>(label)];
  }
}

int InflatedGrid::region_of(const Eigen::Vector2d& p_mm) const {
  const auto c = grid_.cell_of(p_mm);
  return c ? region_of(*c) : -1;
}

std::optional<Eigen::Vector2d> InflatedGrid::nearest_in_region(const Eigen::Vector2d& p_mm,
                                                               int region) const {
  if (region < 0 || static_cast<std::size_t>(region) >= region_sizes_.size()) return std::nullopt;
  if (region_of(p_mm) == region) return p_mm;
  // Rings of growing Chebyshev radius around p's (possibly off-grid) cell; a ring at radius k
  // holds no centre closer than (k - 1) cells, so the search stops once that exceeds the best.
  const Eigen::Vector2d u = grid_.to_cell_units(p_mm);
  const int pc = static_cast<int>(std::floor(u.x()));
  const int pr = static_cast<int>(std::floor(u.y()));
  const int w = grid_.width();
  const int h = grid_.height();
  const int max_k = std::max({std::abs(pc) + w, std::abs(pr) + h});
  double best = std::numeric_limits<double>::infinity();
  std::optional<CellIndex> best_cell;
  auto consider = [&](int col, int row) {
    const CellIndex c{col, row};
    if (!grid_.contains(c) || region_of(c) != region) return;
    const double dx = col + 0.5 - u.x();
    const double dy = row + 0.5 - u.y();
    const double d2 = dx * dx + dy * dy;
    if (d2 < best) {
      best = d2;
      best_cell = c;
    }
  };
  for (int k = 0; k <= max_k; ++k) {
    if (best_cell && (k - 1.0) * (k - 1.0) > best) break;
    if (k == 0) {
      consider(pc, pr);
      continue;
    }
    for (int i = -k; i <= k; ++i) {
      consider(pc + i, pr - k);
      consider(pc + i, pr + k);
    }
    for (int i = -k + 1; i <= k - 1; ++i) {
      consider(pc - k, pr + i);
      consider(pc + k, pr + i);
    }
  }
  if (!best_cell) return std::nullopt;
  return grid_.centre_of(*best_cell);
}

}  // namespace swarm::map
