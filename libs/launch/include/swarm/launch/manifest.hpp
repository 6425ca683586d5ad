#pragma once
// Lab manifests: which host of the lab runs which services of one launch file. Every host runs
// `swarm-launch --manifest M --host H --run-id ID` and starts its own part; the host with the
// optimizer starts it only once the services of every other host report healthy.
//   {
//     "name": "lab",
//     "launch": "../launch/sim.json",          the run (world, services, configs); relative to M
//     "dds_profiles": "../dds/lab-multicast.xml",  Fast DDS profiles for every process of the run
//     "discovery_server": {"host": "pc1", "port": 11811},   optional: that host's launcher runs
//                                              `fastdds discovery`; every participant is its client
//     "security": "../../out/security",         optional: a folder made by swarm-security; the
//                                              whole run is secured (each role its certificate)
//     "hosts": {
//       "pc1": {"address": "192.168.10.1", "services": ["recorder", "optimizer", "planner"]},
//       "pc2": {"address": "192.168.10.2", "services": ["localization", "gateway", "rssi"]}
//     }
//   }
// Every service of the launch file is on exactly one host.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "swarm/launch/launch_file.hpp"

namespace swarm::launch {

struct ManifestHost {
  std::string name;
  std::string address;                ///< IPv4 address of the host on the lab network
  std::vector<std::string> services;  ///< roles of the launch file
};

struct Manifest {
  std::filesystem::path path;
  std::string name = "lab";
  LaunchFile launch;
  std::filesystem::path dds_profiles;  ///< empty: the process default (loopback)
  std::optional<std::string> discovery_server_host;
  int discovery_server_port = 11811;
  std::filesystem::path security_dir;  ///< empty: not secured
  std::vector<ManifestHost> hosts;

  const ManifestHost* find_host(const std::string& name) const;
  /// "192.168.10.1:11811" of the discovery server, when there is one.
  std::string discovery_server_locator() const;
};

/// Reads and checks a manifest and its launch file; InputError naming the manifest, the field and
/// the value (a host or service that does not exist, a service on no host or on two).
Manifest load_manifest(const std::filesystem::path& file, const LaunchOverrides& overrides);

/// One host's part of the run.
struct HostPart {
  LaunchFile launch;                      ///< the launch file with only this host's services
  std::vector<std::string> remote_roles;  ///< the roles the other hosts run
  bool runs_discovery_server = false;
};

/// This host's part; InputError naming the manifest when `host` is not one of its hosts.
HostPart host_part(const Manifest& manifest, const std::string& host);

}  // namespace swarm::launch
