// Faults, each injected into a real run: a robot dies, a service is killed with SIGKILL and
// restarted, localization stops, the recorder is killed.
#include <gtest/gtest.h>
#include <signal.h>

#include "swarm/experiment/runner.hpp"
#include "swarm/field/synthetic.hpp"
#include "swarm/pso/params_config.hpp"
#include "swarm/pso/random.hpp"
#include "system/system_support.hpp"

namespace {

using namespace swarm::test;
using namespace std::chrono_literals;

/// Ideal robots, so a run's outcome is known exactly from the in-process engine.
nlohmann::json ideal_launch(std::uint64_t seed) {
  auto launch = default_launch();
  launch["world"]["seed"] = seed;
  service(launch, "gateway")["config"]["sim"]["ideal"] = true;
  service(launch, "planner")["config"] = {{"strategy", "none"}, {"collision_avoidance", false}};
  return launch;
}

swarm::experiment::RunResult in_process(const nlohmann::json& launch) {
  const auto field = swarm::field::default_map();
  const nlohmann::json pso =
      service(const_cast<nlohmann::json&>(launch), "optimizer")["config"]["pso"];
  auto params = swarm::pso::params_from_config({swarm::ConfigNode::from_json(pso, "test")},
                                               swarm::experiment::search_box(*field));
  params.swarm_size = static_cast<int>(launch["world"]["robots"].value("count", 5));
  swarm::experiment::RunWorkspace workspace(params, *field, nullptr);
  return workspace.run(swarm::pso::run_seed(launch["world"]["seed"].get<std::uint64_t>(), 0));
}

TEST(Faults, ARobotThatDiesIsMarkedLostAndTheSearchFinishesWithTheOthers) {
  TempDir dir;
  auto launch = default_launch();
  service(launch, "gateway")["config"]["sim"]["faults"] = {{{"robot", 3}, {"die_at_iteration", 5}}};
  // Long enough for iteration 0 (the robots drive one by one to their initial positions), short
  // on the as-fast-as-possible clock (a few seconds of wall time while the others wait).
  service(launch, "optimizer")["config"]["barrier_timeout_s"] = 150;
  auto run = run_launch(dir, launch, 40);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.result["completed"].get<bool>());
  EXPECT_EQ(run.result["lost_robots"], nlohmann::json::array({3}));
  swarm::recording::Recording rec(run.result["recording"].get<std::string>(),
                                  swarm::recording::Recording::Mode::kReadOnly);
  const auto states = swarm_states(rec);
  ASSERT_FALSE(states.empty());
  const auto& last = states.rbegin()->second;
  int lost = 0;
  for (const auto& p : last["particles"]) {
    if (p["robot_id"] == 3) {
      EXPECT_FALSE(p["alive"].get<bool>());
      EXPECT_GE(p["lost_at_iteration"].get<int>(), 5);
      ++lost;
    } else {
      EXPECT_TRUE(p["alive"].get<bool>());
    }
  }
  EXPECT_EQ(lost, 1);
  EXPECT_GT(last["iteration"].get<int>(), 6) << "the search went on without robot 3";
}

class KilledService : public ::testing::TestWithParam<std::string> {};

TEST_P(KilledService, SigkillMidRunAndRestartContinuesTheSameRun) {
  const std::string role = GetParam();
  TempDir dir;
  auto launch = ideal_launch(5);
  service(launch, role)["restart"] = true;
  const auto expected = in_process(launch);
  bool killed = false;
  auto run = run_launch(dir, launch, 50, 240s, [&](ChildProcess&) {
    if (!wait_for_iteration(dir, 5, 60s)) return;
    const pid_t pid = find_process(run_dir(dir) + "/config/" + role + ".json");
    if (pid > 0) killed = ::kill(pid, SIGKILL) == 0;
  });
  ASSERT_TRUE(killed) << "could not kill " << role;
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find(role + " exited"), std::string::npos) << run.err;
  EXPECT_TRUE(run.result["completed"].get<bool>());
  // Continued from where it was: the interrupted run ends exactly as an uninterrupted one.
  EXPECT_EQ(-run.result["gbest_dbm"].get<double>(), expected.gbest_db);
  EXPECT_EQ(run.result["iterations"].get<int>(), expected.iterations);
}

INSTANTIATE_TEST_SUITE_P(Roles, KilledService, ::testing::Values("optimizer", "planner", "rssi"));

