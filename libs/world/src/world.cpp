#include "swarm/world/world.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>

#include "start_layout.hpp"
#include "swarm/core/error.hpp"
#include "swarm/field/field_config.hpp"
#include "swarm/field/synthetic.hpp"
#include "swarm/map/map_file.hpp"
#include "swarm/planning/problem.hpp"
#include "swarm/planning/scenario.hpp"

namespace swarm::world {

std::string to_string(ClockMode m) {
  switch (m) {
    case ClockMode::kWall:
      return "wall";
    case ClockMode::kScaled:
      return "scaled";
    case ClockMode::kAfap:
      return "afap";
  }
  return "wall";
}

int World::index_of(std::uint32_t id) const {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

namespace {

std::string bounds_text(const field::Bounds& b) {
  return fmt::format("[{:g}, {:g}] to [{:g}, {:g}] mm", b.min_x_mm, b.min_y_mm, b.max_x_mm,
                     b.max_y_mm);
}

/// {"min_mm": [x, y], "max_mm": [x, y]} of `node[key]`, non-empty.
field::Bounds parse_box(const ConfigNode& parent, std::string_view key) {
  const ConfigNode box = parent.child(key);
  box.reject_unknown_keys({"min_mm", "max_mm"});
  const auto lo = box.numbers("min_mm", -1e7, 1e7);
  const auto hi = box.numbers("max_mm", -1e7, 1e7);
  if (lo.size() != 2) box.fail("min_mm", "must be [x, y]");
  if (hi.size() != 2) box.fail("max_mm", "must be [x, y]");
  if (!(hi[0] > lo[0] && hi[1] > lo[1])) parent.fail(key, "max_mm must be above min_mm in x and y");
  return {lo[0], lo[1], hi[0], hi[1]};
}

/// The arena: the field's bounds, or world.arena, which must hold the field (the search covers
/// the arena; a field cut off by the arena would hide part of the floor, a source included).
field::Bounds parse_arena(const ConfigNode& node, const field::Field& field) {
  const field::Bounds f = field.bounds();
  if (!node.has("arena")) return f;
  const field::Bounds a = parse_box(node, "arena");
  if (a.min_x_mm > f.min_x_mm || a.min_y_mm > f.min_y_mm || a.max_x_mm < f.max_x_mm ||
      a.max_y_mm < f.max_y_mm) {
    node.fail("arena", "is smaller than the field, whose bounds are " + bounds_text(f) +
                           " (the arena must hold the whole field)");
  }
  return a;
}

std::vector<RobotSpec> listed_robots(const ConfigNode& robots, const World& w) {
  std::vector<RobotSpec> out;
  for (const auto& r : robots.elements("start")) {
    r.reject_unknown_keys({"id", "x_mm", "y_mm", "heading_rad"});
    RobotSpec s;
    s.id = static_cast<std::uint32_t>(r.integer("id", std::nullopt, 1, 65535));
    s.start_mm = {r.number("x_mm", std::nullopt, w.arena.min_x_mm, w.arena.max_x_mm),
                  r.number("y_mm", std::nullopt, w.arena.min_y_mm, w.arena.max_y_mm)};
    s.heading_rad = r.number("heading_rad", 0.0, -2 * M_PI, 2 * M_PI);
    for (const auto& o : out) {
      if (o.id == s.id) r.fail("id", "robot id used twice");
    }
    out.push_back(s);
  }
  if (out.empty()) robots.fail("start", "must list at least one robot");
  if (out.size() > static_cast<std::size_t>(kMaxRobots)) {
    robots.fail("start", "lists " + std::to_string(out.size()) + " robots (at most " +
                             std::to_string(kMaxRobots) + ")");
  }
  return out;
}

/// The robots of a generated layout ("row", "grid") in world.robots.start_area (default: the
/// arena).
std::vector<RobotSpec> laid_out_robots(const ConfigNode& robots, const World& w) {
  const std::string layout = robots.string("start", std::string("row"), {"row", "grid"});
  const int count = static_cast<int>(robots.integer("count", 5, 1, kMaxRobots));
  field::Bounds area = w.arena;
  if (robots.has("start_area")) {
    area = parse_box(robots, "start_area");
    if (area.min_x_mm < w.arena.min_x_mm || area.min_y_mm < w.arena.min_y_mm ||
        area.max_x_mm > w.arena.max_x_mm || area.max_y_mm > w.arena.max_y_mm) {
      robots.fail("start_area", "must lie within the arena, " + bounds_text(w.arena));
    }
  }
  std::string why;
  std::optional<std::vector<RobotSpec>> placed;
  if (layout == "grid") {
    const double gap = robots.number("gap_mm", kDefaultStartGapMm, -1e6, 1e6);
    if (!(gap > 0.0)) robots.fail("gap_mm", "must be positive (the grid's spacing is 2R + gap_mm)");
    placed =
        detail::grid_layout(count, area, w.robot_radius_mm, 2.0 * w.robot_radius_mm + gap, why);
  } else {
    if (robots.has("gap_mm")) robots.fail("gap_mm", "is for the grid layout only");
    placed = detail::row_layout(count, area, w.robot_radius_mm, why);
  }
  if (!placed) robots.fail("count", why);
  return *placed;
}

/// On a floor map every robot must start where the planner can move it: on the largest region of
/// free floor for its radius. A listed start elsewhere is an error naming it; a generated layout
/// is redone on the floor (the grid layout's spacing, from the start area's lower left, only the
/// points on the floor).
void keep_on_floor(const ConfigNode& robots, bool listed, World& w) {
  planning::PlanningOptions options;
  options.robot_radius_mm = w.robot_radius_mm;
  const planning::PlanningProblem problem(*w.obstacles, options);
  const std::string map_name = w.obstacles->floor()->yaml_path.filename().string();
  bool all_free = true;
  for (std::size_t i = 0; i < w.robots.size(); ++i) {
    if (problem.point_is_free(w.robots[i].start_mm)) continue;
    if (listed) {
      robots.fail("start[" + std::to_string(i) + "]",
                  fmt::format("robot {} at ({:g}, {:g}) mm is not on the free floor of {} (a wall, "
                              "furniture or unknown cells within its radius plus the map's margin, "
                              "or a part of the floor the others cannot reach)",
                              w.robots[i].id, w.robots[i].start_mm.x(), w.robots[i].start_mm.y(),
                              map_name));
    }
    all_free = false;
  }
  if (all_free) return;
  field::Bounds area = w.arena;
  if (robots.has("start_area")) area = parse_box(robots, "start_area");
  const double gap = robots.has("gap_mm") ? robots.number("gap_mm", kDefaultStartGapMm, 0.0, 1e6)
                                          : kDefaultStartGapMm;
  std::string why;
  auto placed = detail::floor_layout(
      static_cast<int>(w.robots.size()), area, w.robot_radius_mm, 2.0 * w.robot_radius_mm + gap,
      [&](const Eigen::Vector2d& p) { return problem.point_is_free(p); }, why);
  if (!placed)
    robots.fail(robots.has("start_area") ? "start_area" : "count", why + " of " + map_name);
  w.robots = std::move(*placed);
}

std::shared_ptr<const planning::ObstacleMap> arena_only(const field::Bounds& a) {
  return std::make_shared<planning::ObstacleMap>(
      planning::rectangle(a.min_x_mm, a.min_y_mm, a.max_x_mm, a.max_y_mm, "arena"),
      std::vector<planning::Polygon>{}, "<world>");
}

nlohmann::json absolute_paths(nlohmann::json field, const std::filesystem::path& base_dir) {
  if (field.is_object() && field.contains("file") && field["file"].is_string()) {
    std::filesystem::path p = field["file"].get<std::string>();
    if (p.is_relative())
      field["file"] = std::filesystem::absolute(base_dir / p).lexically_normal().string();
  }
  return field;
}

}  // namespace

World default_world() {
  World w;
  w.field_config = {{"type", "default"}};
  w.field = field::default_map();
  w.arena = w.field->bounds();
  std::string why;
  w.robots = *detail::row_layout(5, w.arena, w.robot_radius_mm, why);
  w.obstacles = arena_only(w.arena);
  return w;
}

World parse_world(const ConfigNode& node, const std::filesystem::path& base_dir) {
  node.reject_unknown_keys({"field", "arena", "robots", "obstacles", "clock", "seed"});
  World w;
  if (node.has("field")) {
    w.field_config = absolute_paths(node.child("field").json(), base_dir);
    w.field = field::field_from_config(node.child("field"), base_dir);
  } else {
    w.field_config = {{"type", "default"}};
    w.field = field::default_map();
  }
  w.arena = parse_arena(node, *w.field);
  w.seed = static_cast<std::uint64_t>(node.integer("seed", 1, 0, INT64_MAX));

  if (node.has("clock")) {
    const auto c = node.child("clock");
    c.reject_unknown_keys({"mode", "scale"});
    const std::string mode = c.string("mode", std::string("wall"), {"wall", "scaled", "afap"});
    w.clock.mode = mode == "scaled" ? ClockMode::kScaled
                   : mode == "afap" ? ClockMode::kAfap
                                    : ClockMode::kWall;
    w.clock.scale = c.number("scale", 1.0, 0.01, 10000.0);
  }

  if (node.has("obstacles") && !node.json()["obstacles"].is_null()) {
    const field::Bounds& a = w.arena;
    w.obstacles = std::make_shared<planning::ObstacleMap>(planning::parse_obstacles(
        node, "obstacles", base_dir,
        planning::rectangle(a.min_x_mm, a.min_y_mm, a.max_x_mm, a.max_y_mm, "arena")));
    w.obstacles_config = planning::obstacles_to_json(*w.obstacles);
  } else {
    w.obstacles = arena_only(w.arena);
  }

  ConfigNode robots = node.has("robots")
                          ? node.child("robots")
                          : ConfigNode::from_json(nlohmann::json::object(), node.source());
  robots.reject_unknown_keys({"count", "radius_mm", "start", "start_area", "gap_mm"});
  w.robot_radius_mm = robots.number("radius_mm", 80.0, 1.0, 1000.0);
  const bool listed = robots.has("start") && robots.json()["start"].is_array();
  if (listed) {
    for (const char* key : {"count", "start_area", "gap_mm"}) {
      if (robots.has(key)) robots.fail(key, "is for the row and grid layouts, not a start list");
    }
    w.robots = listed_robots(robots, w);
  } else {
    w.robots = laid_out_robots(robots, w);
  }
  if (w.obstacles->floor()) keep_on_floor(robots, listed, w);
  // Two robots cannot start on top of each other.
  for (std::size_t i = 0; i < w.robots.size(); ++i) {
    for (std::size_t j = i + 1; j < w.robots.size(); ++j) {
      if ((w.robots[i].start_mm - w.robots[j].start_mm).norm() < 2 * w.robot_radius_mm) {
        throw_input_error(node.source(), node.path().empty() ? "robots" : node.path() + ".robots",
                          "robots " + std::to_string(w.robots[i].id) + " and " +
                              std::to_string(w.robots[j].id) + " start closer than 2 radii");
      }
    }
  }
  return w;
}

World world_of(const ConfigNode& config, const std::filesystem::path& base_dir) {
  if (!config.has("world")) return default_world();
  return parse_world(config.child("world"), base_dir);
}

nlohmann::json world_to_json(const World& w) {
  nlohmann::json start = nlohmann::json::array();
  for (const auto& r : w.robots) {
    start.push_back({{"id", r.id},
                     {"x_mm", r.start_mm.x()},
                     {"y_mm", r.start_mm.y()},
                     {"heading_rad", r.heading_rad}});
  }
  return {{"field", w.field_config},
          {"arena",
           {{"min_mm", {w.arena.min_x_mm, w.arena.min_y_mm}},
            {"max_mm", {w.arena.max_x_mm, w.arena.max_y_mm}}}},
          {"robots", {{"radius_mm", w.robot_radius_mm}, {"start", start}}},
          {"obstacles", w.obstacles_config},
          {"clock", {{"mode", to_string(w.clock.mode)}, {"scale", w.clock.scale}}},
          {"seed", w.seed}};
}

}  // namespace swarm::world
