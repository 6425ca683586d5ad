#include "swarm/planning/obstacle_map.hpp"

#include <cmath>
#include <sstream>

#include "bg.hpp"
#include "swarm/core/error.hpp"
#include "swarm/map/map_file.hpp"

namespace swarm::planning {
namespace detail {

BgPolygon to_bg_polygon(const Polygon& polygon) {
  BgPolygon out;
  for (const auto& v : polygon.vertices_mm) out.outer().push_back(to_bg(v));
  bg::correct(out);  // orientation and closure as Boost expects; callers may give either
  return out;
}

}  // namespace detail

namespace {

using detail::BgPolygon;
namespace bg = boost::geometry;

std::string point_text(const Eigen::Vector2d& p) {
  std::ostringstream out;
  out << "[" << p.x() << ", " << p.y() << "]";
  return out.str();
}

/// Drops consecutive duplicates and a closing copy of the first vertex, checks the rest; returns
/// notes about what was dropped.
void normalise_and_check(Polygon& polygon, const std::string& source, const std::string& label,
                         std::vector<std::string>& repairs) {
  auto& v = polygon.vertices_mm;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i].x()) || !std::isfinite(v[i].y())) {
      throw_input_error(source, label + ".vertices_mm[" + std::to_string(i) + "]",
                        "coordinates must be finite numbers", point_text(v[i]));
    }
  }
  std::vector<Eigen::Vector2d> kept;
  std::size_t dropped = 0;
  for (const auto& p : v) {
    if (!kept.empty() && kept.back() == p) {
      ++dropped;
      continue;
    }
    kept.push_back(p);
  }
  bool closing = false;
  if (kept.size() > 1 && kept.front() == kept.back()) {
    kept.pop_back();
    closing = true;
  }
  if (kept.size() < 3) {
    throw_input_error(source, label + ".vertices_mm",
                      "a polygon needs at least 3 distinct vertices",
                      std::to_string(kept.size()) + " distinct");
  }
  if (dropped > 0) {
    repairs.push_back(label + ": dropped " + std::to_string(dropped) +
                      " repeated consecutive vertex(es)");
  }
  (void)closing;  // a closing vertex is part of the documented format, not a repair
  v = std::move(kept);

  BgPolygon shape = detail::to_bg_polygon(polygon);
  bg::validity_failure_type failure = bg::no_failure;
  const bool valid = bg::is_valid(shape, failure);
  // A symmetric bowtie has zero signed area too: report the crossing, the more useful finding.
  const bool crossing = failure == bg::failure_self_intersections || bg::intersects(shape);
  if (!crossing && (failure == bg::failure_wrong_topological_dimension ||
                    failure == bg::failure_spikes || std::abs(bg::area(shape)) <= 1e-6)) {
    throw_input_error(source, label + ".vertices_mm",
                      "polygon has zero area or a spike (collinear vertices)");
  }
  if (!valid || crossing) {
    std::string why;
    bg::is_valid(shape, why);
    throw_input_error(source, label + ".vertices_mm",
                      "not a simple polygon (self-intersecting): " + why);
  }
}

bool is_axis_aligned_rectangle(const Polygon& p) {
  if (p.vertices_mm.size() != 4) return false;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& a = p.vertices_mm[i];
    const auto& b = p.vertices_mm[(i + 1) % 4];
    if (a.x() != b.x() && a.y() != b.y()) return false;
  }
  return true;
}

}  // namespace

Polygon rectangle(double min_x_mm, double min_y_mm, double max_x_mm, double max_y_mm,
                  std::string name) {
  return Polygon{
      std::move(name),
      {{min_x_mm, min_y_mm}, {max_x_mm, min_y_mm}, {max_x_mm, max_y_mm}, {min_x_mm, max_y_mm}}};
}

ObstacleMap::ObstacleMap(Polygon arena, std::vector<Polygon> obstacles, std::string source)
    : arena_(std::move(arena)), obstacles_(std::move(obstacles)), source_(std::move(source)) {
  normalise_and_check(arena_, source_, "arena", repairs_);
  arena_is_rectangle_ = is_axis_aligned_rectangle(arena_);
  const BgPolygon arena_shape = detail::to_bg_polygon(arena_);
  for (std::size_t j = 0; j < obstacles_.size(); ++j) {
    const std::string label = obstacle_label(j);
    normalise_and_check(obstacles_[j], source_, label, repairs_);
    const BgPolygon shape = detail::to_bg_polygon(obstacles_[j]);
    if (bg::disjoint(shape, arena_shape) || bg::touches(shape, arena_shape)) {
      throw_input_error(source_, label, "obstacle lies entirely outside the arena");
    }
  }
}

ObstacleMap::ObstacleMap(Polygon arena, std::vector<Polygon> obstacles, std::string source,
                         std::shared_ptr<const map::MapFile> floor)
    : ObstacleMap(std::move(arena), std::move(obstacles), std::move(source)) {
  floor_ = std::move(floor);
  if (!floor_) return;
  const map::OccupancyGrid& g = floor_->grid;
  const detail::BgBox box(detail::to_bg(g.origin_mm()), detail::to_bg(g.max_mm()));
  BgPolygon shape;
  bg::convert(box, shape);
  if (!bg::intersects(shape, detail::to_bg_polygon(arena_)) ||
      bg::touches(shape, detail::to_bg_polygon(arena_))) {
    throw_input_error(floor_->yaml_path.string(), "origin",
                      "the map does not overlap the arena (map from " + point_text(g.origin_mm()) +
                          " to " + point_text(g.max_mm()) + " mm)");
  }
}

std::string ObstacleMap::obstacle_label(std::size_t index) const {
  std::string label = "obstacles[" + std::to_string(index) + "]";
  if (index < obstacles_.size() && !obstacles_[index].name.empty()) {
    label += " \"" + obstacles_[index].name + "\"";
  }
  return label;
}

}  // namespace swarm::planning
