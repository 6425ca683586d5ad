#include "point_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace swarm::planning::detail {
namespace {

/// Cells per point at most: more would cost memory and time to clear for nothing.
constexpr double kCellsPerPoint = 4.0;

/// The cell index of coordinate v (origin o, size c) clamped to [0, count - 1].
int clamped_cell(double v, double o, double c, int count) {
  const double k = std::floor((v - o) / c);
  if (!(k > 0.0)) return 0;  // also NaN
  if (k >= count - 1) return count - 1;
  return static_cast<int>(k);
}

}  // namespace

PointGrid::PointGrid(const std::vector<Vec2>& points, double cell_mm)
    : points_(points), cell_(points.size()) {
  if (!points_.empty()) {
    Vec2 lo = points_.front();
    Vec2 hi = points_.front();
    for (const Vec2& p : points_) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    origin_ = lo;
    const Vec2 span = hi - lo;
    const double most = std::max(16.0, kCellsPerPoint * static_cast<double>(points_.size()));
    cell_mm_ = std::max(cell_mm, 1e-3);
    // Grow the cells until the grid holds at most `most` of them.
    while ((std::floor(span.x() / cell_mm_) + 1.0) * (std::floor(span.y() / cell_mm_) + 1.0) >
           most) {
      cell_mm_ *= 2.0;
    }
    columns_ = static_cast<int>(std::floor(span.x() / cell_mm_)) + 1;
    rows_ = static_cast<int>(std::floor(span.y() / cell_mm_)) + 1;
  }
  cells_.resize(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_));
  for (std::size_t i = 0; i < points_.size(); ++i) {
    cell_[i] = cell_of(points_[i]);
    cells_[cell_[i]].push_back(static_cast<std::uint32_t>(i));
  }
}

int PointGrid::column(double x) const { return clamped_cell(x, origin_.x(), cell_mm_, columns_); }
int PointGrid::row(double y) const { return clamped_cell(y, origin_.y(), cell_mm_, rows_); }

std::size_t PointGrid::cell_of(const Vec2& p) const {
  return static_cast<std::size_t>(row(p.y())) * static_cast<std::size_t>(columns_) +
         static_cast<std::size_t>(column(p.x()));
}

void PointGrid::move(std::size_t i, const Vec2& to) {
  points_[i] = to;
  const std::size_t next = cell_of(to);
  if (next == cell_[i]) return;
  auto& old = cells_[cell_[i]];
  old.erase(std::find(old.begin(), old.end(), static_cast<std::uint32_t>(i)));
  cells_[next].push_back(static_cast<std::uint32_t>(i));
  cell_[i] = next;
}

void PointGrid::candidates(const Vec2& a, const Vec2& b, double reach,
                           std::vector<std::size_t>& out) const {
  out.clear();
  const int c0 = column(std::min(a.x(), b.x()) - reach);
  const int c1 = column(std::max(a.x(), b.x()) + reach);
  const int r0 = row(std::min(a.y(), b.y()) - reach);
  const int r1 = row(std::max(a.y(), b.y()) + reach);
  const auto cells = static_cast<std::size_t>(c1 - c0 + 1) * static_cast<std::size_t>(r1 - r0 + 1);
  if (cells >= points_.size()) {  // a box over most of the grid: everyone, already in order
    out.resize(points_.size());
    std::iota(out.begin(), out.end(), std::size_t{0});
    return;
  }
  for (int r = r0; r <= r1; ++r) {
    const std::size_t base = static_cast<std::size_t>(r) * static_cast<std::size_t>(columns_);
    for (int c = c0; c <= c1; ++c) {
      for (std::uint32_t i : cells_[base + static_cast<std::size_t>(c)]) out.push_back(i);
    }
  }
  std::sort(out.begin(), out.end());
}

}  // namespace swarm::planning::detail
