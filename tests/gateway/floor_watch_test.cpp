// The simulator's truth about walls: a simulated robot whose body enters an obstacle of the floor
// map is counted (and logged) once each time it goes in; driving along the free floor is not.
#include <gtest/gtest.h>

#include "swarm/gateway/sim_backend.hpp"

namespace swarm::gateway {
namespace {

/// 3 m x 2 m of 40 mm cells with a 120 mm wall across x = 1500 mm (no door).
std::shared_ptr<const map::MapFile> walled_floor() {
  const int w = 75, h = 50;
  std::vector<map::Cell> cells(static_cast<std::size_t>(w * h), map::Cell::kFree);
  for (int r = 0; r < h; ++r) {
    for (int c = 37; c < 40; ++c) cells[static_cast<std::size_t>(r * w + c)] = map::Cell::kOccupied;
  }
  return std::make_shared<const map::MapFile>(
      map::MapFile{"walled.yaml", "walled.pgm",
                   map::OccupancyGrid(w, h, 40.0, Eigen::Vector2d::Zero(), std::move(cells)), false,
                   "fnv1a64:0"});
}

void drive_for(SimBackend& sim, double seconds) {
  for (int k = 0; k < static_cast<int>(seconds * 100); ++k) sim.step(k * 10'000'000LL, 0.01);
}

TEST(FloorWatch, ARobotDrivenThroughAWallIsCountedOnceAndAFreeDriveIsNot) {
  SimBackend sim({{1, Pose2d{500, 500, 0}}, {2, Pose2d{500, 1500, 0}}}, devices::KinematicLimits{});
  sim.watch_floor(walled_floor(), 80.0);
  sim.drive(2, {{1000, 1500}, {500, 1500}});  // stays on its side, 420 mm from the wall at best
  drive_for(sim, 20);
  EXPECT_EQ(sim.floor_violations(), 0u);
  sim.drive(1, {{2500, 500}});  // straight through the wall
  drive_for(sim, 30);
  EXPECT_NEAR(sim.report(1).pose.x_mm, 2500, 5);
  EXPECT_EQ(sim.floor_violations(), 1u);
  sim.drive(1, {{500, 500}});  // and back: a second entry
  drive_for(sim, 30);
  EXPECT_EQ(sim.floor_violations(), 2u);
}

TEST(FloorWatch, WithoutAFloorNothingIsWatched) {
  SimBackend sim({{1, Pose2d{500, 500, 0}}}, devices::KinematicLimits{});
  sim.drive(1, {{2500, 500}});
  drive_for(sim, 30);
  EXPECT_EQ(sim.floor_violations(), 0u);
}

}  // namespace
}  // namespace swarm::gateway
