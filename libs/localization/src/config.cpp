#include "swarm/localization/config.hpp"

#include <boost/asio/ip/address.hpp>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include "swarm/core/error.hpp"
#include "swarm/core/service_keys.hpp"
#include "swarm/world/world.hpp"

namespace swarm::localization {

const std::vector<std::string>& known_backends() {
  static const std::vector<std::string> names{"sim", "vicon"};
  return names;
}

namespace {

std::vector<RobotStart> robots_in_a_row(int count, const Arena& arena) {
  std::vector<RobotStart> robots;
  const double step = (arena.max_x_mm - arena.min_x_mm) / (count + 1);
  for (int i = 0; i < count; ++i) {
    robots.push_back({static_cast<std::uint32_t>(i + 1), arena.min_x_mm + step * (i + 1),
                      arena.min_y_mm + 0.1 * (arena.max_y_mm - arena.min_y_mm), M_PI / 2});
  }
  return robots;
}

Arena parse_arena(const swarm::ConfigNode& node) {
  node.reject_unknown_keys({"min_x_mm", "min_y_mm", "max_x_mm", "max_y_mm"});
  Arena a;
  a.min_x_mm = node.number("min_x_mm", 0.0, -1e6, 1e6);
  a.min_y_mm = node.number("min_y_mm", 0.0, -1e6, 1e6);
  a.max_x_mm = node.number("max_x_mm", 5000.0, -1e6, 1e6);
  a.max_y_mm = node.number("max_y_mm", 5000.0, -1e6, 1e6);
  if (a.max_x_mm <= a.min_x_mm) node.fail("max_x_mm", "must be greater than min_x_mm");
  if (a.max_y_mm <= a.min_y_mm) node.fail("max_y_mm", "must be greater than min_y_mm");
  return a;
}

SimBackendConfig parse_sim(const swarm::ConfigNode& node, const Arena* world_arena) {
  node.reject_unknown_keys({"robots", "robot_count", "arena", "noise_mm", "heading_noise_rad",
                            "dropout_probability", "seed", "follow_ground_truth"});
  SimBackendConfig sim;
  if (world_arena) sim.arena = *world_arena;
  if (node.has("arena")) sim.arena = parse_arena(node.child("arena"));
  sim.noise_mm = node.number("noise_mm", 0.0, 0.0, 1000.0);
  sim.heading_noise_rad = node.number("heading_noise_rad", 0.0, 0.0, M_PI);
  sim.dropout_probability = node.number("dropout_probability", 0.0, 0.0, 1.0);
  sim.seed = static_cast<std::uint64_t>(node.integer("seed", 1, 0, INT64_MAX));
  sim.follow_ground_truth = node.boolean("follow_ground_truth", true);
  if (node.has("robots") && node.has("robot_count")) {
    node.fail("robot_count", "give either robots or robot_count, not both");
  }
  if (node.has("robots")) {
    std::set<std::uint32_t> ids;
    for (const auto& r : node.elements("robots")) {
      r.reject_unknown_keys({"id", "x_mm", "y_mm", "heading_rad"});
      RobotStart s;
      s.id = static_cast<std::uint32_t>(r.integer("id", std::nullopt, 1, 65535));
      s.x_mm = r.number("x_mm", std::nullopt, sim.arena.min_x_mm, sim.arena.max_x_mm);
      s.y_mm = r.number("y_mm", std::nullopt, sim.arena.min_y_mm, sim.arena.max_y_mm);
      s.heading_rad = r.number("heading_rad", 0.0, -2 * M_PI, 2 * M_PI);
      if (!ids.insert(s.id).second) r.fail("id", "robot id used twice");
      sim.robots.push_back(s);
    }
    if (sim.robots.empty()) node.fail("robots", "must list at least one robot");
  } else {
    sim.robots =
        robots_in_a_row(static_cast<int>(node.integer("robot_count", 5, 1, 1024)), sim.arena);
  }
  return sim;
}

ViconBackendConfig parse_vicon(const swarm::ConfigNode& node, const swarm::world::World* world,
                               const std::set<std::uint32_t>& untracked) {
  ViconBackendConfig v;
  v.configured = true;
  v.device = swarm::devices::parse_vicon_config(node);  // unknown keys, ranges, duplicates
  // Listen on loopback unless the lab names the interface the Tracker sends to.
  if (!node.has("bind_address")) v.device.bind_address = "127.0.0.1";
  boost::system::error_code ec;
  boost::asio::ip::make_address(v.device.bind_address, ec);
  if (ec) node.fail("bind_address", "must be an IPv4 or IPv6 address");
  if (v.device.robots.empty())
    node.fail("robots", "must map at least one Vicon object to a robot id");
  std::set<std::uint32_t> mapped;
  for (std::size_t i = 0; i < v.device.robots.size(); ++i) {
    const auto& r = v.device.robots[i];
    const auto robot = node.child("robots").at(i);
    if (r.robot_id < 1) robot.fail("id", "robot ids start at 1");
    if (world && world->index_of(static_cast<std::uint32_t>(r.robot_id)) < 0) {
      robot.fail("id", "is not a robot of the world");
    }
    if (untracked.count(static_cast<std::uint32_t>(r.robot_id))) {
      robot.fail("id", "is listed in untracked_robots");
    }
    mapped.insert(static_cast<std::uint32_t>(r.robot_id));
  }
  if (world) {
    for (const auto& r : world->robots) {
      if (!mapped.count(r.id) && !untracked.count(r.id)) {
        throw_input_error(
            node.source(), node.path() + ".robots",
            "world robot " + std::to_string(r.id) +
                " has no Vicon object (simulated robots of a mixed swarm go in untracked_robots)");
      }
    }
  }
  return v;
}

std::string backend_list() {
  std::string out;
  for (const auto& b : known_backends()) out += (out.empty() ? "" : ", ") + b;
  return out;
}

}  // namespace

LocalizationConfig default_config() {
  LocalizationConfig c;
  c.sim.robots = robots_in_a_row(5, c.sim.arena);
  return c;
}

LocalizationConfig parse_config(const swarm::ConfigNode& root) {
  swarm::reject_unknown_service_keys(root,
                                     {"backend", "rate_hz", "sim", "vicon", "untracked_robots"});
  LocalizationConfig c = default_config();
  std::optional<swarm::world::World> world;
  if (root.has("world")) {
    // Launched as part of a run: the robots and the arena are the run's world.
    const auto base = std::filesystem::path(root.source()).parent_path();
    world = swarm::world::parse_world(root.child("world"), base);
    c.sim.arena = {world->arena.min_x_mm, world->arena.min_y_mm, world->arena.max_x_mm,
                   world->arena.max_y_mm};
    c.sim.robots.clear();
    for (const auto& r : world->robots) {
      c.sim.robots.push_back({r.id, r.start_mm.x(), r.start_mm.y(), r.heading_rad});
    }
    c.sim.seed = world->seed;
    c.sim.clock = world->clock;
  }
  std::string backend = root.string("backend", std::string("sim"));
  bool known = false;
  for (const auto& b : known_backends()) known = known || b == backend;
  if (!known) root.fail("backend", "unknown backend (known: " + backend_list() + ")");
  c.backend = backend;
  c.rate_hz = root.number("rate_hz", 100.0, 0.1, 1000.0);
  const auto service = swarm::parse_service_keys(root);
  c.domain = service.domain;
  c.run_id = service.run_id;
  if (root.has("sim")) {
    const auto world_robots = c.sim.robots;
    const auto world_arena = c.sim.arena;
    const bool from_world = root.has("world");
    if (from_world && (root.child("sim").has("robots") || root.child("sim").has("robot_count") ||
                       root.child("sim").has("arena"))) {
      root.child("sim").fail("robots",
                             "robots and arena come from the world when a world is given");
    }
    c.sim = parse_sim(root.child("sim"), from_world ? &world_arena : nullptr);
    if (from_world) {
      c.sim.robots = world_robots;
      c.sim.arena = world_arena;
    }
  }
  std::set<std::uint32_t> untracked;
  if (root.has("untracked_robots")) {
    const auto list = root.child("untracked_robots");
    if (!list.is_array()) root.fail("untracked_robots", "must be an array of robot ids");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto& v = list.at(i).json();
      if (!v.is_number_integer() || (world && world->index_of(v.get<std::uint32_t>()) < 0)) {
        root.fail("untracked_robots",
                  "entry " + std::to_string(i) + " is not a robot id of the world");
      }
      untracked.insert(v.get<std::uint32_t>());
    }
    if (c.backend != "vicon")
      root.fail("untracked_robots", "only the vicon backend leaves robots untracked");
    c.untracked_robots.assign(untracked.begin(), untracked.end());
  }
  if (root.has("vicon"))
    c.vicon = parse_vicon(root.child("vicon"), world ? &*world : nullptr, untracked);
  if (c.backend == "vicon" && !c.vicon.configured) {
    root.fail("vicon", "is required with backend \"vicon\" (at least the object -> robot id map)");
  }
  return c;
}

}  // namespace swarm::localization
