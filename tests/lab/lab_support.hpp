#pragma once
// A lab run on simulated hosts: a manifest over the default launch file, one swarm-launch per
// host (each inside its namespace), the result of every host and the iteration times.
#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lab/lab_network.hpp"
#include "system/system_support.hpp"

namespace swarm::test {

struct HostRun {
  int exit_code = 0;
  nlohmann::json result;
  std::string out, err;
};

struct LabRun {
  std::vector<HostRun> hosts;
  std::string run_id;
  std::string recording;  ///< on the recorder's host
};

/// Writes the launch file and a manifest placing `services[i]` on host i; `extra` is merged into
/// the manifest (dds_profiles, discovery_server, security).
inline std::string write_manifest(const TempDir& dir, const LabNetwork& net,
                                  const std::vector<std::vector<std::string>>& services,
                                  const nlohmann::json& extra) {
  auto launch = default_launch();
  launch["output_dir"] = dir.file("out");
  dir.write("launch.json", launch.dump(2));
  nlohmann::json m = {
      {"name", "netns"}, {"launch", "launch.json"}, {"hosts", nlohmann::json::object()}};
  for (std::size_t i = 0; i < services.size(); ++i) {
    m["hosts"]["h" + std::to_string(i)] = {{"address", net.address(static_cast<int>(i))},
                                           {"services", services[i]}};
  }
  m.update(extra);
  return dir.write("manifest.json", m.dump(2));
}

/// Starts host `i`'s swarm-launch of a manifest inside its namespace (its --json next to the
/// manifest as result-h<i>.json, output as launch-h<i>.*).
inline std::unique_ptr<ChildProcess> start_lab_host(
    const TempDir& dir, const LabNetwork& net, const std::string& manifest, int i,
    const std::string& run_id, int domain, const std::vector<std::string>& extra_args = {}) {
  auto argv = net.in_host(i);
  for (const auto& a : std::vector<std::string>{
           bin("swarm-launch"), "--manifest", manifest, "--host", "h" + std::to_string(i),
           "--run-id", run_id, "--domain", std::to_string(domain), "--json",
           dir.file("result-h" + std::to_string(i) + ".json")}) {
    argv.push_back(a);
  }
  for (const auto& a : extra_args) argv.push_back(a);
  return std::make_unique<ChildProcess>(argv, std::vector<std::string>{},
                                        dir.file("launch-h" + std::to_string(i)));
}

/// Starts one swarm-launch per host (host 0 last: it runs the optimizer and waits for the others)
/// and waits for all of them.
inline LabRun run_lab(const TempDir& dir, const LabNetwork& net, const std::string& manifest,
                      int hosts, const std::vector<std::string>& extra_args = {},
                      std::chrono::seconds timeout = std::chrono::seconds(150)) {
  LabRun run;
  run.run_id = "netns-" + std::to_string(getpid());
  const int domain = test_domain();
  std::vector<std::unique_ptr<ChildProcess>> launchers(hosts);
  for (int i = hosts - 1; i >= 0; --i) {
    launchers[i] = start_lab_host(dir, net, manifest, i, run.run_id, domain, extra_args);
  }
  const auto end = std::chrono::steady_clock::now() + timeout;
  run.hosts.resize(hosts);
  for (int i = 0; i < hosts; ++i) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        end - std::chrono::steady_clock::now());
    auto& h = run.hosts[i];
    h.exit_code = launchers[i]->wait(std::max(left, std::chrono::milliseconds(1)));
    h.out = launchers[i]->out();
    h.err = launchers[i]->err();
    const auto json = dir.file("result-h" + std::to_string(i) + ".json");
    if (std::ifstream(json).good()) h.result = nlohmann::json::parse(read_file(json));
  }
  run.recording = dir.file("out") + "/" + run.run_id + "/recording.sqlite";
  return run;
}

struct IterationTimes {
  std::vector<double>
      seconds;  ///< wall time from one iteration's swarm state to the next (from 1 on)
  double mean() const {
    double s = 0;
    for (double v : seconds) s += v;
    return seconds.empty() ? 0 : s / static_cast<double>(seconds.size());
  }
  double max() const {
    return seconds.empty() ? 0 : *std::max_element(seconds.begin(), seconds.end());
  }
  double median() const {
    if (seconds.empty()) return 0;
    auto v = seconds;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  }
};

/// Iteration times as the recorder received the swarm states (iteration 0, the start moves, left
/// out).
inline IterationTimes iteration_times(const std::string& recording, const std::string& run_id) {
  swarm::recording::Recording rec(recording, swarm::recording::Recording::Mode::kReadOnly);
  std::map<int, std::int64_t> first_seen;
  rec.for_each_message(
      run_id, {"rt/swarm/swarm_state"}, [&](const swarm::recording::MessageRow& r) {
        const int it = nlohmann::json::parse(r.payload_json)["iteration"].get<int>();
        if (!first_seen.count(it)) first_seen[it] = r.receive_stamp_ns;
      });
  IterationTimes t;
  for (auto it = first_seen.begin(); it != first_seen.end(); ++it) {
    const auto next = std::next(it);
    if (next == first_seen.end() || it->first < 1) continue;
    t.seconds.push_back(static_cast<double>(next->second - it->second) * 1e-9);
  }
  return t;
}

}  // namespace swarm::test
