#pragma once
// swarm-dashboard's configuration (--config FILE, see dashboard.example.json), with the command
// line's --bind, --port and --allow-origin on top. Ranges are checked here, once.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarm/core/config.hpp"
#include "swarm/dashboard/run_model.hpp"
#include "swarm/dashboard/server.hpp"

namespace swarm::dashboard {

struct DashboardConfig {
  ServerOptions server;
  ModelLimits model;
  double frame_rate_hz = 15.0;              ///< frames to the pages per second
  std::size_t field_grid_cells = 96;        ///< heatmap cells on the longer side of the arena
  std::size_t max_pending_samples = 20000;  ///< bus samples waiting for the worker, then dropped
};

/// Command-line values that override the file's.
struct DashboardOverrides {
  std::optional<std::string> bind;
  std::optional<int> port;
  std::vector<std::string> allow_origins;
  std::optional<std::string> token;
};

/// The file's settings; InputError naming file, field and value on a bad one.
DashboardConfig parse_dashboard_config(const swarm::ConfigNode& root);
DashboardConfig default_dashboard_config();
/// The command line's values over the file's. A bind beyond loopback without --token gets a
/// generated token (printed in the dashboard's URL), so this is applied with or without overrides.
void apply_overrides(DashboardConfig& config, const DashboardOverrides& overrides);

}  // namespace swarm::dashboard
