#include "swarm/experiment/pictures.hpp"

#include "swarm/map/inflated_grid.hpp"
#include "swarm/map/map_file.hpp"
#include "swarm/map/map_report.hpp"
#include "swarm/plot/svg.hpp"

namespace swarm::experiment {

void save_trajectories_svg(const field::Field& field, const RunTrace& trace,
                           const std::string& title, const std::filesystem::path& file,
                           const planning::ObstacleMap* obstacles,
                           const planning::PlanningProblem* planning,
                           const std::optional<field::StrongestSpot>& strongest) {
  const field::Bounds b = field.bounds();
  plot::MapOptions options;
  options.title = title;
  plot::MapPlot map(b.min_x_mm, b.min_y_mm, b.max_x_mm, b.max_y_mm, options);
  map.heatmap(plot::sample_grid([&field](const Eigen::Vector2d& p) { return field.rssi_dbm(p); },
                                b.min_x_mm, b.min_y_mm, b.max_x_mm, b.max_y_mm, 50.0));
  if (!obstacles) {
    for (std::size_t robot = 0; robot < trace.paths.size(); ++robot) {
      map.trajectory(trace.paths[robot], robot, "robot " + std::to_string(robot + 1));
    }
  } else {
    if (const auto& floor = obstacles->floor()) {
      const double clearance = planning ? planning->clearance_mm() : 0.0;
      map::draw_floor(map,
                      map::InflatedGrid(floor->grid, {clearance, -1.0, floor->unknown_is_free}));
    }
    for (const auto& o : obstacles->obstacles()) map.polygon(o.vertices_mm, "#505050", 0.85);
    for (std::size_t robot = 0; robot < trace.paths.size(); ++robot) {
      const bool has_route = robot < trace.routes.size() && !trace.routes[robot].empty();
      map.trajectory(has_route ? trace.routes[robot] : trace.paths[robot], robot,
                     "robot " + std::to_string(robot + 1));
      for (std::size_t i = 1; i < trace.paths[robot].size(); ++i) {
        map.point(trace.paths[robot][i], plot::series_colour(robot), 3.0);
      }
    }
  }
  map.star(field.argmax_mm(), "maximum");
  if (strongest && (strongest->at_mm - field.argmax_mm()).norm() > 1.0) {
    map.star(strongest->at_mm, "strongest reachable", 9.0, "#ffffff");
  }
  map.save(file);
}

void save_gbest_svg(const field::Field& field, const RunTrace& trace, const std::string& title,
                    const std::filesystem::path& file) {
  plot::LineChart chart(title, "iteration", "Gbest (dB, i.e. -dBm)");
  std::vector<double> x, y;
  for (std::size_t i = 0; i < trace.gbest_db.size(); ++i) {
    x.push_back(static_cast<double>(i));
    y.push_back(trace.gbest_db[i]);
  }
  chart.add_series("Gbest", x, y);
  chart.add_series("field maximum", x, std::vector<double>(x.size(), -field.max_dbm()));
  chart.save(file);
}

}  // namespace swarm::experiment
