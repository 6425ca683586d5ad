#pragma once
// Launch files: which services a run starts, with which backends and configurations, in one world.
//   {
//     "name": "sim",                        names the run ids and the output folder
//     "world": { ... },                     swarm/world/world.hpp; written into every service's
//     config "output_dir": "out",                  relative to the current directory "timeout_s":
//     600,                     wall-clock cap on the whole run "services": [
//       {"role": "recorder"},
//       {"role": "localization", "backend": "sim", "config": {...}},
//       {"role": "gateway", "backend": "sim", "restart": true, "config": {...}},
//       ...
//     ]
//   }
// Roles: recorder, localization, rssi, optimizer, planner, gateway. One service per role.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "swarm/world/world.hpp"

namespace swarm::launch {

struct ServiceEntry {
  std::string role;      ///< "gateway"
  std::string backend;   ///< "sim", "" for roles without backends
  bool restart = false;  ///< restart when it dies (else the run is stopped)
  int max_restarts = 3;
  nlohmann::json config;  ///< the service's own configuration (without world/run_id/backend)
  std::string program() const { return "swarm-" + role; }
};

struct LaunchFile {
  std::filesystem::path path;
  std::string name = "run";
  swarm::world::World world;
  nlohmann::json world_json;  ///< world_to_json(world)
  std::filesystem::path output_dir = "out";
  double timeout_s = 600;
  std::vector<ServiceEntry> services;
  nlohmann::json raw;  ///< the file as read, for the recording's provenance
  /// The gateway's top speed, read by its own parser once with the whole file: the optimizer
  /// times the plan's moves with it, also on a lab host whose part has no gateway. 0: untimed.
  double gateway_speed_mm_s = 0.0;
  /// The rssi service reads the world's field through the sim sensor: the field is the truth the
  /// run is judged by (field_at_estimate_dbm and estimate_error_mm in the result).
  bool sim_sensing = false;
  /// Simulated seconds one stop's readings take (the rssi service's sensor), for sim_duration_s.
  double stop_seconds = 0.0;

  const ServiceEntry* find(const std::string& role) const;
};

struct LaunchOverrides {
  std::optional<std::filesystem::path> survey;  ///< search this survey instead of the world's field
  /// --map FILE.yaml: the world's floor map for this run (with the file's polygons, if any).
  std::optional<std::filesystem::path> map;
  std::optional<std::uint64_t> seed;
  /// --noise DB|auto: the rssi service's sensor.noise_db for this run ("": the file's).
  std::string noise;
};

/// The roles this build knows and the backends of each.
const std::vector<std::pair<std::string, std::vector<std::string>>>& known_roles();

/// Reads and checks a launch file; InputError naming file, field and value (unknown role or
/// backend, a role claimed twice, a bad world).
LaunchFile load_launch_file(const std::filesystem::path& file, const LaunchOverrides& overrides);

/// The configuration file content for one service of the run.
nlohmann::json service_config(const LaunchFile& launch, const ServiceEntry& service,
                              const std::string& run_id, int domain);

}  // namespace swarm::launch
