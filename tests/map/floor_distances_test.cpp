// Distances on a floor: open space gives the straight line (to the stated accuracy), a wall makes
// the way round through its doorway, no doorway makes it unreachable, and on the flat every
// distance lies between the straight line and the planner's path plus the stated slack.
#include "swarm/map/floor_distances.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "swarm/map/grid_path.hpp"
#include "swarm/map/map_file.hpp"
#include "test_grids.hpp"

namespace swarm::map {
namespace {

// In the open: at most 2.7 % longer than the straight line (16-neighbour steps), and each end adds
// at most a coarse cell's half diagonal.
double open_bound(double straight_mm, double cell_mm) {
  return straight_mm * 1.027 + 2.0 * cell_mm * std::sqrt(0.5);
}
// Round corners (the header's statement): within 5 % of the path plus two coarse cells.
double path_bound(double path_mm, double cell_mm) { return path_mm * 1.05 + 2.0 * cell_mm; }

TEST(FloorDistances, InTheOpenTheyAreTheStraightLineWithinTheStatedSlack) {
  const InflatedGrid g(test::wall_with_door(60, 40, 40.0, 59, 0), {80.0, -1.0, false});
  const FloorDistances d(g, 0, 120.0);
  EXPECT_DOUBLE_EQ(d.cell_mm(), 120.0);
  const Eigen::Vector2d a(400, 300);
  const std::vector<Eigen::Vector2d> targets{{400, 300}, {1500, 300}, {400, 1300}, {1800, 1400}};
  const auto out = d.from({a}, targets);
  ASSERT_EQ(out.size(), targets.size());
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const double straight = (targets[t] - a).norm();
    EXPECT_GE(out[t], straight - 2.0 * 120.0 * std::sqrt(0.5)) << t;
    EXPECT_LE(out[t], open_bound(straight, 120.0)) << t;
  }
}

TEST(FloorDistances, AWallSendsTheWayThroughItsDoorwayAndWithoutOneThereIsNone) {
  // A wall at x = 1200..1240 mm with a doorway in rows 16..23 (y 640..960 mm).
  const InflatedGrid door(test::wall_with_door(60, 40, 40.0, 30, 8), {80.0, -1.0, false});
  const FloorDistances d(door, 0, 120.0);
  const Eigen::Vector2d a(1000, 200), b(1450, 200);  // either side of the wall, far from the door
  const double through_door =
      (Eigen::Vector2d(1220, 800) - a).norm() + (b - Eigen::Vector2d(1220, 800)).norm();
  const double out = d.from({a}, {b})[0];
  EXPECT_GT(out, through_door - 2.0 * 120.0 * std::sqrt(0.5));
  EXPECT_GT(out, 2.0 * (b - a).norm());  // far longer than through the wall
  EXPECT_LE(out, path_bound(through_door, 120.0));

  const InflatedGrid closed(test::wall_with_door(60, 40, 40.0, 30, 0), {80.0, -1.0, false});
  const FloorDistances none(closed, closed.region_of(a), 120.0);
  const auto far = none.from({a}, {b, Eigen::Vector2d(900, 1200)});
  EXPECT_EQ(far[0], std::numeric_limits<double>::infinity());
  EXPECT_LT(far[1], open_bound((Eigen::Vector2d(900, 1200) - a).norm(), 120.0));
}

TEST(FloorDistances, FromManySourcesEachTargetGetsItsNearestAndOffTheFloorIsInfinite) {
  const InflatedGrid g(test::wall_with_door(60, 40, 40.0, 30, 8), {80.0, -1.0, false});
  const FloorDistances d(g, 0, 120.0);
  const std::vector<Eigen::Vector2d> sources{
      {300, 300}, {2000, 1300}, {1220, 100} /* in the wall */};
  const std::vector<Eigen::Vector2d> targets{{400, 300}, {1900, 1300}, {1220, 100}, {-50, 300}};
  const auto many = d.from(sources, targets);
  // 100 mm from a source, plus at most a coarse cell's half diagonal at each end.
  EXPECT_LE(many[0], open_bound(100.0, 120.0));
  EXPECT_LE(many[1], open_bound(100.0, 120.0));
  EXPECT_EQ(many[2], std::numeric_limits<double>::infinity());  // in the inflated wall
  EXPECT_EQ(many[3], std::numeric_limits<double>::infinity());  // off the grid
  const auto one = d.from({sources[0]}, targets);
  EXPECT_GT(one[1], many[1] + 1000.0);
}

TEST(FloorDistances, OnTheFlatTheyLieBetweenTheStraightLineAndThePlannersPath) {
  const auto map = load_map_file(std::string(SWARM_SHARED_DIR) + "/data/maps/flat.yaml");
  const InflatedGrid g(map.grid, {80.0, -1.0, map.unknown_is_free});
  const FloorDistances d(g, 0, 120.0);
  GridPlanner planner(g);
  // Free points of the robots' region, spread over the flat.
  std::vector<Eigen::Vector2d> points;
  for (double x = 300; x < 7000; x += 700) {
    for (double y = 300; y < 7000; y += 700) {
      if (g.region_of(Eigen::Vector2d(x, y)) == 0) points.emplace_back(x, y);
    }
  }
  ASSERT_GT(points.size(), 20u);
  const double slack = 2.0 * d.cell_mm() * std::sqrt(0.5);
  int longer_than_straight = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); i += 3) {
    const auto out = d.from({points[i]}, points);
    for (std::size_t j = 0; j < points.size(); ++j) {
      const auto path = planner.path(points[i], points[j]);
      ASSERT_TRUE(path.has_value()) << i << " " << j;
      const double straight = (points[j] - points[i]).norm();
      EXPECT_GE(out[j], straight - slack) << i << " " << j;
      EXPECT_LE(out[j], path_bound(path_length(*path), d.cell_mm())) << i << " " << j;
      worst = std::max(worst, (out[j] - 2.0 * d.cell_mm()) / path_length(*path));
      if (out[j] > straight * 1.3 + slack) ++longer_than_straight;
    }
  }
  EXPECT_GT(longer_than_straight, 0);  // the flat's walls do lengthen some ways
  std::printf("worst: distance - 2 cells = %.3f x the planner's path\n", worst);
}

}  // namespace
}  // namespace swarm::map
