// Inflation against hand-made grids, and the property that makes it safe: every point of every
// free cell (and of every free segment) keeps the robot's radius from every occupied cell.
#include "swarm/map/inflated_grid.hpp"

#include <gtest/gtest.h>

#include <random>

#include "map/test_grids.hpp"

namespace swarm::map {
namespace {

using test::grid_from_picture;

std::vector<std::string> picture_of(const InflatedGrid& g) {
  std::vector<std::string> rows;
  for (int r = g.grid().height() - 1; r >= 0; --r) {
    std::string line;
    for (int c = 0; c < g.grid().width(); ++c) line += g.blocked({c, r}) ? '#' : '.';
    rows.push_back(line);
  }
  return rows;
}

/// Distance from p to the square of cell c.
double distance_to_cell(const OccupancyGrid& g, CellIndex c, const Eigen::Vector2d& p) {
  const Eigen::Vector2d centre = g.centre_of(c);
  const double half = g.resolution_mm() / 2;
  const double dx = std::max(0.0, std::abs(p.x() - centre.x()) - half);
  const double dy = std::max(0.0, std::abs(p.y() - centre.y()) - half);
  return std::hypot(dx, dy);
}

double clearance(const OccupancyGrid& g, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < g.cells().size(); ++i) {
    if (g.cells()[i] == Cell::kFree) continue;
    best = std::min(best, distance_to_cell(g, g.cell_at_index(i), p));
  }
  return best;
}

OccupancyGrid random_grid(int w, int h, double res, double occupied, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution hit(occupied);
  std::vector<Cell> cells(static_cast<std::size_t>(w * h));
  for (auto& c : cells) c = hit(rng) ? Cell::kOccupied : Cell::kFree;
  return OccupancyGrid(w, h, res, Eigen::Vector2d(-300, 150), std::move(cells));
}

TEST(OccupancyGrid, ClearanceIsTheDistanceToTheNearestObstacleSquareOrTheEdge) {
  const OccupancyGrid grid = random_grid(30, 20, 40.0, 0.05, 5);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> ux(grid.origin_mm().x(), grid.max_mm().x());
  std::uniform_real_distribution<double> uy(grid.origin_mm().y(), grid.max_mm().y());
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    const Eigen::Vector2d u = grid.to_cell_units(p);
    const double edge =
        40.0 * std::min({u.x(), u.y(), grid.width() - u.x(), grid.height() - u.y()});
    const double expected = std::min({clearance(grid, p), edge, 150.0});
    EXPECT_NEAR(clearance_mm(grid, p, 150.0, false), expected, 1e-9) << p.transpose();
  }
  EXPECT_EQ(clearance_mm(grid, grid.origin_mm() - Eigen::Vector2d(1, 1), 150.0, false), 0.0);
}

TEST(InflatedGrid, OneOccupiedCellGrowsByTheRadiusAndTheBorderIsAWall) {
  // 10 mm cells, radius 15 mm, no margin: 1.5 cells from the occupied square.
  const InflatedGrid g(grid_from_picture({".............", ".............", ".............",
                                          ".............", "......#......", ".............",
                                          ".............", ".............", "............."},
                                         10.0),
                       {15.0, 0.0, false});
  EXPECT_EQ(picture_of(g),
            (std::vector<std::string>{"#############", "#...........#", "#...........#",
                                      "#....###....#", "#....###....#", "#....###....#",
                                      "#...........#", "#...........#", "#############"}));
  EXPECT_DOUBLE_EQ(g.inflation_mm(), 15.0);
  EXPECT_EQ(g.free_cell_count(), 11u * 7u - 9u);
}

