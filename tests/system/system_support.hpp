#pragma once
// Helpers for whole-system tests: write a launch file into a temporary folder, run swarm-launch,
// read its result and recording.
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "support/process.hpp"
#include "swarm/recording/recording.hpp"

namespace swarm::test {

/// The default launch file with its comments stripped, as JSON to modify.
inline nlohmann::json default_launch() {
  return nlohmann::json::parse(read_file(std::string(SWARM_SOURCE_DIR) + "/deploy/launch/sim.json"),
                               nullptr, true, /*ignore_comments=*/true);
}

/// deploy/launch/sim-strategy2.json (Strategy 2 measured on the walk, the default obstacle map),
/// its obstacle map named by absolute path, since the launch file is written to a test's folder.
/// Every topic carries messages in its run, rt/swarm/boundary_rssi included.
inline nlohmann::json strategy2_launch() {
  auto launch = nlohmann::json::parse(
      read_file(std::string(SWARM_SOURCE_DIR) + "/deploy/launch/sim-strategy2.json"), nullptr, true,
      /*ignore_comments=*/true);
  launch["world"]["obstacles"] =
      std::string(SWARM_SOURCE_DIR) + "/deploy/maps/default-obstacles.json";
  return launch;
}

#ifdef SWARM_SHARED_DIR
/// deploy/launch/flat.json (the surrogate on the flat's floor map) with its files named by absolute
/// path. rt/swarm/map carries the map in its run; rt/swarm/boundary_rssi carries nothing.
inline nlohmann::json flat_launch() {
  auto launch = nlohmann::json::parse(
      read_file(std::string(SWARM_SOURCE_DIR) + "/deploy/launch/flat.json"), nullptr, true,
      /*ignore_comments=*/true);
  const std::string shared = SWARM_SHARED_DIR;
  launch["world"]["field"]["file"] = shared + "/data/surveys/flat-ble-a1.csv";
  launch["world"]["obstacles"] = shared + "/data/maps/flat.yaml";
  return launch;
}
#endif

inline nlohmann::json& service(nlohmann::json& launch, const std::string& role) {
  for (auto& s : launch["services"]) {
    if (s["role"] == role) {
      if (!s.contains("config")) s["config"] = nlohmann::json::object();
      return s;
    }
  }
  throw std::runtime_error("no service " + role);
}

struct LaunchRun {
  int exit_code = 0;
  nlohmann::json result;
  std::string out, err;
};

/// Runs swarm-launch on `launch` (output into dir) on this test's domain (test_domain()), or, with
/// domain_base < 0, on one the launcher picks; waits at most timeout.
inline LaunchRun run_launch(const TempDir& dir, nlohmann::json launch, int domain_base,
                            std::chrono::seconds timeout = std::chrono::seconds(240),
                            const std::function<void(ChildProcess&)>& while_running = {}) {
  launch["output_dir"] = dir.file("out");
  const auto file = dir.write("launch.json", launch.dump(2));
  const auto json = dir.file("result.json");
  std::vector<std::string> argv{bin("swarm-launch"), file, "--json", json};
  if (domain_base >= 0) {
    argv.push_back("--domain");
    argv.push_back(std::to_string(test_domain()));
  }
  ChildProcess p(argv, {}, dir.file("launch"));
  if (while_running) while_running(p);
  LaunchRun r;
  r.exit_code = p.wait(timeout);
  r.out = p.out();
  r.err = p.err();
  if (std::ifstream(json).good()) r.result = nlohmann::json::parse(read_file(json));
  return r;
}

/// The run folder of the (only) run in dir/out.
inline std::string run_dir(const TempDir& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir.file("out")))
    return e.path().string();
  return {};
}

