#pragma once
// Captures of a test host's traffic (tcpdump inside its namespace) and what a participant without
// a certificate sees of a run (swarm-monitor with a plain transport profile): the views from
// outside that the secured-run tests compare with the unsecured control.
#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "lab/lab_support.hpp"

namespace swarm::test {

inline bool contains_bytes(const std::string& file, const std::string& needle) {
  return read_file(file).find(needle) != std::string::npos;
}

/// Starts tcpdump on every interface of a host namespace and waits until it listens.
inline std::unique_ptr<ChildProcess> start_capture(const TempDir& dir, const LabNetwork& net,
                                                   const std::string& name) {
  auto argv = net.in_host(0);
  for (const auto& a : {std::string("/usr/bin/tcpdump"), std::string("-i"), std::string("any"),
                        std::string("-U"), std::string("-w"), dir.file(name + ".pcap")}) {
    argv.push_back(a);
  }
  auto p = std::make_unique<ChildProcess>(argv, std::vector<std::string>{}, dir.file(name));
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (p->err().find("listening on") == std::string::npos &&
         std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return p;
}

/// Stops tcpdump and returns the capture file. tcpdump drops what it has not written yet when
/// stopped, so first a marker datagram is sent inside the host until it is in the file: every
/// packet before it has been written too.
inline std::string stop_capture(const TempDir& dir, const LabNetwork& net, ChildProcess& p,
                                const std::string& name) {
  const std::string marker = "capture-end-" + std::to_string(getpid());
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!contains_bytes(dir.file(name + ".pcap"), marker) &&
         std::chrono::steady_clock::now() < end) {
    std::system(("ip netns exec " + net.ns(0) + " bash -c 'echo " + marker +
                 " > /dev/udp/127.0.0.1/9' 2>/dev/null")
                    .c_str());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(contains_bytes(dir.file(name + ".pcap"), marker)) << "the capture never caught up";
  p.signal(SIGINT);
  p.wait(std::chrono::seconds(10));
  return dir.file(name + ".pcap");
}

inline bool wait_for_text(const ChildProcess& p, const std::string& text,
                          std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if ((p.out() + p.err()).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace swarm::test
