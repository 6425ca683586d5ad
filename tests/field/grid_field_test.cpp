// GridField: bilinear interpolation, clamping outside the bounds, max/argmax.
#include "swarm/field/grid_field.hpp"

#include <gtest/gtest.h>

#include "swarm/core/error.hpp"

namespace swarm::field {
namespace {

GridField two_by_three() {
  GridGeometry g;
  g.origin_x_mm = 100;
  g.origin_y_mm = 200;
  g.step_x_mm = 10;
  g.step_y_mm = 20;
  g.nx = 2;
  g.ny = 3;
  // rows y = 200, 220, 240
  return GridField(g, {-40, -30, -50, -20, -60, -60}, "test grid");
}

TEST(GridField, ReproducesNodeValues) {
  const auto f = two_by_three();
  EXPECT_DOUBLE_EQ(f.rssi_dbm({100, 200}), -40);
  EXPECT_DOUBLE_EQ(f.rssi_dbm({110, 200}), -30);
  EXPECT_DOUBLE_EQ(f.rssi_dbm({100, 220}), -50);
  EXPECT_DOUBLE_EQ(f.rssi_dbm({110, 220}), -20);
  EXPECT_DOUBLE_EQ(f.rssi_dbm({110, 240}), -60);
}

TEST(GridField, InterpolatesBilinearlyBetweenNodes) {
  const auto f = two_by_three();
  EXPECT_DOUBLE_EQ(f.rssi_dbm({105, 200}), -35);                         // along x
  EXPECT_DOUBLE_EQ(f.rssi_dbm({100, 210}), -45);                         // along y
  EXPECT_DOUBLE_EQ(f.rssi_dbm({105, 210}), (-40 - 30 - 50 - 20) / 4.0);  // cell centre
  EXPECT_NEAR(f.rssi_dbm({102.5, 215}),
              0.75 * (0.25 * -40 + 0.75 * -50) + 0.25 * (0.25 * -30 + 0.75 * -20), 1e-12);
}

TEST(GridField, ClampsOutsideBoundsToNearestBoundaryPoint) {
  const auto f = two_by_three();
  EXPECT_DOUBLE_EQ(f.rssi_dbm({0, 0}), -40);
  EXPECT_DOUBLE_EQ(f.rssi_dbm({500, 210}), f.rssi_dbm({110, 210}));
  EXPECT_DOUBLE_EQ(f.rssi_dbm({105, 1e9}), -60);
  EXPECT_DOUBLE_EQ(f.rssi_dbm({-1e9, 230}), f.rssi_dbm({100, 230}));
}

TEST(GridField, ReportsMaxArgmaxAndBounds) {
  const auto f = two_by_three();
  EXPECT_DOUBLE_EQ(f.max_dbm(), -20);
  EXPECT_EQ(f.argmax_mm(), Eigen::Vector2d(110, 220));
  EXPECT_DOUBLE_EQ(f.bounds().max_x_mm, 110);
  EXPECT_DOUBLE_EQ(f.bounds().max_y_mm, 240);
  EXPECT_EQ(f.describe(), "test grid");
}

TEST(GridField, RejectsMismatchedValues) {
  GridGeometry g;
  g.nx = 3;
  g.ny = 3;
  EXPECT_THROW(GridField(g, std::vector<double>(8, 0.0), "x"), InputError);
  g.nx = 1;
  EXPECT_THROW(GridField(g, std::vector<double>(3, 0.0), "x"), InputError);
}

TEST(GridGeometry, SpanningPutsNodesOnAllEdges) {
  const auto g = GridGeometry::spanning({0, 0, 1000, 330}, 100);
  EXPECT_EQ(g.nx, 11);
  EXPECT_EQ(g.ny, 5);  // 330 / 100 rounded up: spacing 82.5 <= 100
  EXPECT_DOUBLE_EQ(g.bounds().max_y_mm, 330);
  EXPECT_LE(g.step_y_mm, 100);
}

}  // namespace
}  // namespace swarm::field
