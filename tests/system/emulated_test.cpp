// End to end through the real device code paths: swarm-device-emulator plays three Shield-Bots
// behind an XBee, a Vicon Tracker and the robots' RSSI radios; swarm-launch runs a short search on
// deploy/launch/emulated.json with localization vicon, gateway xbee and rssi xbee talking to it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <regex>
#include <set>

#include "system/emulated_support.hpp"

namespace {

using namespace swarm::test;
using namespace std::chrono_literals;

TEST(Emulated, AShortSearchThroughTheRealDeviceBackendsIsRecorded) {
  TempDir dir;
  const int vicon_port = 42000 + static_cast<int>(getpid() % 20000);
  const auto launch = emulated_launch(dir, vicon_port);
  const auto launch_file = dir.write("emulated.json", launch.dump(2));
  ChildProcess emulator({bin("swarm-device-emulator"), launch_file}, {}, dir.file("emulator"));
  ASSERT_TRUE(wait_for_text(emulator, "ready: Vicon object stream", 20s)) << emulator.err();
  EXPECT_TRUE(std::filesystem::is_symlink(dir.file("dev/robots.tty")));

  auto run = run_launch(dir, launch, 70, std::chrono::seconds(110));
  emulator.signal(SIGTERM);
  EXPECT_EQ(emulator.wait(20s), 0) << emulator.err();
  EXPECT_FALSE(std::filesystem::exists(dir.file("dev/robots.tty")));  // the emulator cleans up
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
  ASSERT_TRUE(run.result.is_object()) << run.out;
  EXPECT_TRUE(run.result["completed"].get<bool>()) << run.out;
  EXPECT_EQ(run.result["iterations"].get<int>(), 5) << run.out;
  EXPECT_TRUE(run.result["lost_robots"].empty()) << run.out;
  EXPECT_NE(emulator.err().find("robot command(s) delivered"), std::string::npos) << emulator.err();

  swarm::recording::Recording rec(run.result["recording"].get<std::string>(),
                                  swarm::recording::Recording::Mode::kReadOnly);
  const std::string run_id = run.result["run_id"];
  // Iterations advanced.
  const auto states = swarm_states(rec);
  ASSERT_FALSE(states.empty());
  EXPECT_GE(states.rbegin()->first, 4);
  // Samples from every robot, from the XBee radios, with the configured 5 readings each.
  std::map<int, std::set<int>> sampled;
  rec.for_each_message(run_id, {"rt/swarm/rssi"}, [&](const swarm::recording::MessageRow& r) {
    auto j = nlohmann::json::parse(r.payload_json);
    sampled[j["robot_id"].get<int>()].insert(j["iteration"].get<int>());
    EXPECT_EQ(j["source"], "xbee");
    EXPECT_EQ(j["sample_count"].get<int>(), 5);
    EXPECT_LE(j["rssi_dbm"].get<double>(), -30.0);
    const double x = j["position"]["x_mm"], y = j["position"]["y_mm"];
    EXPECT_TRUE(x >= 0 && x <= 1500 && y >= 0 && y <= 1500) << x << "," << y;
  });
  ASSERT_EQ(sampled.size(), 3u);
  for (const auto& [robot, iterations] : sampled)
    EXPECT_GE(iterations.size(), 5u) << "robot " << robot;
  // Which backend drove and tracked each robot: every status says xbee, every pose vicon.
  std::set<std::string> status_backends, pose_sources;
  rec.for_each_message(
      run_id, {"rt/swarm/robot_status"}, [&](const swarm::recording::MessageRow& r) {
        status_backends.insert(nlohmann::json::parse(r.payload_json)["backend"].get<std::string>());
      });
  rec.for_each_message(run_id, {"rt/swarm/poses"}, [&](const swarm::recording::MessageRow& r) {
    pose_sources.insert(nlohmann::json::parse(r.payload_json)["source"].get<std::string>());
  });
  EXPECT_EQ(status_backends, std::set<std::string>{"xbee"});
  EXPECT_EQ(pose_sources, std::set<std::string>{"vicon"});
  bool found = false;
  for (const auto& r : rec.runs()) {
    if (r.run_id != run_id) continue;
    found = true;
    EXPECT_NE(r.config_json.find("\"backend\":\"xbee\""), std::string::npos)
        << r.config_json.substr(0, 400);
  }
  EXPECT_TRUE(found);
}

// A mixed swarm: robots 1 and 2 are emulated Shield-Bots on the XBee link, tracked by Vicon and
// sensed by their radios; robot 3 is simulated in the gateway, which publishes its poses, and
// sampled by the sim backend. The recording says which robot was which.
TEST(Emulated, AMixedSwarmRecordsWhichRobotWasRealAndWhichSimulated) {
  TempDir dir;
  const int vicon_port = 42000 + static_cast<int>((getpid() + 7) % 20000);
  auto launch = emulated_launch(dir, vicon_port);
  auto& loc = service(launch, "localization")["config"];
  loc["untracked_robots"] = {3};
  loc["vicon"]["robots"].erase(2);
  auto& link = service(launch, "gateway")["config"]["xbee"]["link"]["robots"];
  link.erase(2);
  auto& rs = service(launch, "rssi")["config"]["xbee"];
  rs["robots"].erase(1);
  rs["simulated_robots"] = {3};
  service(launch, "optimizer")["config"]["pso"]["max_iterations"] = 3;
  const auto launch_file = dir.write("mixed.json", launch.dump(2));
  ChildProcess emulator({bin("swarm-device-emulator"), launch_file}, {}, dir.file("emulator"));
  ASSERT_TRUE(wait_for_text(emulator, "ready: Vicon object stream", 20s)) << emulator.err();
  EXPECT_NE(emulator.err().find("ready: 2 robot(s) behind the XBee"), std::string::npos)
      << emulator.err();

  auto run = run_launch(dir, launch, 70, std::chrono::seconds(110));
  emulator.signal(SIGTERM);
  EXPECT_EQ(emulator.wait(20s), 0) << emulator.err();
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
  EXPECT_TRUE(run.result["completed"].get<bool>()) << run.out;
  EXPECT_EQ(run.result["iterations"].get<int>(), 3) << run.out;

  swarm::recording::Recording rec(run.result["recording"].get<std::string>(),
                                  swarm::recording::Recording::Mode::kReadOnly);
  const std::string run_id = run.result["run_id"];
  std::map<int, std::set<std::string>> status_backend, pose_source, rssi_source;
  auto collect = [&](const char* topic, const char* field,
                     std::map<int, std::set<std::string>>& into) {
    rec.for_each_message(run_id, {topic}, [&](const swarm::recording::MessageRow& r) {
      auto j = nlohmann::json::parse(r.payload_json);
      into[j["robot_id"].get<int>()].insert(j[field].get<std::string>());
    });
  };
  collect("rt/swarm/robot_status", "backend", status_backend);
  collect("rt/swarm/poses", "source", pose_source);
  collect("rt/swarm/rssi", "source", rssi_source);
  const std::set<std::string> xbee{"xbee"}, sim{"sim"}, vicon{"vicon"};
  EXPECT_EQ(status_backend[1], xbee);
  EXPECT_EQ(status_backend[2], xbee);
  EXPECT_EQ(status_backend[3], sim);
  EXPECT_EQ(pose_source[1], vicon);
  EXPECT_EQ(pose_source[2], vicon);
  EXPECT_EQ(pose_source[3], sim);
  EXPECT_EQ(rssi_source[1], xbee);
  EXPECT_EQ(rssi_source[2], xbee);
  EXPECT_EQ(rssi_source[3], sim);
}

}  // namespace

