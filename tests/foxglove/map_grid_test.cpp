// The floor map as Foxglove's Grid: one byte a cell, row 0 at the bottom, in metres from the
// map's origin; obstacle, kept-out and free cells where the inflated map has them.
#include "swarm/foxglove/map_grid.hpp"

#include <gtest/gtest.h>

#include "map/test_grids.hpp"

namespace swarm::foxglove {
namespace {

TEST(MapGrid, EveryCellOfTheInflatedMapInRowsFromTheBottomInMetres) {
  // 10 x 6 cells of 40 mm from (-200, 100) mm; an obstacle at the bottom-left cell and a wall
  // at column 7 except its top row.
  const auto cells = map::test::grid_from_picture(
      {
          ".......#..",
          ".......#..",
          ".......#..",
          ".......#..",
          ".......#..",
          "#.........",
      },
      40.0, Eigen::Vector2d(-200, 100));
  const map::InflatedGrid floor(cells, {30.0, -1.0, false});
  const ::foxglove::Grid g = map_grid(floor, 2'500'000'000);
  EXPECT_EQ(g.timestamp().sec(), 2u);
  EXPECT_EQ(g.timestamp().nsec(), 500'000'000u);
  EXPECT_EQ(g.frame_id(), "arena");
  EXPECT_DOUBLE_EQ(g.pose().position().x(), -0.2);
  EXPECT_DOUBLE_EQ(g.pose().position().y(), 0.1);
  EXPECT_DOUBLE_EQ(g.cell_size().x(), 0.04);
  EXPECT_EQ(g.column_count(), 10u);
  EXPECT_EQ(g.cell_stride(), 1u);
  EXPECT_EQ(g.row_stride(), 10u);
  ASSERT_EQ(g.fields().size(), 1u);
  EXPECT_EQ(g.fields()[0].name(), "occupancy");
  EXPECT_EQ(g.fields()[0].type(), ::foxglove::UINT8);
  ASSERT_EQ(g.data().size(), 60u);
  auto at = [&](int col, int row) { return g.data()[static_cast<std::size_t>(row * 10 + col)]; };
  EXPECT_EQ(at(0, 0), kMapObstacle);  // the bottom-left cell
  EXPECT_EQ(at(7, 3), kMapObstacle);  // the wall
  EXPECT_EQ(at(7, 0), kMapKeptOut);   // below the wall, within the inflation of its bottom cell
  EXPECT_EQ(at(6, 3), kMapKeptOut);   // beside it
  EXPECT_EQ(at(3, 3), kMapFree);
  // Every cell is one of the three, as the inflated grid says.
  for (int row = 0; row < 6; ++row) {
    for (int col = 0; col < 10; ++col) {
      const map::CellIndex c{col, row};
      const auto want = floor.obstacle(c)  ? kMapObstacle
                        : floor.blocked(c) ? kMapKeptOut
                                           : kMapFree;
      EXPECT_EQ(at(col, row), want) << col << ", " << row;
    }
  }
}

}  // namespace
}  // namespace swarm::foxglove
