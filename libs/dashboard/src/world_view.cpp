#include "swarm/dashboard/world_view.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "swarm/core/config.hpp"
#include "swarm/map/map_report.hpp"
#include "swarm/world/strongest_spot.hpp"
#include "swarm/world/world.hpp"

namespace swarm::dashboard {
namespace {

nlohmann::json ring(const std::vector<Eigen::Vector2d>& vertices) {
  auto out = nlohmann::json::array();
  for (const auto& v : vertices) out.push_back({std::round(v.x()), std::round(v.y())});
  return out;
}

nlohmann::json field_grid(const swarm::field::Field& field, std::size_t max_cells) {
  const auto b = field.bounds();
  const double step = std::max(b.width_mm(), b.height_mm()) / static_cast<double>(max_cells);
  const auto cols = static_cast<std::size_t>(std::max(1.0, std::ceil(b.width_mm() / step)));
  const auto rows = static_cast<std::size_t>(std::max(1.0, std::ceil(b.height_mm() / step)));
  auto values = nlohmann::json::array();
  double lo = 1e300;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      const Eigen::Vector2d centre(b.min_x_mm + (static_cast<double>(c) + 0.5) * step,
                                   b.min_y_mm + (static_cast<double>(r) + 0.5) * step);
      const double v = field.rssi_dbm(centre);
      lo = std::min(lo, v);
      values.push_back(std::round(v * 10.0) / 10.0);
    }
  }
  const auto at = field.argmax_mm();
  return {{"cols", cols},
          {"rows", rows},
          {"min_x", b.min_x_mm},
          {"min_y", b.min_y_mm},
          {"step_mm", step},
          {"min_dbm", lo},
          {"max_dbm", field.max_dbm()},
          {"max_at", {std::round(at.x()), std::round(at.y())}},
          {"describe", field.describe()},
          {"dbm", values}};
}

/// A floor map for the page: its obstacle cells and the cells where robot centres stay out, as
/// boxes [min_x, min_y, max_x, max_y] mm (cells merged along rows: about 1500 boxes for the flat).
nlohmann::json floor_view(const swarm::map::MapFile& file, double robot_radius_mm) {
  const auto floor = swarm::map::floor_boxes(
      swarm::map::InflatedGrid(file.grid, {robot_radius_mm, -1.0, file.unknown_is_free}));
  auto boxes = [](const std::vector<std::array<double, 4>>& runs) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& b : runs) out.push_back({b[0], b[1], b[2], b[3]});
    return out;
  };
  return {{"name", file.yaml_path.filename().string()},
          {"digest", file.digest},
          {"obstacle", boxes(floor.obstacle)},
          {"kept_out", boxes(floor.kept_out)}};
}

}  // namespace

nlohmann::json world_view(const std::string& config_json, std::size_t max_cells, Truth* truth) {
  try {
    const auto config = nlohmann::json::parse(config_json);
    if (!config.contains("resolved_world"))
      return {{"error", "the run configuration has no world"}};
    const auto node = swarm::ConfigNode::from_json(config["resolved_world"], "run_config");
    const auto w = swarm::world::parse_world(node, std::filesystem::current_path());
    nlohmann::json obstacles = nlohmann::json::array();
    for (const auto& o : w.obstacles->obstacles()) {
      obstacles.push_back({{"name", o.name}, {"points", ring(o.vertices_mm)}});
    }
    nlohmann::json ids = nlohmann::json::array();
    for (const auto& r : w.robots) ids.push_back(r.id);
    nlohmann::json floor;  // null without a floor map
    if (const auto& file = w.obstacles->floor()) floor = floor_view(*file, w.robot_radius_mm);
    if (truth && config.value("sim_sensing", false)) {
      *truth = {w.field, swarm::world::strongest_spot_of(w), w.obstacles->floor() != nullptr};
    }
    return {{"arena",
             {{"min_x", w.arena.min_x_mm},
              {"min_y", w.arena.min_y_mm},
              {"max_x", w.arena.max_x_mm},
              {"max_y", w.arena.max_y_mm}}},
            {"arena_ring", ring(w.obstacles->arena().vertices_mm)},
            {"obstacles", obstacles},
            {"floor", floor},
            {"robot_radius_mm", w.robot_radius_mm},
            {"robot_ids", ids},
            {"field", field_grid(*w.field, max_cells)}};
  } catch (const std::exception& e) {
    return {{"error", std::string("the run's world could not be read: ") + e.what()}};
  }
}

}  // namespace swarm::dashboard