/// Waits until a file whose path contains `needle` appears under dir (bounded).
inline bool wait_for_file(const std::string& path, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (std::ifstream(path).good()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

/// pid of the process whose command line contains `needle`, or -1. Tests run in parallel: the
/// needle must be this test's own run folder, or another test's service would be found.
inline pid_t find_process(const std::string& needle) {
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = read_file(e.path().string() + "/cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(needle) != std::string::npos &&
        cmdline.find("swarm-launch") == std::string::npos) {
      return static_cast<pid_t>(std::stol(name));
    }
  }
  return -1;
}

/// Swarm states of a recording, by iteration (the latest per iteration).
inline std::map<int, nlohmann::json> swarm_states(const swarm::recording::Recording& rec) {
  std::map<int, nlohmann::json> states;
  rec.for_each_message("", {"rt/swarm/swarm_state"}, [&](const swarm::recording::MessageRow& r) {
    auto j = nlohmann::json::parse(r.payload_json);
    states[j["iteration"].get<int>()] = j;
  });
  return states;
}

/// Waits until the run's recording holds a swarm state of at least `iteration`.
inline bool wait_for_iteration(const TempDir& dir, int iteration, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    const std::string rd = std::filesystem::exists(dir.file("out")) ? run_dir(dir) : "";
    if (!rd.empty() && std::ifstream(rd + "/recording.sqlite").good()) {
      try {
        swarm::recording::Recording rec(rd + "/recording.sqlite",
                                        swarm::recording::Recording::Mode::kReadOnly);
        const auto states = swarm_states(rec);
        if (!states.empty() && states.rbegin()->first >= iteration) return true;
      } catch (const std::exception&) {
        // The recorder may be creating the schema right now; try again.
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

/// The robots of the recording's last swarm state that took part in its iteration but whose RSSI
/// sample of that iteration is not recorded: empty when the last iteration is whole. `iteration`
/// gets the last state's iteration (-1: no state at all).
inline std::vector<int> last_iteration_gaps(const swarm::recording::Recording& rec,
                                            int& iteration) {
  const auto states = swarm_states(rec);
  iteration = states.empty() ? -1 : states.rbegin()->first;
  if (states.empty()) return {};
  std::set<int> sampled;
  rec.for_each_message("", {"rt/swarm/rssi"}, [&](const swarm::recording::MessageRow& r) {
    const auto j = nlohmann::json::parse(r.payload_json);
    if (j["iteration"].get<int>() == iteration) sampled.insert(j["robot_id"].get<int>());
  });
  std::vector<int> missing;
  for (const auto& p : states.rbegin()->second["particles"]) {
    if (!p["alive"].get<bool>() && p["lost_at_iteration"].get<int>() <= iteration) continue;
    const int id = p["robot_id"].get<int>();
    if (!sampled.count(id)) missing.push_back(id);
  }
  return missing;
}

/// Each robot's last recorded status state ("ROBOT_MOVING", "ROBOT_STOPPED", ...), by robot id.
inline std::map<int, std::string> last_robot_states(const swarm::recording::Recording& rec) {
  std::map<int, std::string> last;
  rec.for_each_message("", {"rt/swarm/robot_status"}, [&](const swarm::recording::MessageRow& r) {
    const auto j = nlohmann::json::parse(r.payload_json);
    last[j["robot_id"].get<int>()] = j["state"].get<std::string>();
  });
  return last;
}

/// What a recording left by a killed launcher must be: SQLite's integrity check passes, the
/// recorder closed it (no write-ahead log left, the run's end stamped) and its last iteration is
/// whole. Non-fatal expectations.
inline void expect_sound_recording(const std::string& file) {
  swarm::recording::Recording rec(file, swarm::recording::Recording::Mode::kReadOnly);
  EXPECT_EQ(rec.integrity_check(), "ok");
  EXPECT_FALSE(std::filesystem::exists(file + "-wal")) << "the recorder closed its file cleanly";
  const auto runs = rec.runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_TRUE(runs.front().ended_ns.has_value()) << "the recorder stamped the run's end";
  int iteration = -1;
  const auto gaps = last_iteration_gaps(rec, iteration);
  EXPECT_GE(iteration, 2);
  EXPECT_TRUE(gaps.empty()) << gaps.size() << " robot(s) without a sample of iteration "
                            << iteration << ", the last recorded";
}

/// A sound recording (above) in which no robot's last status says it was still driving or about
/// to: the gateway halted them all before it went, and the recorder recorded that.
inline void expect_sound_recording_of_stopped_robots(const std::string& file) {
  expect_sound_recording(file);
  swarm::recording::Recording rec(file, swarm::recording::Recording::Mode::kReadOnly);
  const auto last = last_robot_states(rec);
  EXPECT_FALSE(last.empty());
  std::map<std::string, int> counts;
  for (const auto& [robot, state] : last) ++counts[state];
  std::printf("robots' last recorded status:");
  for (const auto& [state, n] : counts) std::printf(" %d %s", n, state.c_str());
  std::printf("\n");
  for (const auto& [robot, state] : last) {
    EXPECT_TRUE(state != "ROBOT_MOVING" && state != "ROBOT_WAITING")
        << "robot " << robot << " was left " << state;
  }
}

/// True while `pid` is a live process (a zombie nobody has reaped yet counts as gone).
inline bool process_alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return false;
  const auto close = text.rfind(')');
  return close != std::string::npos && close + 2 < text.size() && text[close + 2] != 'Z';
}

/// The services swarm-launch starts for a whole search.
inline const std::vector<std::string>& run_roles() {
  static const std::vector<std::string> roles{"recorder", "localization", "gateway",
                                              "rssi",     "planner",      "optimizer"};
  return roles;
}

/// SIGKILLs the launcher once the search is at iteration 2 and returns how long its services took
/// to be gone (10 s when some outlived that: those are killed); `pids` gets the services it found.
inline std::chrono::milliseconds kill_launcher_mid_run(const TempDir& dir, ChildProcess& launcher,
                                                       std::map<std::string, pid_t>& pids) {
  using namespace std::chrono_literals;
  if (!wait_for_iteration(dir, 2, 90s)) return 10s;
  for (const auto& role : run_roles())
    pids[role] = find_process(run_dir(dir) + "/config/" + role + ".json");
  launcher.signal(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - killed < 10s) {
    bool any = false;
    for (const auto& [role, pid] : pids) any = any || (pid > 0 && process_alive(pid));
    if (!any) {
      return std::chrono::duration_cast<std::chrono::milliseconds>(
          std::chrono::steady_clock::now() - killed);
    }
    std::this_thread::sleep_for(10ms);
  }
  for (const auto& [role, pid] : pids) {
    if (pid > 0) ::kill(pid, SIGKILL);  // leave nothing behind for the next test
  }
  return 10s;
}

}  // namespace swarm::test
