// Strategy 2 end to end through the real device code paths: swarm-device-emulator plays three
// Shield-Bots behind an XBee, a Vicon Tracker and the robots' RSSI radios, and the robots walk
// round obstacles measuring as they go. A test executable of its own because it mostly waits for
// robots driving in real time (about 2 minutes, little CPU): it runs beside other tests, not alone
// as the timed whole-system tests do.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <map>
#include <optional>

#include "swarm/planning/boundary_walk.hpp"
#include "system/emulated_support.hpp"

namespace {

using namespace swarm::test;
using namespace std::chrono_literals;

/// A seed whose iteration 0 sends robots across obstacles (planned from the world's starts, so the
/// same with sim and emulated robots).
constexpr int kStrategy2Seed = 1;

Eigen::Vector2d xy(const nlohmann::json& j) {
  return {j["x_mm"].get<double>(), j["y_mm"].get<double>()};
}

// Strategy 2 on the real device code paths: the emulated Shield-Bots drive round the default
// obstacle map's obstacles, stop at every sample point, their radios measure there, and each
// robot leaves where its own strongest reading was (the leave rule applied to the recorded
// readings). The seed makes iteration 0 send robots across obstacles.
TEST(Emulated, Strategy2RobotsMeasureTheirWalkAndLeaveAtTheirStrongestReading) {
  TempDir dir;
  const int vicon_port = 42000 + static_cast<int>((getpid() + 13) % 20000);
  auto launch = emulated_launch(dir, vicon_port);
  launch["world"]["field"] = {{"type", "default"}};
  launch["world"]["obstacles"] =
      std::string(SWARM_SOURCE_DIR) + "/deploy/maps/default-obstacles.json";
  launch["world"]["seed"] = kStrategy2Seed;
  service(launch, "localization")["config"]["rate_hz"] = 50;
  auto& controller = service(launch, "gateway")["config"]["xbee"]["controller"];
  controller["max_speed_mm_s"] = 500;
  controller["max_wheel_mm_s"] = 500;
  service(launch, "gateway")["config"]["xbee"]["control_rate_hz"] = 20;
  service(launch, "rssi")["config"]["xbee"]["rssi"]["samples"] = 3;
  service(launch, "planner")["config"] = {{"strategy", "strategy2"},
                                          {"collision_avoidance", false},
                                          {"boundary_sample_spacing_mm", 300}};
  auto& pso = service(launch, "optimizer")["config"]["pso"];
  pso["max_iterations"] = 1;
  pso["v_max"] = 500;
  const auto launch_file = dir.write("emulated.json", launch.dump(2));
  ChildProcess emulator({bin("swarm-device-emulator"), launch_file}, {}, dir.file("emulator"));
  ASSERT_TRUE(wait_for_text(emulator, "ready: Vicon object stream", 20s)) << emulator.err();
  auto run = run_launch(dir, launch, 60, std::chrono::seconds(180));
  emulator.signal(SIGTERM);
  EXPECT_EQ(emulator.wait(20s), 0) << emulator.err();
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;

  swarm::recording::Recording rec(run.result["recording"].get<std::string>(),
                                  swarm::recording::Recording::Mode::kReadOnly);
  using Key = std::pair<int, int>;  // (robot, iteration)
  std::map<Key, nlohmann::json> walks;
  std::map<Key, std::map<int, nlohmann::json>> readings;  // by walk point
  std::map<Key, Eigen::Vector2d> executed;
  rec.for_each_message("", {"rt/swarm/plans", "rt/swarm/boundary_rssi", "rt/swarm/rssi"},
                       [&](const swarm::recording::MessageRow& r) {
                         auto j = nlohmann::json::parse(r.payload_json);
                         const int it = j["iteration"].get<int>();
                         if (r.topic == "rt/swarm/plans") {
                           for (const auto& p : j["plans"]) {
                             if (!p["sample_points"].empty())
                               walks[{p["robot_id"].get<int>(), it}] = p;
                           }
                           return;
                         }
                         const Key key{j["robot_id"].get<int>(), it};
                         if (r.topic == "rt/swarm/rssi") {
                           executed[key] = xy(j["position"]);
                         } else {
                           EXPECT_EQ(j["source"], "xbee");
                           readings[key][j["walk_point"].get<int>()] = j;
                         }
                       });
  ASSERT_FALSE(walks.empty()) << "no robot walked round an obstacle with seed " << kStrategy2Seed;
  int checked = 0;
  for (const auto& [key, plan] : walks) {
    if (!executed.count(key)) continue;  // the run ended first
    swarm::planning::LoopWalk walk;
    const auto& path = plan["waypoints"];
    for (std::size_t i = plan["loop_start"].get<std::size_t>(); i < path.size(); ++i) {
      walk.loop.push_back(xy(path[i]));
    }
    for (const auto& p : plan["sample_points"]) walk.sample_points.push_back(xy(p));
    walk.sample_arcs_mm = plan["sample_arcs_mm"].get<std::vector<double>>();
    walk.length_mm = plan["loop_length_mm"].get<double>();
    std::vector<std::optional<double>> values(walk.sample_points.size());
    ASSERT_EQ(readings[key].size(), walk.sample_points.size())
        << "robot " << key.first << " iteration " << key.second << ": a stop without a reading";
    for (const auto& [point, r] : readings[key]) {
      ASSERT_GE(point, 1);
      ASSERT_LE(point, static_cast<int>(values.size()));
      values[static_cast<std::size_t>(point - 1)] = r["rssi_dbm"].get<double>();
      // Measured where the robot stood at the sample point (the firmware's 10 mm tolerance).
      EXPECT_LT(
          (xy(r["position"]) - walk.sample_points[static_cast<std::size_t>(point - 1)]).norm(),
          40.0);
    }
    const auto leave = swarm::planning::leave_at_strongest(walk, values);
    EXPECT_LT((executed[key] - walk.sample_points[leave.sample]).norm(), 40.0)
        << "robot " << key.first << " iteration " << key.second << " left at "
        << executed[key].transpose() << ", strongest reading at point " << leave.sample + 1;
    ++checked;
  }
  std::printf("%zu walk(s) planned, %d checked against their readings\n", walks.size(), checked);
  EXPECT_GT(checked, 0);
}

}  // namespace
