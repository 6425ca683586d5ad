#pragma once
// The pre-processed static geometry of a planning problem: obstacles with their reach boxes and
// Minkowski expansions, graph nodes on the expanded boundaries, the free region (arena eroded by
// the clearance, minus the expanded obstacles) and its boundary rings for Bug 1 and projections.
//
// Two notions of "free", on purpose:
//  - exact: a point or segment is free when its distance to every obstacle polygon (and to the
//    arena boundary) is at least the clearance. This is the test every path is checked with.
//  - polygonal: the expanded polygons (offset by the clearance plus a small margin, with mitred
//    corners) and the free region built from them are supersets resp. subsets of the exact sets,
//    so their vertices and boundary edges are always exactly free.
#include <memory>
#include <mutex>
#include <vector>

#include "bg.hpp"
#include "swarm/map/floor_distances.hpp"
#include "swarm/map/grid_path.hpp"

namespace swarm::planning::detail {

/// A vertex of an expanded boundary used as a visibility-graph node, with its ring neighbours for
/// the tangency test of the reduced graph.
struct GraphNode {
  Vec2 p;
  Vec2 prev;
  Vec2 next;
};

struct StaticObstacle {
  BgPolygon polygon;  ///< as given (corrected)
  BgBox reach_box;    ///< bounding box grown by the clearance: a quick reject for distance tests
  BgMulti expanded;   ///< polygonal Minkowski expansion (superset), for nodes and plots
  double diameter = 0.0;         ///< of the expansion: D_j for Strategy 1
  std::vector<GraphNode> nodes;  ///< convex vertices of the expansion that are exactly free
};

/// A boundary ring of the free region with its arc-length parametrisation (driving order).
struct FreeRing {
  std::vector<Vec2> pts;    ///< distinct vertices, implicitly closed
  std::vector<double> cum;  ///< cum[k]: arc length from pts[0] to pts[k]; cum[n] = perimeter
  double perimeter() const { return cum.back(); }
  Vec2 point_at(double arc) const;
  std::size_t edge_at(double arc) const;  ///< edge k runs from pts[k] to pts[k+1 mod n]
};

class Workspace {
 public:
  /// Miter limit of the polygonal expansion (corners sharper than ~60 degrees are cut flat) and the
  /// margin added to it so that its edges are strictly clear.
  static constexpr double kMiterLimit = 2.0;
  static constexpr double kNodeMarginMm = 0.5;
  /// Distances within this of the clearance count as free (rounding of computed points).
  static constexpr double kToleranceMm = 1e-7;

  Workspace(const ObstacleMap& map, double clearance_mm);

  double clearance() const { return clearance_; }
  std::size_t obstacle_count() const { return obstacles_.size(); }
  const StaticObstacle& obstacle(std::size_t j) const { return obstacles_[j]; }

  /// With a floor map: it inflated by the clearance, with the arena's outside and the polygon
  /// obstacles drawn in as occupied cells, so that its free cells are free of everything static;
  /// else null. Robots stay on its region kFloorRegion (the largest).
  const map::InflatedGrid* floor() const { return floor_.get(); }
  static constexpr int kFloorRegion = 0;
  /// With a floor map: distances through its free space on the robots' region (cells of
  /// kFloorDistanceCellMm, three of a 40 mm map's); else null.
  const map::FloorDistances* floor_distances() const { return floor_distances_.get(); }
  static constexpr double kFloorDistanceCellMm = 120.0;
  /// Without a floor map always; with one, p lies on a free cell of the robots' region.
  bool on_floor(const Vec2& p) const { return !floor_ || floor_->region_of(p) == kFloorRegion; }
  /// A path planner on the floor (scratch memory for one search at a time), returned to a pool
  /// when the handle goes: routers on several threads each take their own.
  struct PlannerReturn {
    const Workspace* owner;
    void operator()(map::GridPlanner* planner) const;
  };
  std::unique_ptr<map::GridPlanner, PlannerReturn> floor_planner() const;

  bool point_in_arena_free(const Vec2& p) const;
  bool segment_in_arena_free(const Vec2& a, const Vec2& b) const;
  bool point_clear_of(const Vec2& p, std::size_t j) const;
  bool segment_clear_of(const Vec2& a, const Vec2& b, std::size_t j) const;
  bool point_free(const Vec2& p) const;
  bool segment_free(const Vec2& a, const Vec2& b) const;
  /// Obstacles the segment comes closer to than the clearance, in index order.
  std::vector<std::size_t> blockers(const Vec2& a, const Vec2& b) const;
  /// Of the blockers, the one closest to a (ties: lowest index); -1 if none.
  int first_blocker(const Vec2& a, const Vec2& b) const;

  /// p strictly inside obstacle polygon j (un-expanded), or -1.
  int obstacle_containing(const Vec2& p) const;
  bool inside_arena(const Vec2& p) const;

  /// Nearest point of the free region's boundary to p (used for points that are not free).
  Vec2 project_to_free(const Vec2& p) const;
  /// p lies in the polygonal free region (closed).
  bool in_free_region(const Vec2& p) const;
  const std::vector<FreeRing>& free_rings() const { return rings_; }
  double free_area() const { return free_area_; }

 private:
  void build_floor(const ObstacleMap& map);

  double clearance_;
  BgPolygon arena_;
  BgLine arena_boundary_;
  bool arena_is_box_ = false;
  BgBox arena_free_box_;  ///< arena shrunk by the clearance (rectangle arenas only)
  std::vector<StaticObstacle> obstacles_;
  BgMulti free_region_;
  std::vector<FreeRing> rings_;
  double free_area_ = 0.0;
  std::shared_ptr<const map::InflatedGrid> floor_;
  std::shared_ptr<const map::FloorDistances> floor_distances_;
  mutable std::mutex planners_mutex_;
  mutable std::vector<std::unique_ptr<map::GridPlanner>> planners_;
};

/// Convex vertices of a polygonal set as graph nodes (interior on the right of each ring).
std::vector<GraphNode> convex_nodes(const BgMulti& shape);

}  // namespace swarm::planning::detail
