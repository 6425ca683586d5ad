// Any-angle paths: through a doorway when there is one, refused when there is none, never through
// an inflated cell, and no longer than the 8-connected shortest path on the same grid.
#include "swarm/map/grid_path.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <queue>
#include <random>

#include "map/test_grids.hpp"
#include "swarm/map/map_file.hpp"

namespace swarm::map {
namespace {

const std::string kFlat = std::string(SWARM_SHARED_DIR) + "/data/maps/flat.yaml";

void expect_free_path(const InflatedGrid& g, const std::vector<Eigen::Vector2d>& path) {
  ASSERT_GE(path.size(), 2u);
  for (std::size_t k = 1; k < path.size(); ++k) {
    EXPECT_TRUE(g.segment_free(path[k - 1], path[k])) << "segment " << k;
    // Every 5 mm along it: on a free cell.
    const int steps = static_cast<int>((path[k] - path[k - 1]).norm() / 5.0) + 1;
    for (int s = 0; s <= steps; ++s) {
      const Eigen::Vector2d p = path[k - 1] + (path[k] - path[k - 1]) * (double(s) / steps);
      ASSERT_TRUE(g.point_free(p)) << "segment " << k << " step " << s;
    }
  }
}

/// 8-connected Dijkstra between cell centres (no corner cutting): the baseline an any-angle
/// path must not be longer than.
double grid_dijkstra(const InflatedGrid& g, CellIndex a, CellIndex b) {
  const OccupancyGrid& grid = g.grid();
  std::vector<double> dist(grid.cells().size(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  dist[grid.index(a)] = 0;
  open.push({0, grid.index(a)});
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  const int dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const CellIndex c = grid.cell_at_index(i);
    if (c == b) return d;
    for (int k = 0; k < 8; ++k) {
      const CellIndex n{c.col + dx[k], c.row + dy[k]};
      if (g.blocked(n)) continue;
      if (k >= 4 && (g.blocked({c.col + dx[k], c.row}) || g.blocked({c.col, c.row + dy[k]})))
        continue;
      const double nd = d + grid.resolution_mm() * (k >= 4 ? std::sqrt(2.0) : 1.0);
      if (nd < dist[grid.index(n)]) {
        dist[grid.index(n)] = nd;
        open.push({nd, grid.index(n)});
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

TEST(GridPath, GoesThroughTheDoorwayWhenThereIsOne) {
  const InflatedGrid g(test::wall_with_door(60, 40, 40.0, 30, 8), {80.0, -1.0, false});
  GridPlanner planner(g);
  const Eigen::Vector2d a(400, 300), b(2000, 1300);
  const auto path = planner.path(a, b);
  ASSERT_TRUE(path.has_value());
  expect_free_path(g, *path);
  EXPECT_EQ(path->front(), a);
  EXPECT_EQ(path->back(), b);
  // It crosses the wall's column within the doorway (rows 16..23, 640..960 mm).
  bool crossed = false;
  for (std::size_t k = 1; k < path->size(); ++k) {
    const Eigen::Vector2d p = (*path)[k - 1], q = (*path)[k];
    if ((p.x() - 1220) * (q.x() - 1220) <= 0 && p.x() != q.x()) {
      const double y = p.y() + (q.y() - p.y()) * (1220 - p.x()) / (q.x() - p.x());
      EXPECT_GT(y, 640);
      EXPECT_LT(y, 960);
      crossed = true;
    }
  }
  EXPECT_TRUE(crossed);
  // Any-angle: a handful of corners, not one per cell; not longer than the grid's own path.
  EXPECT_LE(path->size(), 4u);
  EXPECT_GT(path_length(*path), (b - a).norm());
  const double baseline = grid_dijkstra(g, *g.grid().cell_of(a), *g.grid().cell_of(b));
  EXPECT_LE(path_length(*path), baseline + 1e-6);
}

TEST(GridPath, IsRefusedWhenThereIsNoDoorwayOrItIsTooNarrow) {
  for (int door : {0, 5}) {
    const InflatedGrid g(test::wall_with_door(60, 40, 40.0, 30, door), {80.0, -1.0, false});
    GridPlanner planner(g);
    EXPECT_FALSE(planner.path({400, 300}, {2000, 1300}).has_value()) << door;
    // Within one side it still plans.
    EXPECT_TRUE(planner.path({400, 300}, {900, 1300}).has_value()) << door;
  }
}

TEST(GridPath, StartOrGoalOnABlockedCellIsRefusedAndAVisibleGoalIsOneSegment) {
  const InflatedGrid g(test::wall_with_door(60, 40, 40.0, 30, 8), {80.0, -1.0, false});
  GridPlanner planner(g);
  EXPECT_FALSE(planner.path({1220, 300}, {400, 300}).has_value());
  EXPECT_FALSE(planner.path({400, 300}, {1220, 300}).has_value());
  EXPECT_FALSE(planner.path({400, 300}, {-100, 300}).has_value());
  const auto straight = planner.path({400, 300}, {900, 1300});
  ASSERT_TRUE(straight.has_value());
  EXPECT_EQ(straight->size(), 2u);
}

TEST(GridPath, StampedRobotsAreKeptAtTheirDistanceAndCanCloseADoorway) {
  const InflatedGrid g(test::wall_with_door(60, 40, 40.0, 30, 12), {80.0, -1.0, false});
  GridPlanner planner(g);
  const Eigen::Vector2d a(400, 800), b(2000, 800);
  // A robot standing in the open room on the straight line: the path bends around it by 2R.
  std::vector<std::uint8_t> overlay;
  const Eigen::Vector2d standing(800, 800);
  g.stamp_discs({standing}, 160.0, overlay);
  const auto around = planner.reach(a, b, &overlay);
  ASSERT_TRUE(around.reached);
  expect_free_path(g, around.points);
  for (std::size_t k = 1; k < around.points.size(); ++k) {
    const Eigen::Vector2d p = around.points[k - 1], q = around.points[k];
    const double t = std::clamp((standing - p).dot(q - p) / (q - p).squaredNorm(), 0.0, 1.0);
    EXPECT_GE((p + t * (q - p) - standing).norm(), 160.0 - 1e-9) << k;
  }
  // A robot in the doorway: b cannot be reached; the path ends at the reachable cell nearest to
  // b, on a's side of the wall, and keeps 2R from the robot.
  g.stamp_discs({Eigen::Vector2d(1220, 820)}, 160.0, overlay);
  const auto stopped = planner.reach(a, b, &overlay);
  EXPECT_FALSE(stopped.reached);
  ASSERT_FALSE(stopped.points.empty());
  EXPECT_EQ(stopped.points.front(), a);
  EXPECT_LT(stopped.points.back().x(), 1220.0);
  EXPECT_GE((stopped.points.back() - Eigen::Vector2d(1220, 820)).norm(), 160.0);
  // Without the overlay the same search goes through.
  EXPECT_TRUE(planner.reach(a, b).reached);
  // A blocked start gives nothing.
  EXPECT_TRUE(planner.reach({1220, 100}, b).points.empty());
}

TEST(GridPath, OnTheFlatPathsAreFreeAndNoLongerThanTheGridsShortest) {
  const MapFile map = load_map_file(kFlat);
  const InflatedGrid g(map.grid, {80.0, -1.0, map.unknown_is_free});
  // The flat's floor is one region that holds most of its free cells (specks of free space
  // inside furniture and behind walls are the rest).
  ASSERT_GE(g.region_count(), 1u);
  EXPECT_GT(g.region_size(0), g.free_cell_count() * 9 / 10);
  GridPlanner planner(g);
  std::vector<std::size_t> floor;
  for (std::size_t i = 0; i < g.grid().cells().size(); ++i) {
    if (g.region_of(g.grid().cell_at_index(i)) == 0) floor.push_back(i);
  }
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::size_t> pick(0, floor.size() - 1);
  int bent = 0;
  for (int k = 0; k < 25; ++k) {
    const CellIndex ca = g.grid().cell_at_index(floor[pick(rng)]);
    const CellIndex cb = g.grid().cell_at_index(floor[pick(rng)]);
    const Eigen::Vector2d a = g.grid().centre_of(ca) + Eigen::Vector2d(7, -11);
    const Eigen::Vector2d b = g.grid().centre_of(cb) + Eigen::Vector2d(-13, 3);
    const auto path = planner.path(a, b);
    ASSERT_TRUE(path.has_value()) << k;
    expect_free_path(g, *path);
    if (path->size() > 2) ++bent;
    // The start and goal are off their cells' centres by < 18 mm each.
    EXPECT_LE(path_length(*path), grid_dijkstra(g, ca, cb) + 36.0) << k;
  }
  EXPECT_GT(bent, 5);  // the flat's walls bend most paths between random spots
}

}  // namespace
}  // namespace swarm::map
