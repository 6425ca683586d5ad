// The planner's neighbour grid (libs/planning/src/point_grid.hpp), against a full pass: its
// candidates hold every point within reach of a box, in ascending index order, before and after
// points move, including points far outside the box it was built for.
#include "point_grid.hpp"

#include <gtest/gtest.h>

#include <random>

namespace swarm::planning::detail {
namespace {

/// Indices of the points within `reach` of the box spanned by a and b (a full pass).
std::vector<std::size_t> within(const std::vector<Vec2>& points, const Vec2& a, const Vec2& b,
                                double reach) {
  const Vec2 lo = a.cwiseMin(b);
  const Vec2 hi = a.cwiseMax(b);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 gap = (lo - points[i]).cwiseMax(points[i] - hi).cwiseMax(Vec2::Zero());
    if (gap.norm() <= reach) out.push_back(i);
  }
  return out;
}

bool contains_all(const std::vector<std::size_t>& got, const std::vector<std::size_t>& wanted) {
  return std::includes(got.begin(), got.end(), wanted.begin(), wanted.end());
}

TEST(PointGrid, CandidatesHoldEveryPointInReachInIndexOrderAsPointsMove) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> in_arena(0.0, 15000.0);
  std::uniform_real_distribution<double> step(-400.0, 400.0);
  std::vector<Vec2> points(1000);
  for (auto& p : points) p = Vec2(in_arena(rng), in_arena(rng));
  PointGrid grid(points, 160.0);
  std::size_t narrowed = 0;
  for (int round = 0; round < 2000; ++round) {
    const std::size_t k = rng() % points.size();
    // Some moves leave the box the grid was built over, far.
    const Vec2 to =
        round % 100 == 0 ? Vec2(-30000.0, 40000.0) : points[k] + Vec2(step(rng), step(rng));
    points[k] = to;
    grid.move(k, to);
    const Vec2 a(in_arena(rng), in_arena(rng));
    const Vec2 b = a + Vec2(step(rng), step(rng));
    const auto got = grid.candidates(a, b, 160.0);
    ASSERT_TRUE(std::is_sorted(got.begin(), got.end()));
    ASSERT_EQ(std::adjacent_find(got.begin(), got.end()), got.end()) << "an index twice";
    ASSERT_TRUE(contains_all(got, within(points, a, b, 160.0))) << "round " << round;
    for (std::size_t i = 0; i < points.size(); ++i) ASSERT_EQ(grid.point(i), points[i]);
    if (got.size() < points.size() / 4) ++narrowed;
  }
  EXPECT_GT(narrowed, 1900u) << "the grid should narrow a small box to a few candidates";
  const auto far = grid.candidates(Vec2(-30000.0, 40000.0), Vec2(-30000.0, 40000.0), 1.0);
  EXPECT_TRUE(
      contains_all(far, within(points, Vec2(-30000.0, 40000.0), Vec2(-30000.0, 40000.0), 1.0)));
  EXPECT_FALSE(within(points, Vec2(-30000.0, 40000.0), Vec2(-30000.0, 40000.0), 1.0).empty());
}

TEST(PointGrid, WidelySpreadPointsGetCoarserCellsNotAHugeGrid) {
  // Two points 1e9 mm apart with 1 mm cells would be 1e18 cells; the grid coarsens instead.
  PointGrid grid({Vec2(0.0, 0.0), Vec2(1e9, 1e9)}, 1.0);
  EXPECT_EQ(grid.candidates(Vec2(0.0, 0.0), Vec2(0.0, 0.0), 1.0).front(), 0u);
  EXPECT_EQ(grid.candidates(Vec2(1e9, 1e9), Vec2(1e9, 1e9), 1.0).back(), 1u);
  const PointGrid none({}, 100.0);
  EXPECT_TRUE(none.candidates(Vec2(0.0, 0.0), Vec2(1.0, 1.0), 10.0).empty());
}

}  // namespace
}  // namespace swarm::planning::detail
