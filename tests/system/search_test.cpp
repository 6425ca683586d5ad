// The README's main job: a full simulated search on the default map through swarm-launch.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include "swarm/field/survey.hpp"
#include "system/system_support.hpp"

namespace {

using namespace swarm::test;

TEST(Search, DefaultLaunchFileFindsTheSourceAndRecordsTheRun) {
  TempDir dir;
  auto run = run_launch(dir, default_launch(), 10);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_TRUE(run.result.is_object()) << run.out;
  EXPECT_TRUE(run.result["completed"].get<bool>());
  EXPECT_EQ(run.result["termination"], "stalled");
  // The default map's strongest reading is -28 dBm at the centre; the swarm should end near it
  // (this is one seeded run, not a statistic: the paper's set 2 is ~28.06 on average).
  EXPECT_GE(run.result["gbest_dbm"].get<double>(), -31.0);
  EXPECT_GT(run.result["iterations"].get<int>(), 20);
  EXPECT_GT(run.result["distance_mm"].get<double>(), 1000.0);
  for (const char* key :
       {"source_estimate_mm", "wall_s", "recording", "trajectories_svg", "gbest_svg"}) {
    EXPECT_TRUE(run.result.contains(key)) << key;
  }
  EXPECT_TRUE(std::ifstream(run.result["trajectories_svg"].get<std::string>()).good());
  EXPECT_NE(run.out.find("source estimate:"), std::string::npos) << run.out;

  swarm::recording::Recording rec(run.result["recording"].get<std::string>(),
                                  swarm::recording::Recording::Mode::kReadOnly);
  EXPECT_EQ(rec.integrity_check(), "ok");
  const auto counts = rec.counts_by_topic();
  for (const char* topic :
       {"rt/swarm/targets", "rt/swarm/plans", "rt/swarm/robot_status", "rt/swarm/rssi",
        "rt/swarm/swarm_state", "rt/swarm/poses", "rt/swarm/run_config", "rt/swarm/health"}) {
    EXPECT_GT(counts.count(topic) ? counts.at(topic) : 0, 0) << topic;
  }
  // The run's provenance: configuration, seed and software version.
  const auto runs = rec.runs();
  bool found = false;
  for (const auto& r : runs) {
    if (r.run_id != run.result["run_id"]) continue;
    found = true;
    EXPECT_EQ(r.seed.value_or(0), 1u);
    EXPECT_FALSE(r.software_version.empty());
    EXPECT_NE(r.config_json.find("resolved_world"), std::string::npos);
  }
  EXPECT_TRUE(found);
  // Every robot's samples come one per iteration, and every sampled position is in the arena.
  std::map<std::int64_t, std::set<int>> iterations_by_robot;
  rec.for_each_message(
      run.result["run_id"], {"rt/swarm/rssi"}, [&](const swarm::recording::MessageRow& r) {
        auto j = nlohmann::json::parse(r.payload_json);
        iterations_by_robot[j["robot_id"].get<std::int64_t>()].insert(j["iteration"].get<int>());
        const double x = j["position"]["x_mm"], y = j["position"]["y_mm"];
        EXPECT_TRUE(x >= 0 && x <= 5000 && y >= 0 && y <= 5000) << x << "," << y;
      });
  EXPECT_EQ(iterations_by_robot.size(), 5u);
}

// The same seed must give the same search: the same samples, plans and result, run after run,
// although every service runs on its own schedule. Before the planner planned from the gateway's
// arrivals it planned from localization poses, which an afap clock had left simulated seconds
// behind: plans started where robots had been mid-move, and the distance driven changed by tens
// of metres from run to run.
TEST(Search, TheSameSeedGivesTheSameSearchAndPlansStartWhereTheRobotsStopped) {
  TempDir first_dir, second_dir;
  const auto first = run_launch(first_dir, default_launch(), 150);
  const auto second = run_launch(second_dir, default_launch(), 150);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_EQ(second.exit_code, 0) << second.err;
  for (const char* key :
       {"iterations", "distance_mm", "source_estimate_mm", "gbest_dbm", "termination"}) {
    EXPECT_EQ(first.result[key], second.result[key]) << key;
  }

  swarm::recording::Recording rec(first.result["recording"].get<std::string>(),
                                  swarm::recording::Recording::Mode::kReadOnly);
  std::map<std::pair<std::int64_t, int>, std::pair<double, double>> arrived;  // (robot, iteration)
  rec.for_each_message(first.result["run_id"], {"rt/swarm/robot_status"},
                       [&](const swarm::recording::MessageRow& r) {
                         const auto j = nlohmann::json::parse(r.payload_json);
                         if (j["state"] != "ROBOT_ARRIVED") return;
                         arrived[{j["robot_id"].get<std::int64_t>(), j["iteration"].get<int>()}] = {
                             j["position"]["x_mm"].get<double>(),
                             j["position"]["y_mm"].get<double>()};
                       });
  // Every plan must start exactly where its robot's previous arrival is in the recording, and
  // every such arrival must be there: the recorder's listener only queues the bytes and converts
  // on its own thread, so it keeps up with afap (it once missed 2 of about 155 arrivals, when it
  // converted in the listener and reliable writers overwrote what it had not taken yet).
  int checked = 0, absent = 0, fallbacks = 0;
  rec.for_each_message(
      first.result["run_id"], {"rt/swarm/plans"}, [&](const swarm::recording::MessageRow& r) {
        const auto j = nlohmann::json::parse(r.payload_json);
        const int iteration = j["iteration"].get<int>();
        for (const auto& plan : j["plans"]) {
          fallbacks +=
              plan["reason"].get<std::string>().find("planning failed") != std::string::npos ? 1
                                                                                             : 0;
          if (iteration == 0) continue;
          const auto it = arrived.find({plan["robot_id"].get<std::int64_t>(), iteration - 1});
          if (it == arrived.end()) {
            ++absent;
            continue;
          }
          EXPECT_EQ(plan["waypoints"][0]["x_mm"].get<double>(), it->second.first)
              << "iteration " << iteration;
          EXPECT_EQ(plan["waypoints"][0]["y_mm"].get<double>(), it->second.second)
              << "iteration " << iteration;
          ++checked;
        }
      });
  std::printf(
      "plans checked against the recorded arrivals: %d; arrivals absent from the recording: %d\n",
      checked, absent);
  EXPECT_GE(checked, 5 * 20);
  EXPECT_EQ(absent, 0);
  EXPECT_EQ(fallbacks, 0);  // no iteration where every robot was held by a planning failure
}

TEST(Search, BadLaunchFileIsRefusedBeforeAnythingStarts) {
  TempDir dir;
  auto launch = default_launch();
  service(launch, "gateway")["backend"] = "hovercraft";
  auto run = run_launch(dir, launch, 20, std::chrono::seconds(20));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("services[2].backend: unknown backend for gateway"), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}

}  // namespace

