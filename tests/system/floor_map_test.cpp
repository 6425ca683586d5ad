// The furnished flat as a world with walls (issue 24): deploy/launch/flat.json over DDS, six
// services as processes. On the simulator's recorded ground truth no robot's body ever comes into
// an obstacle cell of the flat's map (checked here against the map file itself), the gateway's own
// check logged nothing, the search ends near the strongest spot of the survey, and the recording
// keeps the map's files.
#include <gtest/gtest.h>

#include <fstream>

#include "swarm/map/map_file.hpp"
#include "system/system_support.hpp"

namespace {

using namespace swarm::test;

const std::string kShared = SWARM_SHARED_DIR;

TEST(FloorMap, TheFlatLaunchFileSearchesWithoutEnteringAWallAndEndsNearTheStrongestSpot) {
  TempDir dir;
  const auto run = run_launch(dir, flat_launch(), 0);
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
  const auto& r = run.result;
  EXPECT_TRUE(r["completed"].get<bool>());

  const swarm::map::MapFile map = swarm::map::load_map_file(kShared + "/data/maps/flat.yaml");
  swarm::recording::Recording rec(run_dir(dir) + "/recording.sqlite",
                                  swarm::recording::Recording::Mode::kReadOnly);
  std::size_t poses = 0, inside = 0;
  double closest = 1e9;
  rec.for_each_message(
      "", {"rt/swarm/sim/ground_truth"}, [&](const swarm::recording::MessageRow& m) {
        const auto j = nlohmann::json::parse(m.payload_json);
        const Eigen::Vector2d p(j.value("x_mm", 0.0), j.value("y_mm", 0.0));
        const double c = swarm::map::clearance_mm(map.grid, p, 200.0, map.unknown_is_free);
        closest = std::min(closest, c);
        inside += c < 80.0 - 0.1;
        ++poses;
      });
  EXPECT_GT(poses, 1000u);
  EXPECT_EQ(inside, 0u) << "closest approach to an obstacle cell: " << closest << " mm";
  const std::string gateway_log = read_file(run_dir(dir) + "/logs/gateway.log");
  EXPECT_EQ(gateway_log.find("entered an obstacle"), std::string::npos);

  // Judged by the true field: within 1 dB of the survey's strongest spot.
  const double field_max = r["field_max_dbm"].get<double>();
  const double at_estimate = r["field_at_estimate_dbm"].get<double>();
  EXPECT_GE(at_estimate, field_max - 1.0);
  EXPECT_GT(r["distance_mm"].get<double>(), 0.0);

  // The recording keeps the map's files: written out again they are the same map.
  const auto maps = rec.maps();
  ASSERT_EQ(maps.size(), 1u);
  EXPECT_EQ(maps[0].digest, map.digest);
  EXPECT_EQ(maps[0].yaml_name, "flat.yaml");
  {
    std::ofstream(dir.file(maps[0].yaml_name), std::ios::binary)
        .write(reinterpret_cast<const char*>(maps[0].yaml.data()),
               static_cast<std::streamsize>(maps[0].yaml.size()));
    std::ofstream(dir.file(maps[0].image_name), std::ios::binary)
        .write(reinterpret_cast<const char*>(maps[0].image.data()),
               static_cast<std::streamsize>(maps[0].image.size()));
  }
  const auto again = swarm::map::load_map_file(dir.file(maps[0].yaml_name));
  EXPECT_EQ(again.digest, map.digest);
  EXPECT_EQ(again.grid.cells(), map.grid.cells());
  std::printf(
      "flat.json: %zu ground-truth poses, closest %.1f mm to an obstacle cell (radius 80); "
      "field at the estimate %.2f dBm (maximum %.2f), %.0f mm from the strongest spot\n",
      poses, closest, at_estimate, field_max, r["estimate_error_mm"].get<double>());
}

}  // namespace
