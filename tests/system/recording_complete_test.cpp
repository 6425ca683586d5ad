// The recorder loses nothing: ten full 12-robot searches as fast as possible
// (deploy/launch/sim-12.json, seeds 1..10, one ctest each), and for every run every RSSI sample the
// optimizer accepted and every arrival the planner planned from are in the recording. Zero missing.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <regex>
#include <set>

#include "system/system_support.hpp"

namespace {

using namespace swarm::test;

nlohmann::json twelve_robot_launch() {
  return nlohmann::json::parse(
      read_file(std::string(SWARM_SOURCE_DIR) + "/deploy/launch/sim-12.json"), nullptr, true,
      /*ignore_comments=*/true);
}

/// "... 1234 sample(s) accepted ..." from the optimizer's last log line.
long accepted_in_log(const std::string& log) {
  std::smatch m;
  long n = -1;
  for (auto it = log.cbegin();
       std::regex_search(it, log.cend(), m, std::regex("(\\d+) sample\\(s\\) accepted"));
       it = m.suffix().first) {
    n = std::stol(m[1]);
  }
  return n;
}

using Key = std::pair<std::int64_t, int>;  // (robot, iteration)
using Position = std::pair<double, double>;

std::map<Key, Position> positions_of(const swarm::recording::Recording& rec,
                                     const std::string& run_id, const char* topic,
                                     const char* only_state = nullptr) {
  std::map<Key, Position> out;
  rec.for_each_message(run_id, {topic}, [&](const swarm::recording::MessageRow& r) {
    const auto j = nlohmann::json::parse(r.payload_json);
    if (only_state && j["state"] != only_state) return;
    out[{j["robot_id"].get<std::int64_t>(), j["iteration"].get<int>()}] = {
        j["position"]["x_mm"].get<double>(), j["position"]["y_mm"].get<double>()};
  });
  return out;
}

class RecordingComplete : public ::testing::TestWithParam<int> {};

TEST_P(RecordingComplete, EveryAcceptedSampleAndEveryPlannedFromArrivalIsRecorded) {
  const int seed = GetParam();
  TempDir dir;
  auto launch = twelve_robot_launch();
  launch["world"]["seed"] = seed;
  const auto start = std::chrono::steady_clock::now();
  const auto run = run_launch(dir, launch, 110 + seed);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_TRUE(run.result["completed"].get<bool>()) << run.out;
  const std::string run_id = run.result["run_id"];
  swarm::recording::Recording rec(run.result["recording"].get<std::string>(),
                                  swarm::recording::Recording::Mode::kReadOnly);
  const auto samples = positions_of(rec, run_id, "rt/swarm/rssi");
  const auto arrivals = positions_of(rec, run_id, "rt/swarm/robot_status", "ROBOT_ARRIVED");

  // Accepted samples: the swarm state of iteration i holds, for every robot that took part, the
  // position of its accepted sample of iteration i; and the optimizer counts what it accepted.
  std::set<Key> used_samples;
  int missing_samples = 0;
  for (const auto& [iteration, state] : swarm_states(rec)) {
    for (const auto& p : state["particles"]) {
      const auto lost_at = p["lost_at_iteration"].get<int>();
      if (!p["alive"].get<bool>() && lost_at <= iteration) continue;
      const Key key{p["robot_id"].get<std::int64_t>(), iteration};
      const auto it = samples.find(key);
      if (it == samples.end()) {
        ++missing_samples;
        continue;
      }
      used_samples.insert(key);
      EXPECT_EQ(it->second.first, p["position"]["x_mm"].get<double>()) << "robot " << key.first;
      EXPECT_EQ(it->second.second, p["position"]["y_mm"].get<double>()) << "robot " << key.first;
    }
  }
  const long accepted = accepted_in_log(read_file(run_dir(dir) + "/logs/optimizer.log"));

  // Arrivals: every plan of iteration i > 0 starts where its robot arrived at iteration i - 1.
  int planned = 0, missing_arrivals = 0;
  rec.for_each_message(run_id, {"rt/swarm/plans"}, [&](const swarm::recording::MessageRow& r) {
    const auto j = nlohmann::json::parse(r.payload_json);
    const int iteration = j["iteration"].get<int>();
    if (iteration == 0) return;
    for (const auto& plan : j["plans"]) {
      ++planned;
      const auto it = arrivals.find({plan["robot_id"].get<std::int64_t>(), iteration - 1});
      if (it == arrivals.end()) {
        ++missing_arrivals;
        continue;
      }
      EXPECT_EQ(plan["waypoints"][0]["x_mm"].get<double>(), it->second.first);
      EXPECT_EQ(plan["waypoints"][0]["y_mm"].get<double>(), it->second.second);
    }
  });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "seed %d: %d iterations in %.1f s; samples accepted %ld, in the recording %zu, missing %d; "
      "arrivals planned from %d, missing %d\n",
      seed, run.result["iterations"].get<int>(), seconds, accepted, used_samples.size(),
      missing_samples, planned, missing_arrivals);
  EXPECT_EQ(missing_samples, 0);
  EXPECT_EQ(missing_arrivals, 0);
  EXPECT_EQ(static_cast<long>(used_samples.size()), accepted);
  EXPECT_GT(planned, 12 * 5);
}

INSTANTIATE_TEST_SUITE_P(TwelveRobots, RecordingComplete, ::testing::Range(1, 11),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return "Seed" + std::to_string(p.param);
                         });

}  // namespace
