#include "swarm/launch/launch_file.hpp"

#include <algorithm>
#include <set>

#include "comma_list.hpp"
#include "swarm/core/config.hpp"
#include "swarm/core/error.hpp"
#include "swarm/gateway/config.hpp"
#include "swarm/optimizer/config.hpp"
#include "swarm/planner/config.hpp"
#include "swarm/planning/scenario.hpp"
#include "swarm/rssi/config.hpp"
#include "swarm/sensor/sensor_config.hpp"

namespace swarm::launch {

const std::vector<std::pair<std::string, std::vector<std::string>>>& known_roles() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> roles{
      {"recorder", {}},          {"localization", {"sim", "vicon"}},
      {"rssi", {"sim", "xbee"}}, {"optimizer", {}},
      {"planner", {}},           {"gateway", {"sim", "xbee"}},
  };
  return roles;
}

const ServiceEntry* LaunchFile::find(const std::string& role) const {
  for (const auto& s : services) {
    if (s.role == role) return &s;
  }
  return nullptr;
}

namespace {

/// The optimizer's and the planner's configurations, as the launcher will write them, read by
/// their own parsers: a bad search parameter (a barrier margin that is not positive, PSO
/// parameters the swarm cannot use, planning options) is refused before anything starts, naming
/// the launch file's field. The other services check their devices when they start.
/// Service i's configuration as the launcher will write it, as a node whose errors name the
/// launch file's field ("services[2].config.pso.w").
ConfigNode preflight_config(const LaunchFile& launch, std::size_t i, const std::string& source) {
  nlohmann::json doc = {{"services", nlohmann::json::array()}};
  for (std::size_t k = 0; k < i; ++k) doc["services"].push_back(nlohmann::json::object());
  doc["services"].push_back(
      {{"config", service_config(launch, launch.services[i], "preflight", 0)}});
  return ConfigNode::from_json(doc, source).child("services").at(i).child("config");
}

void check_search_services(const LaunchFile& launch, const std::string& source) {
  for (std::size_t i = 0; i < launch.services.size(); ++i) {
    const ServiceEntry& s = launch.services[i];
    if (s.role != "optimizer" && s.role != "planner") continue;
    const ConfigNode config = preflight_config(launch, i, source);
    if (s.role == "optimizer") {
      (void)swarm::optimizer::parse_config(config);
    } else {
      (void)swarm::planner::parse_config(config);
    }
  }
}

/// The gateway's top driving speed (mm/s), read by its own parser, for the optimizer to time the
/// plan's moves with (OptimizerConfig::robot_speed_mm_s): of the sim robots, or of the real ones
/// and any simulated ones beside them, whichever is slower. 0 (untimed) without a gateway, or when
/// its configuration does not parse here; the gateway itself then says why when it starts.
double read_gateway_speed_mm_s(const LaunchFile& launch) {
  const ServiceEntry* gateway = launch.find("gateway");
  if (!gateway) return 0.0;
  try {
    const auto c = swarm::gateway::parse_config(
        ConfigNode::from_json(service_config(launch, *gateway, "speed", 0), launch.path.string()));
    const double sim = c.sim.limits.max_speed_mm_s;
    return c.backend == "sim" ? sim : std::min(sim, c.xbee.limits.max_speed_mm_s);
  } catch (const std::exception&) {
    return 0.0;
  }
}

/// --noise: the rssi service's sensor.noise_db. Its older top-level keys move into the sensor
/// object first (the service takes one or the other).
void apply_noise(LaunchFile& launch, const std::string& noise) {
  swarm::sensor::SensorConfig checked;
  swarm::sensor::apply_noise_override(checked, noise);  // "--noise: must be ..." on a bad value
  auto it = std::find_if(launch.services.begin(), launch.services.end(),
                         [](const ServiceEntry& s) { return s.role == "rssi"; });
  if (it == launch.services.end()) {
    throw_input_error("command line", "--noise", "the launch file has no rssi service", noise);
  }
  nlohmann::json& c = it->config;
  nlohmann::json sensor = c.contains("sensor") ? c["sensor"] : nlohmann::json::object();
  for (const auto& [alias, key] : {std::pair<const char*, const char*>{"noise_db", "noise_db"},
                                   {"samples", "readings"},
                                   {"quantize_dbm", "quantize_dbm"}}) {
    if (!c.contains(alias)) continue;
    if (!sensor.contains(key)) sensor[key] = c[alias];
    c.erase(alias);
  }
  sensor["noise_db"] =
      checked.noise_auto ? nlohmann::json("auto") : nlohmann::json(checked.noise_db);
  c["sensor"] = sensor;
}

/// Whether the rssi service senses the world's field in simulation, and its time per stop; its
/// configuration is refused here (naming the launch file's field) before anything starts, like
/// the search services' ("auto" noise on a field that is no survey, say).
void read_sensing(LaunchFile& launch, const std::string& source) {
  for (std::size_t i = 0; i < launch.services.size(); ++i) {
    const ServiceEntry& s = launch.services[i];
    if (s.role != "rssi") continue;
    const auto config = swarm::rssi::parse_config(preflight_config(launch, i, source));
    launch.sim_sensing = config.backend == "sim";
    launch.stop_seconds = config.sensor_model->stop_seconds();
  }
}

}  // namespace

