// The dashboard's pure core: downsampling, bounded memory, frames as deltas, runs kept apart.
#include "swarm/dashboard/run_model.hpp"

#include <gtest/gtest.h>

#include "swarm/dashboard/client_queue.hpp"
#include "swarm/dashboard/world_view.hpp"

namespace sd = swarm::dashboard;
namespace msg = swarm::msg;

namespace {

constexpr std::int64_t kMs = 1'000'000;

msg::RobotPose pose(std::uint32_t id, double x, double y, const std::string& run = "run-a") {
  msg::RobotPose p;
  p.header().run_id(run);
  p.robot_id(id);
  p.x_mm(x);
  p.y_mm(y);
  p.quality(msg::POSE_OK);
  return p;
}

msg::SwarmState swarm_state(std::uint32_t iteration, double gbest,
                            const std::string& run = "run-a") {
  msg::SwarmState s;
  s.header().run_id(run);
  s.iteration(iteration);
  s.gbest_dbm(gbest);
  s.variant("inertia");
  s.parameters_json(R"({"w":3})");
  return s;
}

}  // namespace

TEST(RunModel, KeepsAtMostThirtyPosesPerRobotPerSecond) {
  sd::RunModel model;
  int kept = 0;
  for (int i = 0; i < 100; ++i) {  // 100 Hz for one second, two robots
    kept += model.on_pose(pose(1, i * 20.0, 0), i * 10 * kMs) ? 1 : 0;
    model.on_pose(pose(2, 0, i * 20.0), i * 10 * kMs);
  }
  EXPECT_GE(kept, 25);
  EXPECT_LE(kept, 34);
  EXPECT_EQ(model.skipped_poses(), static_cast<std::uint64_t>(2 * (100 - kept)));
}

TEST(RunModel, TrailsAndGbestHistoryStayBounded) {
  sd::ModelLimits limits;
  limits.trail_points = 50;
  limits.gbest_points = 40;
  sd::RunModel model(limits);
  for (int i = 0; i < 10000; ++i) {
    model.on_pose(pose(1, i * 50.0, 0), static_cast<std::int64_t>(i) * 100 * kMs);
    model.on_swarm_state(swarm_state(static_cast<std::uint32_t>(i), -60.0 + i * 0.001));
  }
  const auto snap = model.snapshot(0);
  EXPECT_LE(snap["trails"]["1"].size(), 50u);
  EXPECT_LE(snap["gbest"].size(), 40u);
  EXPECT_GE(snap["gbest"].size(), 20u);
  EXPECT_EQ(snap["gbest"].front()[0], 0);    // the first point survives decimation
  EXPECT_EQ(snap["gbest"].back()[0], 9999);  // and so does the latest
}

TEST(RunModel, FramesCarryOnlyNewTrailPointsAndGbest) {
  sd::RunModel model;
  model.on_pose(pose(1, 0, 0), 0);
  model.on_pose(pose(1, 100, 0), 100 * kMs);
  model.on_swarm_state(swarm_state(0, -50));
  auto f1 = model.next_frame(200 * kMs);
  EXPECT_EQ(f1["trail_add"]["1"].size(), 2u);
  ASSERT_EQ(f1["gbest_add"].size(), 1u);
  model.on_pose(pose(1, 200, 0), 300 * kMs);
  model.on_swarm_state(swarm_state(1, -45));
  auto f2 = model.next_frame(400 * kMs);
  EXPECT_EQ(f2["trail_add"]["1"].size(), 1u);
  EXPECT_EQ(f2["trail_add"]["1"][0][0], 200);
  ASSERT_EQ(f2["gbest_add"].size(), 2u);  // the last sent again (may change in place) + the new
  EXPECT_EQ(f2["gbest_add"][1][1], -45);
  EXPECT_EQ(f2["seq"].get<int>(), f1["seq"].get<int>() + 1);
  auto f3 = model.next_frame(500 * kMs);
  EXPECT_TRUE(f3["trail_add"].empty());
}