namespace {

// The lab case of "no orphans": the gateway drives real (here emulated) Shield-Bots over the XBee
// link. SIGKILL of the launcher mid-run must stop every service within 2 s, the gateway sending
// its last stop to every robot on the way out (its link summary is the line it logs after that).
TEST(Emulated, AKilledLauncherStopsTheXbeeGatewayAndEveryServiceWithin2s) {
  TempDir dir;
  const int vicon_port = 42000 + static_cast<int>((getpid() + 7) % 20000);
  auto launch = emulated_launch(dir, vicon_port);
  const auto launch_file = dir.write("emulated.json", launch.dump(2));
  ChildProcess emulator({bin("swarm-device-emulator"), launch_file}, {}, dir.file("emulator"));
  ASSERT_TRUE(wait_for_text(emulator, "ready: Vicon object stream", 20s)) << emulator.err();
  std::map<std::string, pid_t> pids;
  std::chrono::milliseconds gone{0};
  auto run = run_launch(dir, launch, 80, 120s, [&](ChildProcess& launcher) {
    gone = kill_launcher_mid_run(dir, launcher, pids);
  });
  emulator.signal(SIGTERM);
  EXPECT_EQ(emulator.wait(20s), 0) << emulator.err();
  EXPECT_EQ(run.exit_code, -SIGKILL);
  ASSERT_EQ(pids.size(), run_roles().size());
  for (const auto& [role, pid] : pids) EXPECT_GT(pid, 0) << role << " was not running";
  EXPECT_LT(gone.count(), 2000) << "services outlived the launcher";
  std::printf("xbee run: services gone %lld ms after SIGKILL of the launcher\n",
              static_cast<long long>(gone.count()));
  const auto gateway_log = read_file(run_dir(dir) + "/logs/gateway.log");
  EXPECT_NE(gateway_log.find("xbee link"), std::string::npos) << gateway_log;
  // Every Shield-Bot was told to stop, and that was the last it heard (not left to its deadman).
  const auto emulator_log = emulator.err();
  const auto robots = launch["world"]["robots"]["count"].get<int>();
  for (int id = 1; id <= robots; ++id) {
    std::smatch m;
    const std::regex line("robot " + std::to_string(id) +
                          ": \\d+ command\\(s\\), (\\d+) stop\\(s\\), last command ([a-z-]+), mode "
                          "([a-z-]+)");
    ASSERT_TRUE(std::regex_search(emulator_log, m, line)) << emulator_log;
    EXPECT_GE(std::stoi(m[1]), 1) << "robot " << id;
    EXPECT_EQ(m[2], "stop") << "robot " << id;
    EXPECT_EQ(m[3], "idle") << "robot " << id;
  }
  expect_sound_recording_of_stopped_robots(run_dir(dir) + "/recording.sqlite");
}

}  // namespace
