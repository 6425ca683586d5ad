#include "swarm/gateway/config.hpp"

#include <cmath>
#include <filesystem>

#include "swarm/core/service_keys.hpp"
#include "swarm/gateway/backend.hpp"

namespace swarm::gateway {
namespace {

std::int64_t ms_to_ns(double ms) { return static_cast<std::int64_t>(std::llround(ms * 1e6)); }

ClockTiming parse_timing(const swarm::ConfigNode& node) {
  node.reject_unknown_keys(
      {"substep_ms", "tick_ms", "afap_moving_ms", "idle_quantum_ms", "idle_wall_ms"});
  ClockTiming t;
  t.substep_ns = ms_to_ns(node.number("substep_ms", 10.0, 0.1, 100.0));
  t.tick_wall_ns = ms_to_ns(node.number("tick_ms", 5.0, 0.5, 100.0));
  t.afap_moving_ns = ms_to_ns(node.number("afap_moving_ms", 50.0, 1.0, 1000.0));
  t.idle_quantum_ns = ms_to_ns(node.number("idle_quantum_ms", 100.0, 1.0, 10000.0));
  t.idle_wall_ns = ms_to_ns(node.number("idle_wall_ms", 2.0, 0.1, 1000.0));
  return t;
}

SimBackendConfig parse_sim(const swarm::ConfigNode& node, const swarm::world::World& world) {
  node.reject_unknown_keys({"max_speed_mm_s", "max_turn_rate_rad_s", "arrival_tolerance_mm",
                            "ideal", "instant", "faults"});
  SimBackendConfig sim;
  sim.limits.max_speed_mm_s = node.number("max_speed_mm_s", 200.0, 1.0, 5000.0);
  sim.limits.max_turn_rate_rad_s = node.number("max_turn_rate_rad_s", 3.0, 0.01, 100.0);
  sim.limits.arrival_tolerance_mm = node.number("arrival_tolerance_mm", 5.0, 0.0, 500.0);
  sim.limits.ideal = node.boolean("ideal", false);
  sim.limits.instant = node.boolean("instant", false);
  if (node.has("faults")) {
    for (const auto& f : node.elements("faults")) {
      f.reject_unknown_keys({"robot", "die_at_iteration"});
      InjectedFault fault;
      fault.robot_id = static_cast<std::uint32_t>(f.integer("robot", std::nullopt, 0, UINT32_MAX));
      if (world.index_of(fault.robot_id) < 0) f.fail("robot", "not a robot of the world");
      fault.die_at_iteration =
          static_cast<std::uint32_t>(f.integer("die_at_iteration", std::nullopt, 0, UINT32_MAX));
      sim.faults.push_back(fault);
    }
  }
  return sim;
}

XbeeBackendConfig parse_xbee(const swarm::ConfigNode& node, const swarm::world::World& world) {
  node.reject_unknown_keys(
      {"serial", "link", "controller", "control_rate_hz", "heartbeat_period_s", "pose_timeout_s"});
  XbeeBackendConfig x;
  x.serial = devices::parse_serial_config(node.child("serial"));
  const auto link = node.child("link");
  x.link = devices::parse_robot_link_config(link);
  if (x.link.robots.empty()) link.fail("robots", "lists no robot");
  for (std::size_t i = 0; i < x.link.robots.size(); ++i) {
    if (world.index_of(static_cast<std::uint32_t>(x.link.robots[i].robot_id)) < 0) {
      link.child("robots").at(i).fail("id", "not a robot of the world");
    }
  }
  x.limits.goal_tolerance_mm = 10.0;
  if (node.has("controller")) {
    const auto c = node.child("controller");
    c.reject_unknown_keys({"max_speed_mm_s", "max_turn_rate_rad_s", "max_wheel_mm_s",
                           "track_width_mm", "heading_gain_per_s", "slow_radius_mm",
                           "turn_in_place_rad", "waypoint_tolerance_mm", "goal_tolerance_mm"});
    auto& l = x.limits;
    l.max_speed_mm_s = c.number("max_speed_mm_s", l.max_speed_mm_s, 1.0, 1000.0);
    l.max_turn_rate_rad_s = c.number("max_turn_rate_rad_s", l.max_turn_rate_rad_s, 0.01, 20.0);
    l.max_wheel_mm_s = c.number("max_wheel_mm_s", l.max_wheel_mm_s, 1.0, 1000.0);
    l.track_width_mm = c.number("track_width_mm", l.track_width_mm, 10.0, 1000.0);
    l.heading_gain_per_s = c.number("heading_gain_per_s", l.heading_gain_per_s, 0.01, 100.0);
    l.slow_radius_mm = c.number("slow_radius_mm", l.slow_radius_mm, 0.0, 5000.0);
    l.turn_in_place_rad = c.number("turn_in_place_rad", l.turn_in_place_rad, 0.0, 3.2);
    l.waypoint_tolerance_mm =
        c.number("waypoint_tolerance_mm", l.waypoint_tolerance_mm, 1.0, 1000.0);
    l.goal_tolerance_mm = c.number("goal_tolerance_mm", l.goal_tolerance_mm, 1.0, 500.0);
  }
  x.control_rate_hz = node.number("control_rate_hz", x.control_rate_hz, 0.5, 50.0);
  x.heartbeat_period_s = node.number("heartbeat_period_s", x.heartbeat_period_s, 0.02, 10.0);
  x.pose_timeout_s = node.number("pose_timeout_s", x.pose_timeout_s, 0.01, 10.0);
  if (x.heartbeat_period_s * 1000.0 >= x.link.deadman_ms) {
    node.fail("heartbeat_period_s",
              "must be shorter than link.deadman_ms, or resting robots trip their deadman");
  }
  return x;
}

}  // namespace

GatewayConfig default_config() {
  GatewayConfig c;
  c.world = swarm::world::default_world();
  return c;
}

GatewayConfig parse_config(const swarm::ConfigNode& root) {
  swarm::reject_unknown_service_keys(
      root, {"backend", "stale_pose_ms", "require_poses", "ground_truth_rate_hz", "status_rate_hz",
             "clock_master", "sim", "xbee", "sim_pose_rate_hz", "walk_reading_timeout_s"});
  GatewayConfig c;
  const auto base = std::filesystem::path(root.source()).parent_path();
  c.world = swarm::world::world_of(root, base);
  c.backend = root.string("backend", std::string("sim"));
  bool known = false;
  for (const auto& b : known_backends()) known = known || b == c.backend;
  if (!known) root.fail("backend", "unknown backend (known: sim, xbee)");
  const auto service = swarm::parse_service_keys(root);
  c.domain = service.domain;
  c.run_id = service.run_id;
  c.stale_pose_ms = root.number("stale_pose_ms", 300.0, 10.0, 60000.0);
  c.require_poses = root.boolean("require_poses", true);
  c.ground_truth_rate_hz = root.number("ground_truth_rate_hz", 100.0, 0.1, 1000.0);
  c.status_rate_hz = root.number("status_rate_hz", 5.0, 0.1, 100.0);
  if (root.has("clock_master")) c.timing = parse_timing(root.child("clock_master"));
  if (root.has("sim")) c.sim = parse_sim(root.child("sim"), c.world);
  c.sim_pose_rate_hz = root.number("sim_pose_rate_hz", 50.0, 1.0, 1000.0);
  c.walk_reading_timeout_s = root.number("walk_reading_timeout_s", 10.0, 0.1, 600.0);
  if (c.backend == "xbee") {
    if (!root.has("xbee"))
      root.fail("xbee", "required with backend xbee (serial and link.robots at least)");
    c.xbee = parse_xbee(root.child("xbee"), c.world);
    if (c.world.clock.mode != swarm::world::ClockMode::kWall) {
      root.fail("world.clock.mode",
                "must be \"wall\" with backend xbee: real robots run in real time");
    }
  } else if (root.has("xbee")) {
    parse_xbee(root.child("xbee"), c.world);  // checked even when unused: a typo is still an error
  }
  return c;
}

}  // namespace swarm::gateway
