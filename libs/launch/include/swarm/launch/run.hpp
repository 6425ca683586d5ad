#pragma once
// One run of a launch file: start the services in order, watch their health and the swarm state,
// stop them all when the search ends (or when one dies and may not be restarted), then report.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "swarm/field/field.hpp"
#include "swarm/launch/launch_file.hpp"
#include "swarm/launch/supervisor.hpp"

namespace swarm::launch {

struct RunOptions {
  int domain = 0;
  std::string log_level = "info";
  double startup_timeout_s = 15.0;
  // One host's part of a lab manifest (swarm/launch/manifest.hpp); defaults: the whole run here.
  std::string run_id;  ///< empty: generated (every host of a manifest passes one)
  std::vector<std::string> remote_roles;  ///< run by other hosts; the optimizer waits for them
  double remote_timeout_s = 300.0;        ///< how long to wait for the other hosts' services
  int launchers = 1;  ///< swarm-launch processes of the run (a manifest's hosts)
  std::string host;   ///< this host's name in the manifest (the name of its launcher's lease)
  std::vector<ChildSpec> helpers;  ///< started first, stopped last (fastdds discovery)
  /// DDS profiles file per role ("launch" for the launcher's own participant); empty: the default.
  std::map<std::string, std::filesystem::path> dds_profiles;
  /// A secured run: every participant of it (the launcher's and every program it starts, through
  /// $SWARM_SECURE) must come up with DDS Security or its program exits 2 (participant.hpp).
  bool secured = false;
  /// Start swarm-dashboard on this port (127.0.0.1) before the services, stop it after them.
  std::optional<int> dashboard_port;
};

struct RunResult {
  std::string run_id;
  bool completed = false;  ///< the optimizer reported a termination
  /// The optimizer's "stalled", "max_iterations", "no_robots" or "aborted"; or the launcher's
  /// "aborted: <why>" when the run never got that far.
  std::string termination;
  std::string termination_detail;
  // The search's figures, from the optimizer's last swarm state. A run that never produced one
  // (aborted at start-up, say) has none: null in the JSON with no_result_reason, never zeros that
  // read like results.
  std::optional<double> gbest_dbm;
  std::optional<Eigen::Vector2d> source_estimate_mm;
  std::optional<int> iterations;
  std::string no_result_reason;  ///< why the figures above are absent ("" when present)
  double distance_mm = 0.0;      ///< all robots, as reported by the gateway
  double wall_s = 0.0;
  double field_max_dbm = 0.0;  ///< the field's strongest reading (the score reference)
  /// On a floor map: the strongest spot a robot can reach (world::strongest_spot_of), which the
  /// estimate is judged against; the field's maximum may lie closer to a wall than a robot goes.
  std::optional<field::StrongestSpot> strongest_reachable;
  // Judged by the truth, when the world knows its field (the rssi service senses it in
  // simulation): the noise-free field at the estimate and the estimate's distance from the
  // field's strongest spot (the strongest reachable one on a floor map); the raw readings taken;
  // the search's simulated duration.
  std::optional<double> field_at_estimate_dbm, estimate_error_mm, sim_duration_s;
  std::optional<long> readings;
  std::vector<std::uint32_t> lost_robots;
  std::filesystem::path run_dir, recording, trajectories_svg, gbest_svg;

  nlohmann::json to_json() const;
  /// The lines swarm-launch prints at the end of a run.
  std::string summary() const;
};

RunResult run_launch(const LaunchFile& launch, const RunOptions& options);

}  // namespace swarm::launch
