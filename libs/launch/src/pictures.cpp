#include "swarm/launch/pictures.hpp"

#include <map>
#include <nlohmann/json.hpp>

#include "swarm/map/map_report.hpp"
#include "swarm/plot/svg.hpp"
#include "swarm/recording/recording.hpp"

namespace swarm::launch {

RunPictures draw_run_pictures(const swarm::world::World& world,
                              const std::filesystem::path& recording, const std::string& run_id,
                              const std::filesystem::path& out_dir) {
  swarm::recording::Recording rec(recording, swarm::recording::Recording::Mode::kReadOnly);
  const auto& a = world.arena;

  // Paths: the simulator's ground truth when there is one (it shows detours), else the poses.
  std::map<std::int64_t, std::vector<Eigen::Vector2d>> paths;
  const auto counts = rec.counts_by_topic(run_id);
  const std::string path_topic =
      counts.count("rt/swarm/sim/ground_truth") ? "rt/swarm/sim/ground_truth" : "rt/swarm/poses";
  rec.for_each_message(run_id, {path_topic}, [&](const swarm::recording::MessageRow& r) {
    if (!r.robot_id) return;
    const auto j = nlohmann::json::parse(r.payload_json);
    Eigen::Vector2d p{j.value("x_mm", 0.0), j.value("y_mm", 0.0)};
    auto& path = paths[*r.robot_id];
    // Thin the 100 Hz stream: a point every 20 mm of motion is plenty for a picture.
    if (path.empty() || (path.back() - p).norm() >= 20.0) path.push_back(p);
  });
  std::vector<double> gbest;
  Eigen::Vector2d estimate = Eigen::Vector2d::Zero();
  rec.for_each_message(run_id, {"rt/swarm/swarm_state"},
                       [&](const swarm::recording::MessageRow& r) {
                         const auto j = nlohmann::json::parse(r.payload_json);
                         const auto it = j.value("iteration", 0);
                         if (static_cast<std::size_t>(it) >= gbest.size())
                           gbest.resize(static_cast<std::size_t>(it) + 1, std::nan(""));
                         gbest[static_cast<std::size_t>(it)] = j.value("gbest_dbm", 0.0);
                         estimate = {j["gbest"].value("x_mm", 0.0), j["gbest"].value("y_mm", 0.0)};
                       });

  swarm::plot::MapOptions options;
  options.title = "run " + run_id + ": robot trajectories";
  swarm::plot::MapPlot map(a.min_x_mm, a.min_y_mm, a.max_x_mm, a.max_y_mm, options);
  const double step = std::max(a.width_mm(), a.height_mm()) / 120.0;
  map.heatmap(
      swarm::plot::sample_grid([&](const Eigen::Vector2d& p) { return world.field->rssi_dbm(p); },
                               a.min_x_mm, a.min_y_mm, a.max_x_mm, a.max_y_mm, step));
  if (const auto& floor = world.obstacles->floor()) {
    // The floor as the robots see it: its walls and furniture, and where their centres stay out.
    swarm::map::draw_floor(map, swarm::map::InflatedGrid(floor->grid, {world.robot_radius_mm, -1.0,
                                                                       floor->unknown_is_free}));
  }
  for (const auto& obstacle : world.obstacles->obstacles()) map.polygon(obstacle.vertices_mm);
  std::size_t k = 0;
  for (const auto& [id, path] : paths) map.trajectory(path, k++, "robot " + std::to_string(id));
  map.star(world.field->argmax_mm(), "strongest reading");
  if (!gbest.empty()) map.point(estimate, swarm::plot::Colour{255, 0, 0}, 6.0, "swarm's estimate");
  RunPictures out;
  out.trajectories = out_dir / "trajectories.svg";
  map.save(out.trajectories);

  swarm::plot::LineChart chart("run " + run_id + ": Gbest per iteration", "iteration",
                               "Gbest (dBm)");
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < gbest.size(); ++i) {
    if (std::isnan(gbest[i])) continue;
    xs.push_back(static_cast<double>(i));
    ys.push_back(gbest[i]);
  }
  if (!xs.empty()) chart.add_series("Gbest", xs, ys);
  chart.add_series("field maximum", {xs.empty() ? 0.0 : xs.front(), xs.empty() ? 1.0 : xs.back()},
                   {world.field->max_dbm(), world.field->max_dbm()});
  out.gbest = out_dir / "gbest.svg";
  chart.save(out.gbest);
  return out;
}

}  // namespace swarm::launch
