// What the emulated end-to-end tests share: the emulated launch file with a test's own device
// paths and UDP port, and waiting for a line in a child process's log.
#pragma once

#include <chrono>
#include <string>
#include <thread>

#include "system/system_support.hpp"

namespace swarm::test {

/// emulated.json with device paths in `dir` and a UDP port of this test's own.
inline nlohmann::json emulated_launch(const TempDir& dir, int vicon_port) {
  auto launch = nlohmann::json::parse(
      read_file(std::string(SWARM_SOURCE_DIR) + "/deploy/launch/emulated.json"), nullptr, true,
      /*ignore_comments=*/true);
  service(launch, "localization")["config"]["vicon"]["port"] = vicon_port;
  auto& gw = service(launch, "gateway")["config"]["xbee"];
  gw["serial"]["device"] = dir.file("dev/robots.tty");
  auto& rs = service(launch, "rssi")["config"]["xbee"];
  rs["serial"]["device"] = dir.file("dev/rssi1.tty");
  rs["robots"][0]["device"] = dir.file("dev/rssi2.tty");
  rs["robots"][1]["device"] = dir.file("dev/rssi3.tty");
  launch["output_dir"] = dir.file("out");
  return launch;
}

inline bool wait_for_text(const ChildProcess& p, const std::string& text,
                          std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (p.err().find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace swarm::test
