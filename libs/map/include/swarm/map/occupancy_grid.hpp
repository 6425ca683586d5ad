#pragma once
// A floor as an occupancy grid: square cells of one size, each free, occupied or unknown, placed
// in the world frame by the position of the lower-left corner of cell (0, 0). Rows count up from
// the bottom (y grows with the row), unlike the image a map file stores (row 0 at the top).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace swarm::map {

enum class Cell : std::uint8_t { kFree, kOccupied, kUnknown };

struct CellIndex {
  int col = 0;
  int row = 0;
  friend bool operator==(const CellIndex& a, const CellIndex& b) {
    return a.col == b.col && a.row == b.row;
  }
};

class OccupancyGrid {
 public:
  /// cells: width * height values, row by row from the bottom row. Throws std::invalid_argument
  /// on sizes that do not match or a resolution that is not positive (files are checked before).
  OccupancyGrid(int width, int height, double resolution_mm, Eigen::Vector2d origin_mm,
                std::vector<Cell> cells);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_mm() const { return resolution_mm_; }
  /// World position of the lower-left corner of cell (0, 0).
  const Eigen::Vector2d& origin_mm() const { return origin_mm_; }
  Eigen::Vector2d max_mm() const;  ///< upper-right corner of the last cell

  bool contains(CellIndex c) const {
    return c.col >= 0 && c.row >= 0 && c.col < width_ && c.row < height_;
  }
  Cell at(CellIndex c) const { return cells_[index(c)]; }
  std::size_t index(CellIndex c) const {
    return static_cast<std::size_t>(c.row) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.col);
  }
  CellIndex cell_at_index(std::size_t i) const {
    return {static_cast<int>(i % static_cast<std::size_t>(width_)),
            static_cast<int>(i / static_cast<std::size_t>(width_))};
  }
  /// The cell holding p (cells are half-open: [col, col + 1) x [row, row + 1)), or nullopt
  /// outside the grid.
  std::optional<CellIndex> cell_of(const Eigen::Vector2d& p_mm) const;
  Eigen::Vector2d centre_of(CellIndex c) const;
  /// How far a point of a cell can be from the cell's centre (half its diagonal).
  double half_diagonal_mm() const { return resolution_mm_ * 0.7071067811865476; }
  /// p in cell units from the origin (cell (i, j) spans [i, i + 1) x [j, j + 1)).
  Eigen::Vector2d to_cell_units(const Eigen::Vector2d& p_mm) const {
    return (p_mm - origin_mm_) / resolution_mm_;
  }
  std::size_t count(Cell state) const;
  const std::vector<Cell>& cells() const { return cells_; }

 private:
  int width_;
  int height_;
  double resolution_mm_;
  Eigen::Vector2d origin_mm_;
  std::vector<Cell> cells_;
};

/// Distance from p to the nearest obstacle cell's square (occupied, or unknown unless
/// unknown_is_free) or to the grid's edge (off the grid: 0), looking no farther than up_to_mm
/// (which it returns when nothing is nearer). What a robot body of radius R must keep >= R.
double clearance_mm(const OccupancyGrid& grid, const Eigen::Vector2d& p_mm, double up_to_mm,
                    bool unknown_is_free);

}  // namespace swarm::map
