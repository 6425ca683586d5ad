// swarm-mapinfo: summarize a floor map (ROS map_server YAML + PGM), draw it, plan paths on it.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <sstream>

#include "swarm/core/error.hpp"
#include "swarm/map/grid_path.hpp"
#include "swarm/map/map_report.hpp"

namespace {

/// "AX,AY,BX,BY" in mm.
std::pair<Eigen::Vector2d, Eigen::Vector2d> parse_path(const std::string& text) {
  std::istringstream in(text);
  double v[4];
  char comma = 0;
  for (int k = 0; k < 4; ++k) {
    if (k > 0 && !(in >> comma && comma == ',')) {
      swarm::throw_input_error("--path", "", "must be AX,AY,BX,BY in mm", text);
    }
    if (!(in >> v[k])) swarm::throw_input_error("--path", "", "must be AX,AY,BX,BY in mm", text);
  }
  if (!(in >> std::ws).eof())
    swarm::throw_input_error("--path", "", "must be AX,AY,BX,BY in mm", text);
  return {{v[0], v[1]}, {v[2], v[3]}};
}

std::string xy(const Eigen::Vector2d& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.0f, %.0f)", p.x(), p.y());
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Summarize a floor map (ROS map_server YAML and its PGM) for robots of a radius: cells, "
      "inflation, the free floor and its regions; draw it as SVG; plan paths on it (Lazy Theta*)."};
  std::string map_file, svg_file, title;
  double radius_mm = 80.0;
  double margin_mm = -1.0;
  std::vector<std::string> paths;
  app.add_option("map", map_file, "the map's YAML file")->required();
  app.add_option("--radius", radius_mm, "robot radius (mm)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 5000.0));
  app.add_option("--margin", margin_mm,
                 "added to the radius (mm); default: half a cell's diagonal, which keeps every "
                 "point of a free cell at least the radius from the obstacles")
      ->check(CLI::Range(0.0, 5000.0));
  app.add_option("--path", paths,
                 "AX,AY,BX,BY (mm): plan a path from A to B and print it; a B that is blocked is "
                 "moved to the nearest point of A's region first (repeatable)");
  app.add_option("--svg", svg_file, "draw the map (and the paths) as SVG into this file");
  app.add_option("--title", title, "title of the picture (default: the map file's name)");
  CLI11_PARSE(app, argc, argv);
  try {
    const swarm::map::MapFile map = swarm::map::load_map_file(map_file);
    const swarm::map::InflatedGrid floor(map.grid, {radius_mm, margin_mm, map.unknown_is_free});
    std::fputs(swarm::map::describe(map, floor).c_str(), stdout);

    const auto& g = map.grid;
    swarm::plot::MapOptions options;
    options.title = title.empty() ? map.yaml_path.filename().string() : title;
    swarm::plot::MapPlot plot(g.origin_mm().x(), g.origin_mm().y(), g.max_mm().x(), g.max_mm().y(),
                              options);
    swarm::map::draw_floor(plot, floor);
    swarm::map::GridPlanner planner(floor);
    int failures = 0;
    for (std::size_t k = 0; k < paths.size(); ++k) {
      const auto [a, b_asked] = parse_path(paths[k]);
      const int region = floor.region_of(a);
      if (region < 0) {
        std::printf("path %zu: %s is not free for a robot of %g mm here\n", k + 1, xy(a).c_str(),
                    radius_mm);
        ++failures;
        continue;
      }
      const Eigen::Vector2d b = *floor.nearest_in_region(b_asked, region);
      const auto path = planner.path(a, b);
      if (!path) {  // cannot happen within a region; reported rather than assumed
        std::printf("path %zu: no path from %s to %s\n", k + 1, xy(a).c_str(), xy(b).c_str());
        ++failures;
        continue;
      }
      std::string corners;
      for (const auto& p : *path) corners += " " + xy(p);
      std::printf(
          "path %zu: %.0f mm (straight %.0f mm)%s:%s\n", k + 1, swarm::map::path_length(*path),
          (b - a).norm(),
          b == b_asked
              ? ""
              : (", goal moved from " + xy(b_asked) + " to the nearest reachable point").c_str(),
          corners.c_str());
      plot.trajectory(*path, k, "path " + std::to_string(k + 1));
    }
    if (!svg_file.empty()) plot.save(svg_file);
    return failures == 0 ? 0 : swarm::kExitRuntime;
  } catch (const swarm::InputError& e) {
    std::fprintf(stderr, "swarm-mapinfo: error: %s\n", e.what());
    return swarm::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-mapinfo: error: %s\n", e.what());
    return swarm::kExitRuntime;
  }
}