TEST(InflatedGrid, TheRoundedCornersOfALargerRadius) {
  // Radius 25 mm at 10 mm cells: 2.5 cells; the diagonal neighbour at (2, 2) is 1.5 * sqrt(2)
  // = 2.12 cells from the square (blocked), the one at (3, 1) is 2.55 cells (free).
  const InflatedGrid g(
      grid_from_picture(
          {"...........", "...........", "...........", "...........", "...........", ".....#.....",
           "...........", "...........", "...........", "...........", "..........."},
          10.0),
      {25.0, 0.0, false});
  EXPECT_TRUE(g.blocked({7, 7}));
  EXPECT_TRUE(g.blocked({3, 3}));
  EXPECT_FALSE(g.blocked({8, 6}));
  EXPECT_FALSE(g.blocked({5, 8}));  // straight up 3 cells: 2.5 cells from the square, not closer
  EXPECT_TRUE(g.blocked({5, 7}));
}

TEST(InflatedGrid, UnknownCellsAreObstaclesUnlessTheMapSaysFree) {
  const auto picture = std::vector<std::string>{"..........", "..........", "....??....",
                                                "..........", ".........."};
  const InflatedGrid occupied(grid_from_picture(picture, 10.0), {5.0, 0.0, false});
  const InflatedGrid free(grid_from_picture(picture, 10.0), {5.0, 0.0, true});
  EXPECT_TRUE(occupied.blocked({4, 2}));
  EXPECT_FALSE(free.blocked({4, 2}));
  EXPECT_LT(occupied.free_cell_count(), free.free_cell_count());
}

TEST(InflatedGrid, EveryPointOfAFreeCellKeepsTheRadiusWithTheDefaultMargin) {
  const OccupancyGrid grid = random_grid(36, 28, 40.0, 0.06, 7);
  const InflatedGrid g(grid, {80.0, -1.0, false});
  EXPECT_NEAR(g.inflation_mm(), 80.0 + 20.0 * std::sqrt(2.0), 1e-9);
  int free_cells = 0;
  for (int r = 0; r < grid.height(); ++r) {
    for (int c = 0; c < grid.width(); ++c) {
      const Eigen::Vector2d centre = grid.centre_of({c, r});
      const double to_obstacle = clearance(grid, centre);
      if (!g.blocked({c, r})) {
        ++free_cells;
        EXPECT_GE(to_obstacle, g.inflation_mm() - 1e-9) << c << "," << r;
        // The cell's corners are the farthest its points get from the centre.
        for (double sx : {-20.0, 20.0}) {
          for (double sy : {-20.0, 20.0}) {
            EXPECT_GE(clearance(grid, centre + Eigen::Vector2d(sx, sy)), 80.0 - 1e-9);
          }
        }
      } else {
        // Blocked: an obstacle or the map's edge is closer than the inflation (no cell is
        // blocked for nothing).
        const Eigen::Vector2d u = grid.to_cell_units(centre);
        const double to_edge =
            40.0 * std::min({u.x(), u.y(), grid.width() - u.x(), grid.height() - u.y()});
        EXPECT_TRUE(to_obstacle < g.inflation_mm() || to_edge < g.inflation_mm()) << c << "," << r;
      }
    }
  }
  EXPECT_GT(free_cells, 50);
}

TEST(InflatedGrid, AFreeSegmentKeepsTheRadiusAlongItsWholeLength) {
  const OccupancyGrid grid = random_grid(40, 30, 40.0, 0.03, 11);
  const InflatedGrid g(grid, {80.0, -1.0, false});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(grid.origin_mm().x(), grid.max_mm().x());
  std::uniform_real_distribution<double> uy(grid.origin_mm().y(), grid.max_mm().y());
  int free_segments = 0;
  int blocked_segments = 0;
  for (int k = 0; k < 3000 && free_segments < 60; ++k) {
    const Eigen::Vector2d a(ux(rng), uy(rng));
    const Eigen::Vector2d b = a + Eigen::Vector2d(ux(rng) - ux(rng), uy(rng) - uy(rng)) * 0.3;
    if (!g.point_free(a)) continue;
    if (!g.segment_free(a, b)) {
      ++blocked_segments;
      continue;
    }
    ++free_segments;
    const int steps = static_cast<int>((b - a).norm()) + 1;
    for (int s = 0; s <= steps; ++s) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(s) / steps);
      ASSERT_GE(clearance(grid, p), 80.0 - 1e-9) << "segment " << k << " at step " << s;
    }
  }
  EXPECT_GE(free_segments, 60);
  EXPECT_GT(blocked_segments, 0);
}

