#pragma once
// Simulated lab hosts for tests: network namespaces of the test's own, one per host, each with a
// veth to a bridge in a "switch" namespace (so multicast works as on one subnet), addresses
// 10.77.0.<i+1>/24 that exist only inside these namespaces. Names carry the test's pid, so parallel
// runs never collide. The destructor kills whatever still runs in them and deletes them (and with
// them their veths), also when an assertion failed.
// Packet loss: tc netem is not in this kernel, so loss comes from nftables in the switch: a
// bridge-family forward rule drops a random share of the UDP frames between hosts (silently, as
// a lossy link does; traffic inside one host is untouched).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace swarm::test {

inline std::string ip_program() {
  for (const char* p : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
    if (::access(p, X_OK) == 0) return p;
  }
  throw std::runtime_error("ip (iproute2) not found");
}

/// Runs a shell command; throws with the command and its output when it fails.
inline void run_or_throw(const std::string& command) {
  const std::string full = command + " 2>&1";
  FILE* pipe = ::popen(full.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string output;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  if (::pclose(pipe) != 0) throw std::runtime_error("failed: " + command + ": " + output);
}

class LabNetwork {
 public:
  /// `block_multicast`: the switch drops every IPv4 multicast frame (a network without multicast,
  /// where only a Discovery Server can introduce the hosts to each other).
  explicit LabNetwork(int hosts, bool block_multicast = false)
      : prefix_("swl" + std::to_string(getpid())) {
    try {
      make(hosts, block_multicast);
    } catch (...) {
      remove();
      throw;
    }
  }
  ~LabNetwork() { remove(); }
  LabNetwork(const LabNetwork&) = delete;
  LabNetwork& operator=(const LabNetwork&) = delete;

  int hosts() const { return static_cast<int>(hosts_.size()); }
  const std::string& ns(int i) const { return hosts_.at(i); }
  std::string address(int i) const { return "10.77.0." + std::to_string(i + 1); }
  /// argv prefix that runs a program inside host i.
  std::vector<std::string> in_host(int i) const { return {ip_program(), "netns", "exec", ns(i)}; }

  /// Drops `percent` % of the UDP frames crossing the switch (0 removes the rule).
  void set_loss(int percent) {
    std::system(("ip netns exec " + switch_ + " nft delete table bridge swarmloss >/dev/null 2>&1")
                    .c_str());
    if (percent <= 0) return;
    run_or_throw("ip netns exec " + switch_ + " nft add table bridge swarmloss");
    run_or_throw(
        "ip netns exec " + switch_ +
        " nft add chain bridge swarmloss lossy '{ type filter hook forward priority 0; }'");
    run_or_throw(
        "ip netns exec " + switch_ +
        " nft add rule bridge swarmloss lossy meta l4proto udp numgen random mod 100 '<' " +
        std::to_string(percent) + " counter drop");
  }
  /// Frames dropped so far by the loss rule (proves the loss happened).
  long dropped_frames() const { return counted("swarmloss"); }
  /// Multicast frames the switch dropped (with block_multicast).
  long blocked_multicast_frames() const { return counted("swarmnomc"); }

 private:
  long counted(const std::string& table) const {
    FILE* pipe = ::popen(
        ("ip netns exec " + switch_ + " nft list table bridge " + table + " 2>/dev/null").c_str(),
        "r");
    if (!pipe) return -1;
    std::string text;
    char buffer[256];
    while (std::fgets(buffer, sizeof buffer, pipe)) text += buffer;
    ::pclose(pipe);
    const auto at = text.find("packets ");
    return at == std::string::npos ? -1 : std::stol(text.substr(at + 8));
  }
  void make(int hosts, bool block_multicast) {
    switch_ = prefix_ + "s";
    run_or_throw("ip netns add " + switch_);
    created_.push_back(switch_);
    run_or_throw("ip -n " + switch_ + " link add br0 type bridge mcast_snooping 0");
    run_or_throw("ip -n " + switch_ + " link set br0 up");
    if (block_multicast) {
      run_or_throw("ip netns exec " + switch_ + " nft add table bridge swarmnomc");
      run_or_throw(
          "ip netns exec " + switch_ +
          " nft add chain bridge swarmnomc block '{ type filter hook forward priority 0; }'");
      run_or_throw("ip netns exec " + switch_ +
                   " nft add rule bridge swarmnomc block ip daddr 224.0.0.0/4 counter drop");
    }
    for (int i = 0; i < hosts; ++i) {
      const std::string h = prefix_ + "h" + std::to_string(i);
      run_or_throw("ip netns add " + h);
      created_.push_back(h);
      hosts_.push_back(h);
      // The veth is made inside the switch with its peer inside the host: it never exists in the
      // machine's own namespace, so nothing here can reach the machine's real interfaces.
      const std::string port = "p" + std::to_string(i);
      run_or_throw("ip -n " + switch_ + " link add " + port + " type veth peer name eth0 netns " +
                   h);
      run_or_throw("ip -n " + switch_ + " link set " + port + " master br0 up");
      run_or_throw("ip -n " + h + " link set lo up");
      run_or_throw("ip -n " + h + " addr add " + address(i) + "/24 dev eth0");
      run_or_throw("ip -n " + h + " link set eth0 up");
    }
  }
  void remove() {
    for (const auto& n : created_) {
      // Only this test's processes live in its namespaces.
      std::system(("for p in $(ip netns pids " + n + " 2>/dev/null); do kill -9 $p; done").c_str());
      std::system(("ip netns del " + n + " >/dev/null 2>&1").c_str());
    }
    created_.clear();
  }

  std::string prefix_, switch_;
  std::vector<std::string> hosts_, created_;
};

}  // namespace swarm::test
