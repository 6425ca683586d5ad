#include "swarm/dashboard/config.hpp"

#include "swarm/core/config.hpp"
#include "swarm/core/error.hpp"
#include "swarm/dashboard/access.hpp"

namespace swarm::dashboard {

DashboardConfig parse_dashboard_config(const ConfigNode& root) {
  DashboardConfig c;
  root.reject_unknown_keys({"bind", "port", "allow_origins", "frame_rate_hz", "pose_rate_hz",
                            "client_queue", "foxglove_queue", "max_clients",
                            "max_client_message_bytes", "trail_points", "gbest_points",
                            "field_grid_cells", "stale_pose_s", "stale_health_s"});
  auto& s = c.server;
  s.bind = root.string("bind", s.bind);
  s.port = static_cast<std::uint16_t>(root.integer("port", s.port, 0, 65535));
  if (root.has("allow_origins")) {
    for (const auto& o : root.elements("allow_origins"))
      s.allowed_origins.push_back(o.json().get<std::string>());
  }
  s.queue_messages = static_cast<std::size_t>(root.integer("client_queue", 64, 2, 4096));
  s.sample_queue_messages =
      static_cast<std::size_t>(root.integer("foxglove_queue", 65536, 64, 1 << 20));
  s.max_clients = static_cast<std::size_t>(root.integer("max_clients", 32, 1, 1024));
  s.max_client_message_bytes =
      static_cast<std::size_t>(root.integer("max_client_message_bytes", 4096, 256, 1 << 20));
  c.frame_rate_hz = root.number("frame_rate_hz", 15.0, 10.0, 60.0);
  auto& m = c.model;
  m.pose_rate_hz = root.number("pose_rate_hz", 30.0, 1.0, 30.0);
  m.trail_points = static_cast<std::size_t>(root.integer("trail_points", 600, 10, 100000));
  m.gbest_points = static_cast<std::size_t>(root.integer("gbest_points", 1000, 10, 100000));
  m.stale_pose_s = root.number("stale_pose_s", 1.0, 0.05, 60.0);
  m.stale_health_s = root.number("stale_health_s", 2.0, 0.1, 60.0);
  c.field_grid_cells = static_cast<std::size_t>(root.integer("field_grid_cells", 96, 8, 400));
  return c;
}

DashboardConfig default_dashboard_config() {
  return parse_dashboard_config(ConfigNode::from_json(nlohmann::json::object(), "<defaults>"));
}

void apply_overrides(DashboardConfig& c, const DashboardOverrides& overrides) {
  auto& s = c.server;
  if (overrides.bind) s.bind = *overrides.bind;
  if (overrides.port) {
    if (*overrides.port < 0 || *overrides.port > 65535) {
      throw_input_error("--port", "", "must be in [0, 65535]", std::to_string(*overrides.port));
    }
    s.port = static_cast<std::uint16_t>(*overrides.port);
  }
  for (const auto& o : overrides.allow_origins) s.allowed_origins.push_back(o);
  if (overrides.token) {
    check_token(*overrides.token);
    s.token = *overrides.token;
  } else if (!is_loopback_bind(s.bind)) {
    // Reachable from the network: nobody watches without the URL this process prints.
    s.token = generate_token();
  }
}

}  // namespace swarm::dashboard
