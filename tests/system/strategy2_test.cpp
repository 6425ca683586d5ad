// Strategy 2 (Bug 1) on the robots' own sensor over DDS: the planner plans a loop round the
// obstacle without reading the field, the gateway stops at each sample point, the rssi service
// measures there, and the robot leaves at the strongest reading. With ideal simulated robots and
// exact readings the closed loop must leave every obstacle exactly where the in-process Bug 1
// goes (swarm-experiment's planning with the field), for every robot in every iteration.
#include <gtest/gtest.h>

#include "swarm/field/synthetic.hpp"
#include "swarm/planning/plan.hpp"
#include "swarm/planning/scenario.hpp"
#include "system/system_support.hpp"

namespace {

using namespace swarm::test;
using V = Eigen::Vector2d;

V point(const nlohmann::json& j) { return {j["x_mm"].get<double>(), j["y_mm"].get<double>()}; }

const std::string kObstacles =
    std::string(SWARM_SOURCE_DIR) + "/deploy/maps/default-obstacles.json";

TEST(Strategy2, TheSimLoopLeavesEveryObstacleWhereInProcessBug1Does) {
  TempDir dir;
  auto launch = strategy2_launch();
  launch["world"]["seed"] = 4;
  service(launch, "gateway")["config"]["sim"]["ideal"] = true;
  service(launch, "rssi")["config"] = {{"samples", 1}};  // the field's value, bit for bit
  // Point robots, as swarm-experiment plans them.
  service(launch, "planner")["config"] = {{"strategy", "strategy2"},
                                          {"collision_avoidance", false}};
  auto run = run_launch(dir, launch, 40);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  swarm::recording::Recording rec(run.result["recording"].get<std::string>(),
                                  swarm::recording::Recording::Mode::kReadOnly);
  std::map<int, nlohmann::json> targets, plans;  // iteration -> message
  std::map<std::pair<int, int>, V> executed;     // (robot, iteration) -> sample position
  std::map<std::pair<int, int>, int> readings;   // (robot, iteration) -> walk readings
  rec.for_each_message(
      "", {"rt/swarm/targets", "rt/swarm/plans", "rt/swarm/rssi", "rt/swarm/boundary_rssi"},
      [&](const swarm::recording::MessageRow& r) {
        auto j = nlohmann::json::parse(r.payload_json);
        if (r.topic == "rt/swarm/targets") {
          targets[j["iteration"].get<int>()] = j;
        } else if (r.topic == "rt/swarm/plans") {
          plans[j["iteration"].get<int>()] = j;
        } else {
          const std::pair<int, int> key{j["robot_id"].get<int>(), j["iteration"].get<int>()};
          if (r.topic == "rt/swarm/rssi") {
            executed[key] = point(j["position"]);
          } else {
            EXPECT_EQ(j["walk_point"].get<int>(), readings[key] + 1);
            ++readings[key];
          }
        }
      });
  ASSERT_GT(targets.size(), 5u);

  swarm::planning::PlanningOptions options;
  options.strategy = swarm::planning::StaticStrategy::kStrategy2;
  options.collision_avoidance = false;
  options.robot_radius_mm = 80;
  const swarm::planning::PlanningProblem problem(swarm::planning::load_obstacle_map(kObstacles),
                                                 options);
  const auto field = swarm::field::default_map();
  const swarm::planning::Sampler sample = [&](const V& p) { return field->rssi_dbm(p); };
  int walks = 0, compared = 0;
  for (const auto& [iteration, msg] : targets) {
    std::vector<V> starts, goals;
    std::vector<int> ids;
    for (const auto& t : msg["targets"]) {
      ASSERT_TRUE(t["has_start"].get<bool>());
      ids.push_back(t["robot_id"].get<int>());
      starts.push_back(point(t["start"]));
      goals.push_back(point(t["target"]));
    }
    swarm::planning::Rng rng(1);  // Strategy 2 draws nothing
    const auto expected = swarm::planning::plan_iteration(problem, starts, goals, sample, rng);
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const std::pair<int, int> key{ids[k], iteration};
      if (!executed.count(key)) continue;  // the run ended before this robot's sample
      ++compared;
      const auto& rp = expected.robots[k];
      EXPECT_EQ(executed[key], rp.final_target_mm)
          << "robot " << ids[k] << " iteration " << iteration;
      if (rp.decision != swarm::planning::StaticDecision::kStrategy2) {
        EXPECT_EQ(readings[key], 0) << "robot " << ids[k] << " iteration " << iteration;
        continue;
      }
      ++walks;
      EXPECT_EQ(readings[key], static_cast<int>(rp.boundary_samples.size()))
          << "robot " << ids[k] << " iteration " << iteration;
    }
  }
  std::printf("%d robot moves compared, %d of them walks round an obstacle\n", compared, walks);
  EXPECT_GT(walks, 3) << "the seed should make robots walk round obstacles";
  EXPECT_GT(compared, 20);
}

}  // namespace
