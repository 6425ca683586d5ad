// A hundred simulated robots on a 10 m x 10 m arena (deploy/launch/sim-100.json), started on a
// grid: the whole search over DDS ends with every robot still in it and a completed result. And
// the default launch with 25 robots instead of 5: none lost, and no plan starts from robots
// closer than 2R (blocked robots used to stop exactly 2R from another, and a robot stops only
// within a tolerance of its goal).
#include <gtest/gtest.h>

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

TEST(LargeSwarm, TwentyFiveRobotsOnTheDefaultMapLoseNoneAndNeverStartOverlapping) {
  TempDir dir;
  auto launch = default_launch();
  launch["world"]["robots"]["count"] = 25;
  const auto run = run_launch(dir, launch, -1, 280s);
  ASSERT_EQ(run.exit_code, 0) << run.err.substr(run.err.size() > 4000 ? run.err.size() - 4000 : 0);
  ASSERT_TRUE(run.result.is_object()) << run.out;
  EXPECT_TRUE(run.result["completed"].get<bool>()) << run.result.dump(2);
  EXPECT_TRUE(run.result["lost_robots"].empty()) << run.result["lost_robots"].dump();
  const std::string planner_log = read_file(run_dir(dir) + "/logs/planner.log");
  ASSERT_NE(planner_log.find("iteration 1: plan for 25 robot(s)"), std::string::npos)
      << planner_log;
  EXPECT_EQ(planner_log.find("closer than 2R"), std::string::npos) << planner_log;
  EXPECT_EQ(planner_log.find("warning"), std::string::npos) << planner_log;
}

}  // namespace