TEST(RunModel, AgesMarkStalePosesAndSilentServices) {
  sd::RunModel model;
  const std::int64_t kT0 = 1'000'000 * kMs;  // stamps are wall ns; 0 means never
  msg::ServiceHealth h;
  h.header().run_id("run-a");
  h.service("rssi");
  h.level(msg::HEALTH_OK);
  model.on_health(h, kT0);
  model.on_pose(pose(1, 0, 0), kT0);
  auto fresh = model.next_frame(kT0 + 500 * kMs);
  EXPECT_FALSE(fresh["services"][0]["stale"].get<bool>());
  EXPECT_FALSE(fresh["robots"][0]["stale"].get<bool>());
  auto old = model.next_frame(kT0 + 2500 * kMs);
  EXPECT_TRUE(old["services"][0]["stale"].get<bool>());
  EXPECT_TRUE(old["robots"][0]["stale"].get<bool>());
  EXPECT_DOUBLE_EQ(old["services"][0]["age_s"].get<double>(), 2.5);
}

TEST(RunModel, ANewRunConfigStartsOverAndOtherRunsAreIgnored) {
  sd::RunModel model;
  model.on_pose(pose(1, 0, 0, "run-a"), 0);
  model.on_pose(pose(2, 0, 0, "run-b"), 0);  // another run on the same domain: not ours
  EXPECT_EQ(model.snapshot(0)["robots"].size(), 1u);
  msg::RunConfig rc;
  rc.header().run_id("run-b");
  rc.seed(7);
  model.on_run_config(rc, nlohmann::json::object());
  EXPECT_EQ(model.snapshot(0)["robots"].size(), 0u);
  EXPECT_EQ(model.snapshot(0)["run"]["seed"], 7);
  model.on_pose(pose(2, 0, 0, "run-b"), 0);
  EXPECT_EQ(model.snapshot(0)["robots"].size(), 1u);
}

TEST(RunModel, FollowOnlyIgnoresOtherRuns) {
  sd::RunModel model;
  model.follow_only("run-b");
  msg::RunConfig rc;
  rc.header().run_id("run-a");
  model.on_run_config(rc, nlohmann::json::object());
  model.on_pose(pose(1, 0, 0, "run-a"), 1);
  model.on_pose(pose(2, 0, 0, "run-b"), 1);
  const auto snap = model.snapshot(1);
  EXPECT_EQ(snap["run"]["run_id"], "run-b");
  ASSERT_EQ(snap["robots"].size(), 1u);
  EXPECT_EQ(snap["robots"][0]["id"], 2);
}

TEST(RunModel, StrongestReadingAndLostRobots) {
  sd::RunModel model;
  for (double dbm : {-60.0, -40.0, -50.0}) {
    msg::RssiSample s;
    s.header().run_id("run-a");
    s.robot_id(3);
    s.rssi_dbm(dbm);
    s.position().x_mm(dbm);
    model.on_rssi(s, 0);
  }
  auto st = swarm_state(4, -40);
  msg::ParticleState p;
  p.robot_id(3);
  p.alive(false);
  p.lost_at_iteration(4);
  st.particles().push_back(p);
  model.on_swarm_state(st);
  const auto snap = model.snapshot(0);
  EXPECT_EQ(snap["swarm"]["strongest"]["dbm"], -40.0);
  EXPECT_EQ(snap["swarm"]["strongest"]["at"][0], -40.0);
  EXPECT_TRUE(snap["robots"][0]["lost"].get<bool>());
  EXPECT_EQ(snap["robots"][0]["rssi_dbm"], -50.0);
}

TEST(WorldView, DefaultWorldGivesArenaAndACoarseField) {
  const nlohmann::json config{{"resolved_world", {{"field", {{"type", "default"}}}}}};
  const auto v = sd::world_view(config.dump(), 40);
  ASSERT_FALSE(v.contains("error")) << v.dump();
  EXPECT_EQ(v["arena"]["max_x"], 5000.0);
  EXPECT_EQ(v["field"]["cols"], 40);
  EXPECT_EQ(v["field"]["dbm"].size(), 40u * v["field"]["rows"].get<std::size_t>());
  EXPECT_LE(v["field"]["min_dbm"].get<double>(), v["field"]["max_dbm"].get<double>());
}