LaunchFile load_launch_file(const std::filesystem::path& file, const LaunchOverrides& overrides) {
  const ConfigNode root = ConfigNode::load_file(file);
  root.reject_unknown_keys({"name", "world", "output_dir", "timeout_s", "services", "description"});
  const auto base_dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  LaunchFile launch;
  launch.path = file;
  launch.raw = root.json();
  launch.name = root.string("name", std::string("run"));
  launch.output_dir = root.string("output_dir", std::string("out"));
  launch.timeout_s = root.number("timeout_s", 600.0, 1.0, 86400.0);

  nlohmann::json world = root.has("world") ? root.child("world").json() : nlohmann::json::object();
  if (overrides.survey) {
    // A measured survey replaces the field; the arena becomes the survey's bounds and the robots
    // line up along its lower edge (the world's arena, start area and listed starts would belong
    // to the other field); a grid stays a grid, in the survey's arena.
    world["field"] = {{"type", "survey"},
                      {"file", std::filesystem::absolute(*overrides.survey).string()}};
    world.erase("arena");
    if (world.contains("robots") && world["robots"].is_object()) {
      world["robots"].erase("start_area");
      if (world["robots"].contains("start") && world["robots"]["start"].is_array()) {
        const auto n = world["robots"]["start"].size();
        world["robots"].erase("start");
        world["robots"]["count"] = n;
      }
    }
  }
  if (overrides.map) {
    // The run's floor: the map replaces the world's map, and polygons the world names stay.
    const std::string map = std::filesystem::absolute(*overrides.map).string();
    nlohmann::json polygons = world.contains("obstacles") ? world["obstacles"] : nlohmann::json();
    if (polygons.is_object() && polygons.contains("map")) {
      polygons = polygons.value("polygons", nlohmann::json());
    } else if (polygons.is_string() &&
               swarm::planning::names_floor_map(polygons.get<std::string>())) {
      polygons = nullptr;
    }
    world["obstacles"] = polygons.is_null() ? nlohmann::json(map)
                                            : nlohmann::json{{"map", map}, {"polygons", polygons}};
  }
  if (overrides.seed) world["seed"] = *overrides.seed;
  // Wrapped so that errors name the path as it stands in the file ("world.robots.count").
  const ConfigNode world_node =
      ConfigNode::from_json(nlohmann::json{{"world", world}}, file.string()).child("world");
  launch.world = swarm::world::parse_world(world_node, base_dir);
  launch.world_json = swarm::world::world_to_json(launch.world);

  std::set<std::string> roles_seen;
  for (const auto& s : root.elements("services")) {
    s.reject_unknown_keys({"role", "backend", "restart", "max_restarts", "config"});
    ServiceEntry e;
    std::vector<std::string> role_names;
    for (const auto& [role, backends] : known_roles()) role_names.push_back(role);
    e.role = s.string("role", std::nullopt);
    const auto known = std::find_if(known_roles().begin(), known_roles().end(),
                                    [&](const auto& r) { return r.first == e.role; });
    if (known == known_roles().end())
      s.fail("role", "unknown service (known: " + detail::comma_list(role_names) + ")");
    if (!roles_seen.insert(e.role).second) s.fail("role", "this role is claimed by two services");
    if (known->second.empty()) {
      if (s.has("backend")) s.fail("backend", "this service has no backends");
    } else {
      e.backend = s.string("backend", known->second.front());
      if (std::find(known->second.begin(), known->second.end(), e.backend) == known->second.end()) {
        s.fail("backend", "unknown backend for " + e.role +
                              " (known: " + detail::comma_list(known->second) + ")");
      }
    }
    e.restart = s.boolean("restart", false);
    e.max_restarts = static_cast<int>(s.integer("max_restarts", 3, 0, 100));
    e.config = s.has("config") ? s.child("config").json() : nlohmann::json::object();
    if (!e.config.is_object()) s.fail("config", "must be an object");
    for (const char* reserved : {"world", "run_id", "domain", "backend"}) {
      if (e.config.contains(reserved)) {
        s.fail("config", std::string("must not set \"") + reserved + "\" (the launcher sets it)");
      }
    }
    launch.services.push_back(std::move(e));
  }
  if (launch.services.empty()) root.fail("services", "must list at least one service");
  if (!overrides.noise.empty()) apply_noise(launch, overrides.noise);
  launch.gateway_speed_mm_s = read_gateway_speed_mm_s(launch);
  check_search_services(launch, file.string());
  read_sensing(launch, file.string());
  return launch;
}

nlohmann::json service_config(const LaunchFile& launch, const ServiceEntry& service,
                              const std::string& run_id, int domain) {
  nlohmann::json c = service.config;
  c["world"] = launch.world_json;
  c["run_id"] = run_id;
  c["domain"] = domain;
  if (!service.backend.empty()) c["backend"] = service.backend;
  // Transient-local state lives in its writer: after a kill -9 the optimizer's swarm state is gone
  // from the bus, so a restarted optimizer resumes from the state file it keeps in the run folder
  // (relative to its configuration file, which the launcher writes into <run>/config/).
  if (service.role == "optimizer" && !c.contains("state_file"))
    c["state_file"] = "../optimizer-state.json";
  if (service.role == "optimizer" && !c.contains("robot_speed_mm_s"))
    c["robot_speed_mm_s"] = launch.gateway_speed_mm_s;
  return c;
}

}  // namespace swarm::launch
