#include "spot_index.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::field::detail {

SpotIndex::SpotIndex(const std::vector<Eigen::Vector2d>& points) : points_(points) {
  double max_x = -1e300, max_y = -1e300;
  min_x_ = min_y_ = 1e300;
  for (const auto& p : points) {
    min_x_ = std::min(min_x_, p.x());
    min_y_ = std::min(min_y_, p.y());
    max_x = std::max(max_x, p.x());
    max_y = std::max(max_y, p.y());
  }
  if (points.empty()) min_x_ = min_y_ = max_x = max_y = 0.0;
  // About two points per cell on average.
  const double area = std::max(1.0, (max_x - min_x_) * (max_y - min_y_));
  cell_ = std::max(
      1.0, std::sqrt(2.0 * area / static_cast<double>(std::max<std::size_t>(1, points.size()))));
  nx_ = static_cast<int>((max_x - min_x_) / cell_) + 1;
  ny_ = static_cast<int>((max_y - min_y_) / cell_) + 1;
  std::vector<int> cell_of(points.size());
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int cx = std::min(nx_ - 1, static_cast<int>((points[i].x() - min_x_) / cell_));
    const int cy = std::min(ny_ - 1, static_cast<int>((points[i].y() - min_y_) / cell_));
    cell_of[i] = cy * nx_ + cx;
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  order_.resize(points.size());
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) order_[fill[cell_of[i]]++] = static_cast<int>(i);
}

void SpotIndex::k_nearest(const Eigen::Vector2d& p, int k, const Eigen::Vector2d& excluded_centre,
                          double exclusion_radius, std::vector<std::pair<double, int>>& out) const {
  out.clear();
  if (k <= 0 || points_.empty()) return;
  const double excl2 = exclusion_radius < 0.0 ? -1.0 : exclusion_radius * exclusion_radius;
  const int pcx = std::clamp(static_cast<int>(std::floor((p.x() - min_x_) / cell_)), 0, nx_ - 1);
  const int pcy = std::clamp(static_cast<int>(std::floor((p.y() - min_y_) / cell_)), 0, ny_ - 1);
  auto consider = [&](int cx, int cy) {
    const int c = cy * nx_ + cx;
    for (int j = cell_start_[c]; j < cell_start_[c + 1]; ++j) {
      const int i = order_[j];
      if (excl2 >= 0.0 && (points_[i] - excluded_centre).squaredNorm() < excl2) continue;
      const double d2 = (points_[i] - p).squaredNorm();
      if (static_cast<int>(out.size()) < k) {
        out.emplace_back(d2, i);
        std::push_heap(out.begin(), out.end());
      } else if (d2 < out.front().first) {
        std::pop_heap(out.begin(), out.end());
        out.back() = {d2, i};
        std::push_heap(out.begin(), out.end());
      }
    }
  };
  const int max_ring = std::max(nx_, ny_);
  for (int r = 0; r <= max_ring; ++r) {
    for (int cy = pcy - r; cy <= pcy + r; ++cy) {
      if (cy < 0 || cy >= ny_) continue;
      const bool edge_row = (cy == pcy - r || cy == pcy + r);
      for (int cx = pcx - r; cx <= pcx + r; cx += (edge_row ? 1 : 2 * r)) {
        if (cx >= 0 && cx < nx_) consider(cx, cy);
        if (r == 0) break;
      }
    }
    // Every point not yet visited lies in a ring beyond r, at least r cells away from p (also
    // when p is outside the index's box and was clamped to an edge cell).
    const double reach = r * cell_;
    if (static_cast<int>(out.size()) == k && out.front().first <= reach * reach) break;
  }
  std::sort_heap(out.begin(), out.end());
}

}  // namespace swarm::field::detail