TEST(InflatedGrid, ASegmentThroughACornerBetweenTwoBlockedCellsIsNotFree) {
  // Two blocked cells touching at one corner; no margin, radius tiny: only those two cells.
  const InflatedGrid g(
      grid_from_picture({"......", "......", "...#..", "..#...", "......", "......"}, 10.0),
      {0.1, 0.0, false});
  ASSERT_FALSE(g.blocked({2, 3}));
  ASSERT_FALSE(g.blocked({3, 2}));
  // From the centre of (2, 3) to the centre of (3, 2): exactly through the shared corner.
  EXPECT_FALSE(g.segment_free({25, 35}, {35, 25}));
  // Through a corner of free cells only.
  EXPECT_TRUE(g.segment_free({15, 45}, {25, 35}));
  EXPECT_FALSE(g.segment_free({15, 45}, {45, 15}));
  // Straight along a free row and off the map.
  EXPECT_TRUE(g.segment_free({15, 15}, {45, 15}));
  EXPECT_FALSE(g.segment_free({15, 15}, {75, 15}));
}

TEST(InflatedGrid, RegionsAreSplitByAWallAndJoinedByAWideEnoughDoor) {
  const InflatedGrid closed(test::wall_with_door(60, 40, 40.0, 30, 0), {80.0, -1.0, false});
  EXPECT_EQ(closed.region_count(), 2u);
  EXPECT_NE(closed.region_of(Eigen::Vector2d(400, 800)),
            closed.region_of(Eigen::Vector2d(2000, 800)));
  const InflatedGrid narrow(test::wall_with_door(60, 40, 40.0, 30, 5), {80.0, -1.0, false});
  EXPECT_EQ(narrow.region_count(), 2u);
  const InflatedGrid open(test::wall_with_door(60, 40, 40.0, 30, 8), {80.0, -1.0, false});
  EXPECT_EQ(open.region_count(), 1u);
  EXPECT_EQ(open.region_of(Eigen::Vector2d(400, 800)), 0);
  EXPECT_EQ(open.region_of(Eigen::Vector2d(2000, 800)), 0);
  EXPECT_EQ(open.region_of(Eigen::Vector2d(1220, 100)), -1);  // in the inflated wall
}

TEST(InflatedGrid, NearestInRegionFindsTheClosestFreeCentre) {
  const InflatedGrid g(test::wall_with_door(60, 40, 40.0, 30, 0), {80.0, -1.0, false});
  const int left = g.region_of(Eigen::Vector2d(400, 800));
  const int right = g.region_of(Eigen::Vector2d(2000, 800));
  // A point inside the wall: the nearest free centre on each side, 4 cells from the wall's
  // column (2.71 cells of inflation from its squares block 3 on either side).
  const auto l = g.nearest_in_region({1220, 810}, left);
  const auto r = g.nearest_in_region({1220, 810}, right);
  ASSERT_TRUE(l && r);
  EXPECT_NEAR(l->x(), 26 * 40 + 20, 1e-9);
  EXPECT_NEAR(r->x(), 34 * 40 + 20, 1e-9);
  EXPECT_NEAR(l->y(), 820, 1e-9);
  // A free point of the region is its own nearest; a point off the map finds the region's edge.
  EXPECT_EQ(*g.nearest_in_region({400, 800}, left), Eigen::Vector2d(400, 800));
  const auto off = g.nearest_in_region({-500, 800}, left);
  ASSERT_TRUE(off);
  EXPECT_NEAR(off->x(), 3 * 40 + 20, 1e-9);
  EXPECT_FALSE(g.nearest_in_region({400, 800}, 7).has_value());
}

}  // namespace
}  // namespace swarm::map
