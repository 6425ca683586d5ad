#pragma once
// Shortest paths for one moving robot among the static obstacles and (optionally) stationary
// robots, over a reduced visibility graph (nodes: convex vertices of the expanded boundaries;
// edges: collision-free segments tangent at both ends) searched with Boost.Graph's Dijkstra.
//
// The graph is built lazily: only the obstacles and robots the straight segment hits are in it
// at first; the shortest path found is checked against everything, and whatever it hits is added
// before searching again. A path that is shortest among a subset of the obstacles and collides
// with none of the others is shortest among all of them, so the result is the same as with the
// full graph at a fraction of the cost.
#include <optional>
#include <vector>

#include "point_grid.hpp"
#include "workspace.hpp"

namespace swarm::planning::detail {

class Router {
 public:
  /// Among the static obstacles only.
  explicit Router(const Workspace& workspace);
  /// Also among stationary robots: every centre in `robots` but `moving` (the robot planned
  /// for); a moving centre keeps disc_radius (2R) from each. `robots` must outlive the router.
  Router(const Workspace& workspace, const PointGrid& robots, std::size_t moving,
         double disc_radius);

  bool point_free(const Vec2& p) const;
  bool segment_free(const Vec2& a, const Vec2& b) const;
  /// Index (in `robots`) of the lowest-numbered robot the segment comes closer to than
  /// disc_radius, or -1.
  int blocking_disc(const Vec2& a, const Vec2& b) const;

  /// Shortest collision-free path a..b (both included), or nullopt when b is not reachable.
  std::optional<std::vector<Vec2>> shortest_path(const Vec2& a, const Vec2& b) const;

  struct Reach {
    std::vector<Vec2> path;  ///< from a; ends at b when reached
    bool reached = false;
  };
  /// shortest_path, or when b is unreachable a path to an approximately nearest reachable point:
  /// the best of the reachable graph nodes closest to b, each advanced straight toward b as far
  /// as it stays free.
  Reach path_or_nearest(const Vec2& a, const Vec2& b) const;

  /// The farthest point of segment a-b reachable from a along it (a itself if a is not free).
  Vec2 advance(const Vec2& a, const Vec2& b) const;

 private:
  struct Search {
    bool reached = false;
    std::vector<Vec2> path;
    std::vector<Vec2> reachable;  ///< graph nodes reachable from a (last round)
  };
  Search search(const Vec2& a, const Vec2& b) const;
  /// On a floor map: the grid search (Lazy Theta*) with the stationary robots stamped in, cut at
  /// the first leg that the exact tests refuse (the start may stand closer to a robot than the
  /// stamp's conservative margin).
  Reach floor_reach(const Vec2& a, const Vec2& b) const;

  const Workspace& ws_;
  const PointGrid* robots_ = nullptr;  ///< stationary robots (and the moving one), or none
  std::size_t moving_ = 0;
  double disc_radius_ = 0.0;
  std::vector<GraphNode> disc_template_;  ///< node offsets around a disc centre
  /// Scratch for blocking_disc's candidates (a router serves one thread).
  mutable std::vector<std::size_t> near_;
  /// The stationary robots stamped into the floor's cells (built at the first floor search).
  mutable std::vector<std::uint8_t> robot_cells_;
  mutable bool robot_cells_built_ = false;
};

}  // namespace swarm::planning::detail