TEST(Faults, StoppedLocalizationStopsEveryRobotWithin500msAndTheyResume) {
  TempDir dir;
  auto launch = default_launch();
  // Real-time-ish motion, so the robots are moving when localization stops.
  launch["world"]["clock"] = {{"mode", "scaled"}, {"scale", 4}};
  service(launch, "optimizer")["config"]["pso"]["max_iterations"] = 12;
  std::int64_t frozen_at_ns = 0, resumed_at_ns = 0;
  auto run = run_launch(dir, launch, 60, 240s, [&](ChildProcess&) {
    if (!wait_for_iteration(dir, 3, 60s)) return;
    const pid_t pid = find_process(run_dir(dir) + "/config/localization.json");
    if (pid <= 0) return;
    ::kill(pid, SIGSTOP);  // localization freezes: no more poses
    frozen_at_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::system_clock::now().time_since_epoch())
                       .count();
    std::this_thread::sleep_for(1500ms);
    ::kill(pid, SIGCONT);  // poses return
    resumed_at_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::system_clock::now().time_since_epoch())
                        .count();
  });
  ASSERT_GT(frozen_at_ns, 0) << "localization was not frozen";
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.result["completed"].get<bool>());
  swarm::recording::Recording rec(run.result["recording"].get<std::string>(),
                                  swarm::recording::Recording::Mode::kReadOnly);
  // The last pose before the freeze; from it the gateway has 500 ms to hold every robot. It
  // halts them all at once (its health turns ERROR "robots stopped: stale poses ..."); a robot
  // that was driving then reports STOPPED, one at rest keeps its state (ARRIVED carries the
  // executed position the barrier needs) and is held from its next plan on (WAITING, STOPPED).
  // The freeze lands wherever the iteration happens to be: at scale 4 a step's drive takes a few
  // hundred ms, so all robots may well be at rest, and their first STOPPED then waits for the
  // next plan (about a second): that is no late stop, which is why the halt is what is timed.
  std::int64_t last_pose_ns = 0;
  rec.for_each_message("", {"rt/swarm/poses"}, [&](const swarm::recording::MessageRow& r) {
    if (r.receive_stamp_ns <= frozen_at_ns + 50'000'000)
      last_pose_ns = std::max(last_pose_ns, r.receive_stamp_ns);
  });
  std::int64_t halted_at = 0;
  rec.for_each_message("", {"rt/swarm/health"}, [&](const swarm::recording::MessageRow& r) {
    auto j = nlohmann::json::parse(r.payload_json);
    if (halted_at == 0 && j["service"] == "gateway" && j["level"] == "HEALTH_ERROR" &&
        r.receive_stamp_ns >= last_pose_ns &&
        j["message"].get<std::string>().find("stale poses") != std::string::npos) {
      halted_at = r.receive_stamp_ns;
    }
  });
  ASSERT_GT(halted_at, 0) << "the gateway never halted the robots";
  EXPECT_LE(halted_at - last_pose_ns, 500'000'000)
      << "robots halted " << static_cast<double>(halted_at - last_pose_ns) / 1e6
      << " ms after the last pose";
  std::map<std::int64_t, std::string> state_at_halt;  // robot -> its last state before the halt
  std::map<std::int64_t, std::int64_t> stopped_at;    // robot -> its first STOPPED after the pose
  std::map<std::int64_t, bool> moved_while_frozen, moved_after;
  rec.for_each_message("", {"rt/swarm/robot_status"}, [&](const swarm::recording::MessageRow& r) {
    auto j = nlohmann::json::parse(r.payload_json);
    const auto id = j["robot_id"].get<std::int64_t>();
    const std::string state = j["state"];
    if (r.receive_stamp_ns < halted_at) state_at_halt[id] = state;
    if (state == "ROBOT_STOPPED" && r.receive_stamp_ns >= last_pose_ns && !stopped_at.count(id)) {
      stopped_at[id] = r.receive_stamp_ns;
    }
    if (state == "ROBOT_MOVING" && r.receive_stamp_ns > halted_at + 50'000'000 &&
        r.receive_stamp_ns < resumed_at_ns) {
      moved_while_frozen[id] = true;
    }
    if (r.receive_stamp_ns > resumed_at_ns &&
        (state == "ROBOT_MOVING" || state == "ROBOT_ARRIVED")) {
      moved_after[id] = true;
    }
  });
  ASSERT_EQ(state_at_halt.size(), 5u) << "every robot reported before the halt";
  for (const auto& [id, state] : state_at_halt) {
    EXPECT_FALSE(moved_while_frozen.count(id)) << "robot " << id << " drove without poses";
    if (state != "ROBOT_MOVING" && state != "ROBOT_WAITING") continue;  // at rest: held silently
    ASSERT_TRUE(stopped_at.count(id)) << "robot " << id << " was " << state << ", never STOPPED";
    EXPECT_LE(stopped_at[id] - last_pose_ns, 500'000'000)
        << "robot " << id << " stopped after "
        << static_cast<double>(stopped_at[id] - last_pose_ns) / 1e6 << " ms";
  }
  std::cout << "halted " << static_cast<double>(halted_at - last_pose_ns) / 1e6
            << " ms after the last pose; " << stopped_at.size() << " robot(s) reported STOPPED"
            << std::endl;
  EXPECT_FALSE(moved_after.empty()) << "robots resumed when poses returned";
}

TEST(Faults, KilledRecorderLeavesASoundFileWithEverythingUpToTheKill) {
  TempDir dir;
  auto launch = default_launch();
  launch["world"]["clock"] = {{"mode", "scaled"}, {"scale", 4}};
  int iteration_seen = -1;
  auto run = run_launch(dir, launch, 70, 120s, [&](ChildProcess&) {
    if (!wait_for_iteration(dir, 3, 60s)) return;
    {
      swarm::recording::Recording rec(run_dir(dir) + "/recording.sqlite",
                                      swarm::recording::Recording::Mode::kReadOnly);
      iteration_seen = swarm_states(rec).rbegin()->first;
    }
    const pid_t pid = find_process(run_dir(dir) + "/config/recorder.json");
    if (pid > 0) ::kill(pid, SIGKILL);
  });
  ASSERT_GE(iteration_seen, 3);
  EXPECT_NE(run.exit_code, 0) << "the run stops when its recorder dies (restart is off)";
  EXPECT_NE(run.err.find("recorder exited with code -9"), std::string::npos) << run.err;
  swarm::recording::Recording rec(run_dir(dir) + "/recording.sqlite",
                                  swarm::recording::Recording::Mode::kReadOnly);
  EXPECT_EQ(rec.integrity_check(), "ok");
  const auto states = swarm_states(rec);
  ASSERT_FALSE(states.empty());
  EXPECT_GE(states.rbegin()->first, iteration_seen)
      << "everything seen before the kill is still there";
  EXPECT_GT(rec.message_count(), 100);
}

}  // namespace
