#include "swarm/rssi/config.hpp"

#include <filesystem>

#include "swarm/core/service_keys.hpp"

namespace swarm::rssi {

const std::vector<std::string>& known_backends() {
  static const std::vector<std::string> names{"sim", "xbee"};
  return names;
}

const std::string& XbeeRssiSettings::device_of(std::uint32_t id) const {
  const auto it = robot_devices.find(id);
  return it != robot_devices.end() ? it->second : serial.device;
}

namespace {

XbeeRssiSettings parse_xbee(const ConfigNode& node, const world::World& world) {
  node.reject_unknown_keys({"serial", "rssi", "robots", "simulated_robots"});
  XbeeRssiSettings x;
  x.serial = devices::parse_serial_config(node.child("serial"));
  if (node.has("rssi")) x.rssi = devices::parse_rssi_config(node.child("rssi"));
  if (node.has("robots")) {
    for (const auto& r : node.elements("robots")) {
      r.reject_unknown_keys({"id", "device"});
      const auto id = static_cast<std::uint32_t>(r.integer("id", std::nullopt, 1, UINT32_MAX));
      if (world.index_of(id) < 0) r.fail("id", "not a robot of the world");
      if (!x.robot_devices.emplace(id, r.string("device", std::nullopt)).second) {
        r.fail("id", "robot listed twice");
      }
    }
  }
  if (node.has("simulated_robots")) {
    const auto list = node.child("simulated_robots");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto& v = list.at(i).json();
      if (!v.is_number_integer() || world.index_of(v.get<std::uint32_t>()) < 0) {
        node.fail("simulated_robots",
                  "entry " + std::to_string(i) + " is not a robot id of the world");
      }
      if (x.robot_devices.count(v.get<std::uint32_t>())) {
        node.fail("simulated_robots", "robot " + std::to_string(v.get<std::uint32_t>()) +
                                          " also has a radio in robots");
      }
      x.simulated_robots.push_back(v.get<std::uint32_t>());
    }
  }
  return x;
}

}  // namespace

RssiServiceConfig default_config() {
  RssiServiceConfig c;
  c.world = world::default_world();
  c.sensor_model =
      std::make_shared<const sensor::SensorModel>(c.sensor, *c.world.field, "defaults");
  return c;
}

namespace {

/// The "sensor" object, or the service's older top-level keys for the same things (one or the
/// other: both would leave it unclear which one counts).
sensor::SensorConfig parse_sensor(const ConfigNode& root) {
  static constexpr std::string_view kAliases[] = {"noise_db", "samples", "quantize_dbm"};
  sensor::SensorConfig s;
  if (root.has("sensor")) {
    for (const auto alias : kAliases) {
      if (root.has(alias)) {
        root.fail(alias, "is an alias of a key of \"sensor\"; give the sensor object or the alias");
      }
    }
    return sensor::parse_sensor_config(root.child("sensor"));
  }
  sensor::parse_noise_value(root, "noise_db", s);
  s.readings = static_cast<int>(root.integer("samples", 1, 1, 1000));
  s.quantize_dbm = root.boolean("quantize_dbm", false);
  return s;
}

}  // namespace

RssiServiceConfig parse_config(const ConfigNode& root) {
  swarm::reject_unknown_service_keys(
      root, {"backend", "sensor", "noise_db", "samples", "quantize_dbm", "seed", "xbee"});
  RssiServiceConfig c;
  c.world = world::world_of(root, std::filesystem::path(root.source()).parent_path());
  c.backend = root.string("backend", std::string("sim"));
  bool known = false;
  for (const auto& b : known_backends()) known = known || b == c.backend;
  if (!known) root.fail("backend", "unknown backend (known: sim, xbee)");
  c.sensor = parse_sensor(root);
  c.sensor_model =
      std::make_shared<const sensor::SensorModel>(c.sensor, *c.world.field, root.source());
  c.seed = static_cast<std::uint64_t>(root.integer("seed", 0, 0, INT64_MAX));
  const auto service = swarm::parse_service_keys(root);
  c.domain = service.domain;
  c.run_id = service.run_id;
  if (c.backend == "xbee") {
    if (!root.has("xbee")) root.fail("xbee", "required with backend xbee (serial.device at least)");
    c.xbee = parse_xbee(root.child("xbee"), c.world);
  } else if (root.has("xbee")) {
    parse_xbee(root.child("xbee"), c.world);  // checked even when unused: a typo is still an error
  }
  return c;
}

}  // namespace swarm::rssi
