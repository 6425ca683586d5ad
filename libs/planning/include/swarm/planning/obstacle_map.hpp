#pragma once
// The static world of a run: the arena (where robot centres may be) and the obstacles in it, as
// plain polygons in millimetres. Validated on construction: a bad polygon throws InputError naming
// the obstacle by index and name, so nothing downstream ever sees an invalid shape.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace swarm::map {
struct MapFile;
}

namespace swarm::planning {

/// A simple polygon (convex or concave, no holes) in mm, in the caller's vertex order. The ring is
/// closed implicitly: the last vertex connects back to the first (a repeated first vertex at the
/// end is accepted and dropped). Either orientation.
struct Polygon {
  std::string name;  ///< for messages and plots; may be empty
  std::vector<Eigen::Vector2d> vertices_mm;
};

/// An axis-aligned rectangle as a Polygon (counter-clockwise from the minimum corner).
Polygon rectangle(double min_x_mm, double min_y_mm, double max_x_mm, double max_y_mm,
                  std::string name = {});

class ObstacleMap {
 public:
  /// Validates everything; throws swarm::InputError naming `source` (a file name, or "<code>"),
  /// the field ("arena", "obstacles[3] \"pillar\"") and the problem: fewer than 3 distinct
  /// vertices, non-finite coordinates, zero area, self-intersection, an obstacle entirely outside
  /// the arena. Normalisations (dropped duplicate or closing vertices) are listed in repairs().
  ObstacleMap(Polygon arena, std::vector<Polygon> obstacles, std::string source = "<code>");
  /// The same on a floor map (swarm/map/map_file.hpp): its occupied cells (and unknown ones,
  /// unless the map says they are free) are obstacles too, and robots stay on the map's largest
  /// region of free floor. InputError if the map does not overlap the arena.
  ObstacleMap(Polygon arena, std::vector<Polygon> obstacles, std::string source,
              std::shared_ptr<const map::MapFile> floor);

  const Polygon& arena() const { return arena_; }
  const std::vector<Polygon>& obstacles() const { return obstacles_; }
  /// Human-readable notes about normalisations applied while validating (plans repeat them).
  const std::vector<std::string>& repairs() const { return repairs_; }
  const std::string& source() const { return source_; }
  /// The floor map, or null.
  const std::shared_ptr<const map::MapFile>& floor() const { return floor_; }
  /// "obstacles[3] \"pillar\"" (or "obstacles[3]" when unnamed): how errors and plans name it.
  std::string obstacle_label(std::size_t index) const;
  /// The arena is an axis-aligned rectangle (enables fast containment tests).
  bool arena_is_rectangle() const { return arena_is_rectangle_; }

 private:
  Polygon arena_;
  std::vector<Polygon> obstacles_;
  std::vector<std::string> repairs_;
  std::string source_;
  std::shared_ptr<const map::MapFile> floor_;
  bool arena_is_rectangle_ = false;
};

}  // namespace swarm::planning