namespace {

using namespace swarm::test;

const std::string kFlatA1 = std::string(SWARM_SHARED_DIR) + "/data/surveys/flat-ble-a1.csv";

struct SurveyRun {
  int exit_code = ChildProcess::kTimedOut;
  std::string err;
  nlohmann::json result;  ///< swarm-launch --json (null when the run did not write it)
};

/// swarm-launch of `launch` (output in dir) on flat-ble-a1 (--survey) with `seed` and the extra
/// arguments, on test domain `domain_offset`; waits at most 240 s.
SurveyRun run_on_flat(const TempDir& dir, nlohmann::json launch, int seed,
                      const std::vector<std::string>& extra = {}, int domain_offset = 0) {
  launch["output_dir"] = dir.file("out");
  const auto file = dir.write("launch.json", launch.dump(2));
  std::vector<std::string> argv{bin("swarm-launch"),
                                file,
                                "--survey",
                                kFlatA1,
                                "--seed",
                                std::to_string(seed),
                                "--json",
                                dir.file("r.json"),
                                "--domain",
                                std::to_string(test_domain(domain_offset))};
  argv.insert(argv.end(), extra.begin(), extra.end());
  ChildProcess p(argv, {}, dir.file("launch"));
  SurveyRun run;
  run.exit_code = p.wait(std::chrono::seconds(240));
  run.err = p.err();
  if (std::ifstream(dir.file("r.json")).good()) {
    run.result = nlohmann::json::parse(read_file(dir.file("r.json")));
  }
  return run;
}

// Closed-loop searches on a measured survey (arena = the survey's bounds): how many end within 1 dB
// of the survey field's strongest reading. The figure is printed (and quoted in the README).
TEST(Search, ClosedLoopOnTheMeasuredFlatSurvey) {
  const int runs = 4;
  int within_1db = 0, completed = 0;
  double field_max = 0;
  for (int seed = 1; seed <= runs; ++seed) {
    TempDir dir;
    const auto run = run_on_flat(dir, default_launch(), seed, {}, seed);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto& r = run.result;
    completed += r["completed"].get<bool>() ? 1 : 0;
    field_max = r["field_max_dbm"].get<double>();
    const double gbest = r["gbest_dbm"].get<double>();
    EXPECT_LE(gbest, field_max + 1e-9) << "no reading above the field's maximum";
    if (gbest >= field_max - 1.0) ++within_1db;
  }
  EXPECT_EQ(completed, runs);
  std::printf(
      "flat-ble-a1 closed loop: %d of %d searches ended within 1 dB of the strongest reading (%.2f "
      "dBm)\n",
      within_1db, runs, field_max);
  RecordProperty("within_1db", within_1db);
}

}  // namespace

