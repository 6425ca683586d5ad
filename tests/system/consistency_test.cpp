// With ideal simulated robots (exact arrival, point robots) and the same seed and configuration,
// the closed loop over DDS must produce exactly the positions and Gbest values that
// swarm-experiment computes in process: without measurement noise, and with it (the rssi service's
// sim backend and the experiment read through the same sensor model with the same keys).
#include <gtest/gtest.h>

#include "swarm/experiment/runner.hpp"
#include "swarm/field/synthetic.hpp"
#include "swarm/pso/params_config.hpp"
#include "swarm/pso/random.hpp"
#include "swarm/sensor/sensor_model.hpp"
#include "system/system_support.hpp"

namespace {

using namespace swarm::test;

struct Variant {
  std::string name;
  nlohmann::json pso;
  int robots;
  nlohmann::json sensor = nullptr;  ///< the rssi service's and the experiment's; null: none
};

class Consistency : public ::testing::TestWithParam<Variant> {};

TEST_P(Consistency, DdsLoopReproducesTheInProcessRunBitForBit) {
  const auto& v = GetParam();
  const std::uint64_t seed = 11;
  TempDir dir;
  auto launch = default_launch();
  launch["world"]["seed"] = seed;
  launch["world"]["robots"] = {{"count", v.robots}, {"radius_mm", 80}};
  service(launch, "gateway")["config"]["sim"]["ideal"] = true;
  service(launch, "planner")["config"] = {{"strategy", "none"}, {"collision_avoidance", false}};
  service(launch, "optimizer")["config"]["pso"] = v.pso;
  if (!v.sensor.is_null()) service(launch, "rssi")["config"]["sensor"] = v.sensor;
  auto run = run_launch(dir, launch, 30);
  ASSERT_EQ(run.exit_code, 0) << run.err;

  // The same run in process.
  const auto field = swarm::field::default_map();
  const auto pso_node = swarm::ConfigNode::from_json(v.pso, "test");
  auto params = swarm::pso::params_from_config({pso_node}, swarm::experiment::search_box(*field));
  params.swarm_size = v.robots;
  std::optional<swarm::sensor::SensorModel> sensor;
  if (!v.sensor.is_null()) {
    sensor.emplace(
        swarm::sensor::parse_sensor_config(swarm::ConfigNode::from_json(v.sensor, "test")), *field,
        "test");
  }
  swarm::experiment::RunWorkspace workspace(params, *field, nullptr, 0.0,
                                            sensor ? &*sensor : nullptr);
  swarm::experiment::RunTrace trace;
  const auto expected = workspace.run(swarm::pso::run_seed(seed, 0), &trace);

  swarm::recording::Recording rec(run.result["recording"].get<std::string>(),
                                  swarm::recording::Recording::Mode::kReadOnly);
  // Executed positions: the sample of robot k (k-th in the world) at iteration i.
  std::map<int, std::map<int, Eigen::Vector2d>> sampled;  // robot index -> iteration -> position
  rec.for_each_message("", {"rt/swarm/rssi"}, [&](const swarm::recording::MessageRow& r) {
    auto j = nlohmann::json::parse(r.payload_json);
    sampled[j["robot_id"].get<int>() - 1][j["iteration"].get<int>()] =
        Eigen::Vector2d(j["position"]["x_mm"].get<double>(), j["position"]["y_mm"].get<double>());
  });
  ASSERT_EQ(sampled.size(), static_cast<size_t>(v.robots));
  for (int k = 0; k < v.robots; ++k) {
    const auto& path = trace.paths[static_cast<size_t>(k)];
    for (size_t i = 0; i < std::min(path.size(), sampled[k].size()); ++i) {
      ASSERT_EQ(sampled[k][static_cast<int>(i)].x(), path[i].x())
          << "robot " << k + 1 << " iteration " << i;
      ASSERT_EQ(sampled[k][static_cast<int>(i)].y(), path[i].y())
          << "robot " << k + 1 << " iteration " << i;
    }
  }
  for (int k = 0; k < v.robots; ++k) {
    EXPECT_EQ(sampled[k].size(), trace.paths[static_cast<size_t>(k)].size())
        << "robot " << k + 1 << ": number of iterations";
  }
  // Gbest per iteration.
  const auto states = swarm_states(rec);
  std::vector<double> gbest_dds;
  for (const auto& [it, s] : states) gbest_dds.push_back(-s["gbest_dbm"].get<double>());
  ASSERT_FALSE(gbest_dds.empty());
  ASSERT_EQ(gbest_dds.size(), trace.gbest_db.size());
  for (size_t i = 0; i < gbest_dds.size(); ++i)
    EXPECT_EQ(gbest_dds[i], trace.gbest_db[i]) << "iteration " << i;
  EXPECT_EQ(-run.result["gbest_dbm"].get<double>(), expected.gbest_db);
  EXPECT_EQ(run.result["iterations"].get<int>(), expected.iterations);
}

INSTANTIATE_TEST_SUITE_P(
    Variants, Consistency,
    ::testing::Values(
        Variant{"InertiaSet2", {{"variant", "inertia"}, {"w", 3}, {"v_max", 500}}, 5},
        Variant{"ConstrictionK073", {{"variant", "constriction"}, {"phi", 4.1}, {"v_max", 500}}, 5},
        // Table III's swarm: more robots than Fast DDS's default 10 instances per topic.
        Variant{
            "Spso2011Ring12", {{"variant", "spso2011"}, {"topology", "ring"}, {"v_max", 500}}, 12},
        // Not PSO: the Gaussian-process surrogate, through the same engine calls.
        Variant{"Surrogate", {{"variant", "surrogate"}, {"v_max", 500}}, 5},
        // Noisy readings, three a stop averaged after outlier rejection, whole dBm.
        Variant{"InertiaSet2Noisy",
                {{"variant", "inertia"}, {"w", 3}, {"v_max", 500}},
                5,
                {{"noise_db", 3.5}, {"readings", 3}, {"quantize_dbm", true}}},
        Variant{"SurrogateNoisy",
                {{"variant", "surrogate"}, {"v_max", 500}},
                5,
                {{"noise_db", 3.5}, {"readings", 3}, {"quantize_dbm", true}}}),
    [](const ::testing::TestParamInfo<Variant>& param) { return param.param.name; });

}  // namespace
