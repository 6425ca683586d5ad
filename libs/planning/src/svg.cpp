// A minimal SVG picture of a map (and optionally a scenario and its plan), 1 px per 10 mm, y up.
#include "swarm/plot/svg.hpp"

#include <filesystem>
#include <sstream>

#include "swarm/map/map_report.hpp"
#include "swarm/planning/scenario.hpp"
#include "workspace.hpp"

namespace swarm::planning {
namespace {

constexpr double kScale = 0.1;  // px per mm
constexpr double kMargin = 20.0;

struct Frame {
  double min_x, min_y, max_x, max_y;
  double x(double mm) const { return kMargin + (mm - min_x) * kScale; }
  double y(double mm) const { return kMargin + (max_y - mm) * kScale; }
};

std::string points(const Frame& f, const std::vector<Eigen::Vector2d>& pts) {
  std::ostringstream out;
  for (const auto& p : pts) out << f.x(p.x()) << "," << f.y(p.y()) << " ";
  return out.str();
}

const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                          "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

/// A floor map's cells: its walls and furniture dark, where robot centres stay out light.
void floor_cells(std::ostream& svg, const Frame& f, const map::InflatedGrid& floor) {
  auto rects = [&](const std::vector<std::array<double, 4>>& boxes, const char* fill,
                   const char* cls) {
    svg << "<g class=\"" << cls << "\" fill=\"" << fill << "\">\n";
    for (const auto& b : boxes) {
      svg << "<rect x=\"" << f.x(b[0]) << "\" y=\"" << f.y(b[3]) << "\" width=\""
          << (b[2] - b[0]) * kScale << "\" height=\"" << (b[3] - b[1]) * kScale << "\"/>\n";
    }
    svg << "</g>\n";
  };
  const map::FloorBoxes boxes = map::floor_boxes(floor);
  rects(boxes.kept_out, "#c9d1d9", "inflation");
  rects(boxes.obstacle, "#2b2b2b", "map-obstacles");
}

}  // namespace

std::string render_svg(const PlanningProblem& problem, const Scenario* scenario,
                       const SwarmMoves* plan) {
  const auto& arena = problem.map().arena().vertices_mm;
  Frame f{arena[0].x(), arena[0].y(), arena[0].x(), arena[0].y()};
  for (const auto& p : arena) {
    f.min_x = std::min(f.min_x, p.x());
    f.min_y = std::min(f.min_y, p.y());
    f.max_x = std::max(f.max_x, p.x());
    f.max_y = std::max(f.max_y, p.y());
  }
  const double width = 2 * kMargin + (f.max_x - f.min_x) * kScale;
  const double height = 2 * kMargin + (f.max_y - f.min_y) * kScale;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height << "\">\n";
  // The file name only, so the picture does not depend on where the repository is checked out.
  svg << "<title>"
      << swarm::plot::escape_xml(std::filesystem::path(problem.map().source()).filename().string())
      << "</title>\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<polygon points=\"" << points(f, arena)
      << "\" fill=\"#fafafa\" stroke=\"black\" stroke-width=\"2\"/>\n";
  // Grid every metre.
  for (double x = std::ceil(f.min_x / 1000) * 1000; x <= f.max_x; x += 1000) {
    svg << "<line x1=\"" << f.x(x) << "\" y1=\"" << f.y(f.min_y) << "\" x2=\"" << f.x(x)
        << "\" y2=\"" << f.y(f.max_y) << "\" stroke=\"#e0e0e0\"/>\n";
  }
  for (double y = std::ceil(f.min_y / 1000) * 1000; y <= f.max_y; y += 1000) {
    svg << "<line x1=\"" << f.x(f.min_x) << "\" y1=\"" << f.y(y) << "\" x2=\"" << f.x(f.max_x)
        << "\" y2=\"" << f.y(y) << "\" stroke=\"#e0e0e0\"/>\n";
  }
  if (const map::InflatedGrid* floor = problem.workspace().floor()) floor_cells(svg, f, *floor);
  for (const auto& ring : problem.expanded_obstacle_rings()) {
    svg << "<polygon points=\"" << points(f, ring)
        << "\" fill=\"none\" stroke=\"black\" stroke-dasharray=\"4,3\" stroke-width=\"1\"/>\n";
  }
  for (std::size_t j = 0; j < problem.map().obstacles().size(); ++j) {
    const Polygon& o = problem.map().obstacles()[j];
    svg << "<polygon points=\"" << points(f, o.vertices_mm)
        << "\" fill=\"#9e9e9e\" stroke=\"#424242\"/>\n";
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const auto& v : o.vertices_mm) c += v;
    c /= static_cast<double>(o.vertices_mm.size());
    svg << "<text x=\"" << f.x(c.x()) << "\" y=\"" << f.y(c.y())
        << "\" font-size=\"10\" text-anchor=\"middle\" font-family=\"sans-serif\">"
        << swarm::plot::escape_xml(o.name.empty() ? std::to_string(j) : o.name) << "</text>\n";
  }
  const Eigen::Vector2d source =
      scenario && scenario->field
          ? scenario->field->source_mm
          : Eigen::Vector2d(0.5 * (f.min_x + f.max_x), 0.5 * (f.min_y + f.max_y));
  svg << "<text x=\"" << f.x(source.x()) << "\" y=\"" << f.y(source.y()) + 6
      << "\" font-size=\"18\" fill=\"red\" text-anchor=\"middle\">&#9733;</text>\n";
  if (scenario) {
    const double r = scenario->options.robot_radius_mm * kScale;
    for (std::size_t i = 0; i < scenario->robots.size(); ++i) {
      const char* colour = kColours[i % 10];
      const auto& robot = scenario->robots[i];
      if (plan && i < plan->robots.size()) {
        const RobotMove& rp = plan->robots[i];
        svg << "<polyline points=\"" << points(f, rp.waypoints_mm) << "\" fill=\"none\" stroke=\""
            << colour << "\" stroke-width=\"1.5\"/>\n";
        for (const auto& s : rp.boundary_samples) {
          svg << "<circle cx=\"" << f.x(s.position_mm.x()) << "\" cy=\"" << f.y(s.position_mm.y())
              << "\" r=\"1.5\" fill=\"" << colour << "\"/>\n";
        }
        svg << "<circle cx=\"" << f.x(rp.final_target_mm.x()) << "\" cy=\""
            << f.y(rp.final_target_mm.y()) << "\" r=\"" << r << "\" fill=\"none\" stroke=\""
            << colour << "\" stroke-dasharray=\"2,2\"/>\n";
      }
      svg << "<circle cx=\"" << f.x(robot.position_mm.x()) << "\" cy=\""
          << f.y(robot.position_mm.y()) << "\" r=\"" << r << "\" fill=\"" << colour
          << "\" fill-opacity=\"0.5\" stroke=\"" << colour << "\"/>\n";
      svg << "<text x=\"" << f.x(robot.position_mm.x()) << "\" y=\""
          << f.y(robot.position_mm.y()) + 3
          << "\" font-size=\"9\" text-anchor=\"middle\" font-family=\"sans-serif\">" << robot.id
          << "</text>\n";
      svg << "<text x=\"" << f.x(robot.target_mm.x()) << "\" y=\"" << f.y(robot.target_mm.y()) + 4
          << "\" font-size=\"12\" fill=\"" << colour << "\" text-anchor=\"middle\">&#215;</text>\n";
    }
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace swarm::planning