namespace {

using namespace swarm::test;

// The surrogate variant in the closed loop over DDS (sim backends) on the measured survey: the
// optimizer service runs it like any PSO variant and reports the model's estimate beside Gbest.
TEST(Search, SurrogateClosedLoopOnTheMeasuredFlatSurvey) {
  TempDir dir;
  auto launch = default_launch();
  service(launch, "optimizer")["config"]["pso"] = {{"variant", "surrogate"}, {"v_max", 500}};
  const auto run = run_on_flat(dir, launch, 1);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto& r = run.result;
  EXPECT_TRUE(r["completed"].get<bool>());
  const double field_max = r["field_max_dbm"].get<double>();
  const double gbest = r["gbest_dbm"].get<double>();
  EXPECT_LE(gbest, field_max + 1e-9);
  EXPECT_GT(r["iterations"].get<int>(), 0);
  const std::string detail = r["termination_detail"].get<std::string>();
  EXPECT_NE(detail.find("model's estimate at"), std::string::npos) << detail;
  std::printf(
      "flat-ble-a1 surrogate closed loop: Gbest %.2f dBm (field maximum %.2f dBm), %d "
      "iterations; %s\n",
      gbest, field_max, r["iterations"].get<int>(), detail.c_str());
}

}  // namespace

namespace {

using namespace swarm::test;

// With the survey's own reading noise ("auto": 3.70 dB a reading on flat-ble-a1) the closed loop
// reports what the true field says of its result: the noise-free field at the search's estimate,
// the estimate's distance from the strongest spot, the readings taken and the simulated duration.
TEST(Search, NoisyClosedLoopOnTheFlatIsJudgedByTheTrueField) {
  TempDir dir;
  auto launch = default_launch();
  service(launch, "optimizer")["config"]["pso"] = {{"variant", "surrogate"}, {"v_max", 500}};
  service(launch, "rssi")["config"]["sensor"] = {{"readings", 3}, {"reading_interval_ms", 100}};
  const auto run = run_on_flat(dir, launch, 1, {"--noise", "auto"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto& r = run.result;
  ASSERT_TRUE(r["completed"].get<bool>());
  const auto field = swarm::field::load_survey(kFlatA1);
  const Eigen::Vector2d estimate(r["source_estimate_mm"][0].get<double>(),
                                 r["source_estimate_mm"][1].get<double>());
  EXPECT_DOUBLE_EQ(r["field_at_estimate_dbm"].get<double>(), field->rssi_dbm(estimate));
  EXPECT_DOUBLE_EQ(r["estimate_error_mm"].get<double>(), (estimate - field->argmax_mm()).norm());
  EXPECT_LE(r["field_at_estimate_dbm"].get<double>(), r["field_max_dbm"].get<double>());
  // Every sample is 3 readings (kept + rejected), one per robot per iteration and placement.
  const int iterations = r["iterations"].get<int>();
  EXPECT_EQ(r["readings"].get<long>(), 3L * 5 * (iterations + 1));
  // The sim clock's span plus 0.3 s of reading per stop.
  EXPECT_GT(r["sim_duration_s"].get<double>(), 0.3 * (iterations + 1));
  // Gbest is one reading: with 3.7 dB of noise on each, the best of hundreds lies above the
  // strongest level of the noise-free field, which is why runs are judged by the field instead.
  std::printf(
      "flat-ble-a1 surrogate with the survey's noise: field %.2f dBm at the estimate (max %.2f, "
      "%.0f mm away), Gbest %.2f dBm, %ld readings, %.0f s simulated\n",
      r["field_at_estimate_dbm"].get<double>(), r["field_max_dbm"].get<double>(),
      r["estimate_error_mm"].get<double>(), r["gbest_dbm"].get<double>(), r["readings"].get<long>(),
      r["sim_duration_s"].get<double>());
}

TEST(Search, ABadNoiseIsRefusedBeforeAnythingStarts) {
  TempDir dir;
  auto launch = default_launch();
  launch["output_dir"] = dir.file("out");
  const auto file = dir.write("launch.json", launch.dump(2));
  for (const auto& [noise, message] :
       {std::pair<std::string, std::string>{"-2", "--noise: must be a number of dB"},
        {"auto", "sensor.noise_db: \"auto\" needs a survey field"}}) {
    ChildProcess p(
        {bin("swarm-launch"), file, "--noise", noise, "--domain", std::to_string(test_domain())},
        {}, dir.file("launch-" + noise));
    EXPECT_EQ(p.wait(std::chrono::seconds(20)), 2) << p.err();
    EXPECT_NE(p.err().find(message), std::string::npos) << p.err();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}

}  // namespace