TEST(RunModel, WithSimulatedSensingTheBeliefCarriesTheTrueFieldAtItsEstimate) {
  sd::Truth truth;
  const nlohmann::json config{{"resolved_world", {{"field", {{"type", "default"}}}}},
                              {"sim_sensing", true}};
  auto view = sd::world_view(config.dump(), 40, &truth);
  ASSERT_NE(truth.field, nullptr);
  EXPECT_FALSE(truth.reachable);  // no floor map: the field's own maximum
  sd::RunModel model;
  msg::RunConfig rc;
  rc.header().run_id("run-a");
  model.on_run_config(rc, view, truth);
  msg::Belief b;
  b.header().run_id("run-a");
  b.estimate().x_mm(2400);
  b.estimate().y_mm(2500);
  model.on_belief(b);
  const auto belief = model.snapshot(0)["belief"];
  ASSERT_TRUE(belief.contains("truth")) << belief.dump();
  EXPECT_NEAR(belief["truth"]["field_dbm"].get<double>(), truth.field->rssi_dbm({2400, 2500}),
              0.005);
  EXPECT_EQ(belief["truth"]["max_dbm"], -28.0);
  EXPECT_EQ(belief["truth"]["error_mm"], 100.0);  // the default map's source is at (2500, 2500)
  // Real sensing (no "sim_sensing"): the world's field is a model, not the truth.
  sd::Truth none;
  sd::world_view(nlohmann::json{{"resolved_world", {{"field", {{"type", "default"}}}}}}.dump(), 40,
                 &none);
  EXPECT_EQ(none.field, nullptr);
}

// On a floor map the page gets the map's obstacle cells and where robot centres stay out, as boxes
// that cover exactly the map's cells of each kind.
TEST(WorldView, AFloorMapComesAsBoxesOfItsObstacleAndKeptOutCells) {
  const std::string shared(SWARM_SHARED_DIR);
  const nlohmann::json config{
      {"resolved_world",
       {{"field", {{"type", "survey"}, {"file", shared + "/data/surveys/flat-ble-a1.csv"}}},
        {"obstacles", shared + "/data/maps/flat.yaml"}}}};
  const auto v = sd::world_view(config.dump(), 40);
  ASSERT_FALSE(v.contains("error")) << v.dump().substr(0, 300);
  ASSERT_TRUE(v["floor"].is_object());
  EXPECT_EQ(v["floor"]["name"], "flat.yaml");
  double obstacle_mm2 = 0.0;
  for (const auto& b : v["floor"]["obstacle"]) {
    obstacle_mm2 +=
        (b[2].get<double>() - b[0].get<double>()) * (b[3].get<double>() - b[1].get<double>());
  }
  // swarm-mapinfo: 5752 occupied and 12531 unknown cells (counted as occupied) of 40 mm.
  EXPECT_NEAR(obstacle_mm2, (5752.0 + 12531.0) * 40.0 * 40.0, 1.0);
  EXPECT_GT(v["floor"]["kept_out"].size(), 100u);
  // Sensed in simulation on the map, the run is judged at the strongest spot a robot can reach:
  // the survey's maximum (-46.68 dBm) lies closer to furniture than a robot's radius.
  auto sensed = config;
  sensed["sim_sensing"] = true;
  sd::Truth truth;
  sd::world_view(sensed.dump(), 40, &truth);
  ASSERT_NE(truth.field, nullptr);
  EXPECT_TRUE(truth.reachable);
  EXPECT_LT(truth.strongest.dbm, truth.field->max_dbm() - 0.1);
  EXPECT_NEAR(truth.strongest.dbm, -47.02, 0.01);  // docs/experiments.md, "Floors with walls"
  EXPECT_TRUE(
      sd::world_view(nlohmann::json{{"resolved_world", {{"field", {{"type", "default"}}}}}}.dump(),
                     40)["floor"]
          .is_null());
}

TEST(WorldView, ABadConfigurationIsReportedNotThrown) {
  EXPECT_TRUE(sd::world_view("not json", 40).contains("error"));
  EXPECT_TRUE(
      sd::world_view(R"({"resolved_world":{"field":{"type":"nope"}}})", 40).contains("error"));
}

TEST(ClientQueue, DropsTheOldestAndFlagsOnce) {
  sd::ClientQueue q(3);
  for (int i = 0; i < 5; ++i) q.push(sd::text_message(std::to_string(i)));
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.dropped(), 2u);
  EXPECT_TRUE(q.take_overflow());
  EXPECT_FALSE(q.take_overflow());
  EXPECT_EQ(*q.pop()->data, "2");
}
