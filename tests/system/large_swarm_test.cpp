// A hundred simulated robots on a 10 m x 10 m arena (deploy/launch/sim-100.json), started on a
// grid: the whole search over DDS ends with every robot still in it and a completed result. And
// the default launch with 25 robots instead of 5: none lost, and no plan starts from robots
// closer than 2R (blocked robots used to stop exactly 2R from another, and a robot stops only
// within a tolerance of its goal).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "planning/test_support.hpp"
#include "swarm/planning/scenario.hpp"
#include "system/system_support.hpp"

namespace {

using namespace swarm::test;
using namespace std::chrono_literals;

TEST(LargeSwarm, AHundredRobotsOnALargerArenaFinishTheSearchWithNoneLost) {
  TempDir dir;
  auto launch = nlohmann::json::parse(
      read_file(std::string(SWARM_SOURCE_DIR) + "/deploy/launch/sim-100.json"), nullptr, true,
      /*ignore_comments=*/true);
  const auto started = std::chrono::steady_clock::now();
  const auto run = run_launch(dir, launch, -1, 280s);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ASSERT_EQ(run.exit_code, 0) << run.err.substr(run.err.size() > 4000 ? run.err.size() - 4000 : 0);
  ASSERT_TRUE(run.result.is_object()) << run.out;
  EXPECT_TRUE(run.result["completed"].get<bool>()) << run.result.dump(2);
  EXPECT_TRUE(run.result["lost_robots"].empty()) << run.result["lost_robots"].dump();
  EXPECT_FALSE(run.result["gbest_dbm"].is_null());
  EXPECT_GT(run.result["iterations"].get<int>(), 0);
  // Every robot reported in every iteration: the final swarm state holds all 100, none lost.
  swarm::recording::Recording rec(run_dir(dir) + "/recording.sqlite",
                                  swarm::recording::Recording::Mode::kReadOnly);
  const auto states = swarm_states(rec);
  ASSERT_FALSE(states.empty());
  const auto& last = states.rbegin()->second;
  ASSERT_EQ(last["particles"].size(), 100u);
  int lost = 0;
  for (const auto& p : last["particles"]) lost += p["alive"].get<bool>() ? 0 : 1;
  EXPECT_EQ(lost, 0);
  std::printf(
      "sim-100: %s after %d iterations, Gbest %.2f dBm (field maximum %.2f dBm), %.1f m "
      "driven, %.1f s of wall time\n",
      run.result["termination"].get<std::string>().c_str(), run.result["iterations"].get<int>(),
      run.result["gbest_dbm"].get<double>(), run.result["field_max_dbm"].get<double>(),
      run.result["distance_mm"].get<double>() / 1000.0, wall_s);
}

/// The closest two robots ever came in the recorded ground truth (rt/swarm/sim/ground_truth,
/// every robot's true pose at each sim frame), and the deepest any robot went into the map's
/// obstacles expanded by its radius (0 when none did).
struct GroundTruthCheck {
  std::size_t frames = 0;
  double closest_mm = 1e300;
  std::string closest_at;
  double deepest_mm = 0.0;
  std::string deepest_at;
};

/// Signed distance from p to the nearest obstacle of `map` (negative inside one), with the
/// planning tests' geometry.
double obstacle_distance_mm(const swarm::planning::ObstacleMap& map, const Eigen::Vector2d& p) {
  namespace geo = swarm::planning::testing;
  double nearest = 1e300;
  for (const auto& o : map.obstacles()) {
    const auto& v = o.vertices_mm;
    double d = 1e300;
    for (std::size_t i = 0; i < v.size(); ++i) {
      d = std::min(d, geo::point_segment(p, v[i], v[(i + 1) % v.size()]));
    }
    nearest = std::min(nearest, geo::inside(p, v) ? -d : d);
  }
  return nearest;
}

GroundTruthCheck check_ground_truth(const std::string& recording,
                                    const swarm::planning::ObstacleMap* obstacles,
                                    double radius_mm) {
  swarm::recording::Recording rec(recording, swarm::recording::Recording::Mode::kReadOnly);
  // By sim stamp, then robot: the gateway publishes at a wall-clock rate, so a frame whose sim
  // time did not advance comes more than once.
  std::map<std::int64_t, std::map<int, Eigen::Vector2d>> by_stamp;
  rec.for_each_message(
      "", {"rt/swarm/sim/ground_truth"}, [&](const swarm::recording::MessageRow& r) {
        const auto j = nlohmann::json::parse(r.payload_json);
        by_stamp[j["source_stamp_ns"].get<std::int64_t>()][j["robot_id"].get<int>()] =
            Eigen::Vector2d(j["x_mm"].get<double>(), j["y_mm"].get<double>());
      });
  std::map<std::int64_t, std::vector<std::pair<int, Eigen::Vector2d>>> frames;
  for (const auto& [stamp, robots] : by_stamp) {
    frames[stamp].assign(robots.begin(), robots.end());
  }
  GroundTruthCheck c;
  c.frames = frames.size();
  for (const auto& [stamp, robots] : frames) {
    const std::string at = "t=" + std::to_string(static_cast<double>(stamp) * 1e-9) + " s";
    for (std::size_t a = 0; a < robots.size(); ++a) {
      for (std::size_t b = a + 1; b < robots.size(); ++b) {
        const double d = (robots[a].second - robots[b].second).norm();
        if (d < c.closest_mm) {
          c.closest_mm = d;
          c.closest_at = "robots " + std::to_string(robots[a].first) + " and " +
                         std::to_string(robots[b].first) + " at " + at;
        }
      }
      if (!obstacles) continue;
      const double depth = radius_mm - obstacle_distance_mm(*obstacles, robots[a].second);
      if (depth > c.deepest_mm) {
        c.deepest_mm = depth;
        c.deepest_at = "robot " + std::to_string(robots[a].first) + " at " + at;
      }
    }
  }
  return c;
}

/// A sim robot tracks its drive within a few mm (it stops within 5 mm of a goal and turns with
/// a bounded rate); the planned drives keep exactly 2R and R.
constexpr double kTrackingMm = 10.0;

LaunchRun run_25(const TempDir& dir, bool with_obstacles) {
  auto launch = default_launch();
  launch["world"]["robots"]["count"] = 25;
  if (with_obstacles) {
    launch["world"]["obstacles"] =
        std::string(SWARM_SOURCE_DIR) + "/deploy/maps/default-obstacles.json";
  }
  return run_launch(dir, launch, -1, 280s);
}

void expect_healthy_25(const TempDir& dir, const LaunchRun& run) {
  ASSERT_EQ(run.exit_code, 0) << run.err.substr(run.err.size() > 4000 ? run.err.size() - 4000 : 0);
  ASSERT_TRUE(run.result.is_object()) << run.out;
  EXPECT_TRUE(run.result["completed"].get<bool>()) << run.result.dump(2);
  EXPECT_TRUE(run.result["lost_robots"].empty()) << run.result["lost_robots"].dump();
  const std::string planner_log = read_file(run_dir(dir) + "/logs/planner.log");
  ASSERT_NE(planner_log.find("iteration 1: plan for 25 robot(s)"), std::string::npos)
      << planner_log;
  EXPECT_EQ(planner_log.find("closer than 2R"), std::string::npos) << planner_log;
  EXPECT_EQ(planner_log.find("warning"), std::string::npos) << planner_log;
  // The robots move in parallel slots (the planner's default "moves"): fewer slots than robots.
  EXPECT_NE(planner_log.find("sequential in "), std::string::npos) << planner_log;
  EXPECT_EQ(planner_log.find("sequential in 25 slot(s)"), std::string::npos) << planner_log;
}

TEST(LargeSwarm, TwentyFiveRobotsOnTheDefaultMapLoseNoneAndNeverComeCloserThan2R) {
  TempDir dir;
  const auto run = run_25(dir, false);
  expect_healthy_25(dir, run);
  const auto truth = check_ground_truth(run_dir(dir) + "/recording.sqlite", nullptr, 80.0);
  EXPECT_GT(truth.frames, 100u);
  EXPECT_GE(truth.closest_mm, 160.0 - kTrackingMm) << truth.closest_at;
  std::printf("25 robots: %zu ground-truth frames, closest pair %.1f mm (%s)\n", truth.frames,
              truth.closest_mm, truth.closest_at.c_str());
}

TEST(LargeSwarm, TwentyFiveRobotsAmongObstaclesKeep2RAndStayOutOfTheExpandedObstacles) {
  TempDir dir;
  const auto run = run_25(dir, true);
  expect_healthy_25(dir, run);
  const auto map = swarm::planning::load_obstacle_map(std::string(SWARM_SOURCE_DIR) +
                                                      "/deploy/maps/default-obstacles.json");
  const auto truth = check_ground_truth(run_dir(dir) + "/recording.sqlite", &map, 80.0);
  EXPECT_GT(truth.frames, 100u);
  EXPECT_GE(truth.closest_mm, 160.0 - kTrackingMm) << truth.closest_at;
  EXPECT_LE(truth.deepest_mm, kTrackingMm) << truth.deepest_at;
  std::printf(
      "25 robots among obstacles: %zu frames, closest pair %.1f mm (%s), deepest %.1f mm "
      "into an expanded obstacle (%s)\n",
      truth.frames, truth.closest_mm, truth.closest_at.c_str(), truth.deepest_mm,
      truth.deepest_at.c_str());
}

}  // namespace
