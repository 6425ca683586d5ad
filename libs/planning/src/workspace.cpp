#include "workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "swarm/core/error.hpp"
#include "swarm/map/map_file.hpp"

namespace swarm::planning::detail {
namespace {

constexpr int kRoundPoints = 16;

/// Polygonal offset by `distance` (negative: inwards). Mitred corners first: edges exactly
/// `distance` out and one graph node per corner. Boost cuts corners sharper than the miter limit
/// with chords that dip inside the true offset, so the result is checked with `clear`, and where
/// it fails, round joins on a circle whose inscribed polygon keeps `distance` are used instead.
template <typename Clear>
BgMulti offset(const BgPolygon& shape, double distance, const Clear& clear) {
  namespace sb = bg::strategy::buffer;
  BgMulti mitred;
  bg::buffer(shape, mitred, sb::distance_symmetric<double>(distance), sb::side_straight(),
             sb::join_miter(Workspace::kMiterLimit), sb::end_flat(), sb::point_square());
  bool ok = true;
  auto check = [&](const BgRing& ring) {
    for (std::size_t k = 0; ok && k + 1 < ring.size(); ++k) ok = clear(ring[k], ring[k + 1]);
  };
  for (const auto& poly : mitred) {
    check(poly.outer());
    for (const auto& inner : poly.inners()) check(inner);
  }
  if (ok) return mitred;
  BgMulti round;
  const double circumscribed = distance / std::cos(M_PI / kRoundPoints);
  bg::buffer(shape, round, sb::distance_symmetric<double>(circumscribed), sb::side_straight(),
             sb::join_round(kRoundPoints), sb::end_round(kRoundPoints),
             sb::point_circle(kRoundPoints));
  return round;
}

std::vector<Vec2> distinct_points(const BgRing& ring) {
  std::vector<Vec2> pts;
  for (const auto& p : ring) {
    const Vec2 v = to_vec(p);
    if (!pts.empty() && (pts.back() - v).norm() < 1e-9) continue;
    pts.push_back(v);
  }
  while (pts.size() > 1 && (pts.front() - pts.back()).norm() < 1e-9) pts.pop_back();
  return pts;
}

FreeRing make_ring(const BgRing& ring) {
  FreeRing out;
  out.pts = distinct_points(ring);
  out.cum.assign(out.pts.size() + 1, 0.0);
  for (std::size_t k = 0; k < out.pts.size(); ++k) {
    out.cum[k + 1] = out.cum[k] + (out.pts[(k + 1) % out.pts.size()] - out.pts[k]).norm();
  }
  return out;
}

BgBox grown(BgBox box, double by) {
  box.min_corner().x(box.min_corner().x() - by);
  box.min_corner().y(box.min_corner().y() - by);
  box.max_corner().x(box.max_corner().x() + by);
  box.max_corner().y(box.max_corner().y() + by);
  return box;
}

/// Bounding box of a hole-free polygon (computed directly: Boost's envelope trips GCC's
/// uninitialised-use analysis).
BgBox envelope_of(const BgPolygon& shape) {
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (const auto& p : shape.outer()) {
    lo_x = std::min(lo_x, p.x());
    lo_y = std::min(lo_y, p.y());
    hi_x = std::max(hi_x, p.x());
    hi_y = std::max(hi_y, p.y());
  }
  return BgBox(BgPoint(lo_x, lo_y), BgPoint(hi_x, hi_y));
}

bool box_overlaps_segment_box(const BgBox& box, const Vec2& a, const Vec2& b) {
  return std::max(a.x(), b.x()) >= box.min_corner().x() &&
         std::min(a.x(), b.x()) <= box.max_corner().x() &&
         std::max(a.y(), b.y()) >= box.min_corner().y() &&
         std::min(a.y(), b.y()) <= box.max_corner().y();
}

}  // namespace

Vec2 FreeRing::point_at(double arc) const {
  const double p = perimeter();
  if (pts.empty()) return Vec2::Zero();
  if (p <= 0.0) return pts.front();
  arc = std::fmod(arc, p);
  if (arc < 0.0) arc += p;
  const std::size_t k = edge_at(arc);
  const double len = cum[k + 1] - cum[k];
  const Vec2& a = pts[k];
  const Vec2& b = pts[(k + 1) % pts.size()];
  if (len <= 0.0) return a;
  return a + (b - a) * ((arc - cum[k]) / len);
}

std::size_t FreeRing::edge_at(double arc) const {
  auto it = std::upper_bound(cum.begin(), cum.end(), arc);
  std::size_t k = it == cum.begin() ? 0 : static_cast<std::size_t>(it - cum.begin()) - 1;
  return std::min(k, pts.size() - 1);
}

std::vector<GraphNode> convex_nodes(const BgMulti& shape) {
  std::vector<GraphNode> nodes;
  auto add_ring = [&nodes](const BgRing& ring) {
    const auto pts = distinct_points(ring);
    const std::size_t n = pts.size();
    if (n < 3) return;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2& a = pts[(k + n - 1) % n];
      const Vec2& b = pts[(k + 1) % n];
      // Boost rings keep the interior on the right: a right turn is a convex corner, the only
      // kind a shortest path can bend around.
      if (cross(a, pts[k], b) < 0.0) nodes.push_back(GraphNode{pts[k], a, b});
    }
  };
  for (const auto& poly : shape) {
    add_ring(poly.outer());
    for (const auto& inner : poly.inners()) add_ring(inner);
  }
  return nodes;
}

Workspace::Workspace(const ObstacleMap& map, double clearance_mm) : clearance_(clearance_mm) {
  const std::string& source = map.source();
  arena_ = to_bg_polygon(map.arena());
  for (const auto& p : arena_.outer()) arena_boundary_.push_back(p);
  const double d = clearance_ + kNodeMarginMm;

  BgMulti eroded;
  const BgBox arena_box = envelope_of(arena_);
  arena_is_box_ = map.arena_is_rectangle();
  if (arena_is_box_) {
    arena_free_box_ = grown(arena_box, -clearance_);
    const BgBox inner = grown(arena_box, -d);
    if (inner.min_corner().x() < inner.max_corner().x() &&
        inner.min_corner().y() < inner.max_corner().y()) {
      BgPolygon p;
      bg::convert(inner, p);
      eroded.push_back(p);
    }
  } else {
    eroded = offset(arena_, -d, [this](const BgPoint& p, const BgPoint& q) {
      return bg::distance(BgSegment(p, q), arena_boundary_) >= clearance_;
    });
  }
  if (bg::area(eroded) <= 0.0) {
    throw_input_error(source, "arena",
                      "too small for the clearance of " + std::to_string(clearance_) + " mm");
  }

  BgMulti blocked;
  for (std::size_t j = 0; j < map.obstacles().size(); ++j) {
    StaticObstacle ob;
    ob.polygon = to_bg_polygon(map.obstacles()[j]);
    ob.reach_box = grown(envelope_of(ob.polygon), clearance_ + kToleranceMm);
    ob.expanded = offset(ob.polygon, d, [this, &ob](const BgPoint& p, const BgPoint& q) {
      return bg::distance(BgSegment(p, q), ob.polygon) >= clearance_;
    });
    for (const auto& poly : ob.expanded) {
      for (const auto& p : poly.outer()) {
        for (const auto& q : poly.outer()) {
          ob.diameter = std::max(ob.diameter, bg::distance(p, q));
        }
      }
    }
    BgMulti merged;
    bg::union_(blocked, ob.expanded, merged);
    blocked = std::move(merged);
    obstacles_.push_back(std::move(ob));
  }
  bg::difference(eroded, blocked, free_region_);
  free_area_ = bg::area(free_region_);
  if (!(free_area_ > 0.0)) {
    throw_input_error(source, "obstacles",
                      "the expanded obstacles leave no free space in the arena");
  }
  for (const auto& poly : free_region_) {
    rings_.push_back(make_ring(poly.outer()));
    for (const auto& inner : poly.inners()) rings_.push_back(make_ring(inner));
  }
  if (map.floor()) build_floor(map);
  for (auto& ob : obstacles_) {
    for (const auto& node : convex_nodes(ob.expanded)) {
      if (point_free(node.p)) ob.nodes.push_back(node);
    }
  }
}

void Workspace::build_floor(const ObstacleMap& map) {
  const map::MapFile& file = *map.floor();
  const map::OccupancyGrid& g = file.grid;
  std::vector<map::Cell> cells = g.cells();
  const double half = 0.5 * g.resolution_mm();
  // A cell not wholly inside the arena is a wall: every free cell then keeps the clearance from
  // the arena's edge as it does from the map's obstacles.
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Vec2 c = g.centre_of(g.cell_at_index(i));
    for (const Vec2& corner :
         {Vec2(-half, -half), Vec2(half, -half), Vec2(half, half), Vec2(-half, half)}) {
      if (!inside_arena(c + corner)) {
        cells[i] = map::Cell::kOccupied;
        break;
      }
    }
  }
  for (const auto& ob : obstacles_) {
    const BgBox box = envelope_of(ob.polygon);
    const auto lo = g.to_cell_units(Vec2(box.min_corner().x(), box.min_corner().y()));
    const auto hi = g.to_cell_units(Vec2(box.max_corner().x(), box.max_corner().y()));
    for (int row = std::max(0, static_cast<int>(std::floor(lo.y())));
         row <= std::min(g.height() - 1, static_cast<int>(std::floor(hi.y()))); ++row) {
      for (int col = std::max(0, static_cast<int>(std::floor(lo.x())));
           col <= std::min(g.width() - 1, static_cast<int>(std::floor(hi.x()))); ++col) {
        const Vec2 c = g.centre_of({col, row});
        const BgBox cell(to_bg(c - Vec2(half, half)), to_bg(c + Vec2(half, half)));
        if (bg::intersects(cell, ob.polygon)) cells[g.index({col, row})] = map::Cell::kOccupied;
      }
    }
  }
  map::OccupancyGrid drawn(g.width(), g.height(), g.resolution_mm(), g.origin_mm(),
                           std::move(cells));
  floor_ = std::make_shared<const map::InflatedGrid>(
      std::move(drawn), map::InflationOptions{clearance_, -1.0, file.unknown_is_free});
  if (floor_->region_count() == 0) {
    throw_input_error(file.yaml_path.string(), "",
                      "the map leaves no free floor for a robot centre kept " +
                          std::to_string(clearance_) + " mm from its obstacles");
  }
  floor_distances_ =
      std::make_shared<const map::FloorDistances>(*floor_, kFloorRegion, kFloorDistanceCellMm);
}

void Workspace::PlannerReturn::operator()(map::GridPlanner* planner) const {
  const std::lock_guard<std::mutex> lock(owner->planners_mutex_);
  owner->planners_.emplace_back(planner);
}

std::unique_ptr<map::GridPlanner, Workspace::PlannerReturn> Workspace::floor_planner() const {
  const std::lock_guard<std::mutex> lock(planners_mutex_);
  if (planners_.empty()) {
    return {new map::GridPlanner(*floor_), PlannerReturn{this}};
  }
  map::GridPlanner* planner = planners_.back().release();
  planners_.pop_back();
  return {planner, PlannerReturn{this}};
}

bool Workspace::inside_arena(const Vec2& p) const { return bg::covered_by(to_bg(p), arena_); }

bool Workspace::point_in_arena_free(const Vec2& p) const {
  if (!on_floor(p)) return false;
  if (arena_is_box_) {
    const double t = kToleranceMm;
    return p.x() >= arena_free_box_.min_corner().x() - t &&
           p.x() <= arena_free_box_.max_corner().x() + t &&
           p.y() >= arena_free_box_.min_corner().y() - t &&
           p.y() <= arena_free_box_.max_corner().y() + t;
  }
  return inside_arena(p) && bg::distance(to_bg(p), arena_boundary_) >= clearance_ - kToleranceMm;
}

bool Workspace::segment_in_arena_free(const Vec2& a, const Vec2& b) const {
  // Free cells along a segment are one connected run, so one end on the floor's region puts the
  // whole segment there.
  if (floor_ && (!on_floor(a) || !floor_->segment_free(a, b))) return false;
  if (arena_is_box_) return point_in_arena_free(a) && point_in_arena_free(b);  // convex
  // Never within the clearance of the boundary means never crossing it: one inside test decides.
  return bg::distance(BgSegment(to_bg(a), to_bg(b)), arena_boundary_) >=
             clearance_ - kToleranceMm &&
         inside_arena(0.5 * (a + b));
}

bool Workspace::point_clear_of(const Vec2& p, std::size_t j) const {
  const StaticObstacle& ob = obstacles_[j];
  if (!bg::covered_by(to_bg(p), ob.reach_box)) return true;
  return bg::distance(to_bg(p), ob.polygon) >= clearance_ - kToleranceMm;
}

bool Workspace::segment_clear_of(const Vec2& a, const Vec2& b, std::size_t j) const {
  const StaticObstacle& ob = obstacles_[j];
  if (!box_overlaps_segment_box(ob.reach_box, a, b)) return true;
  return bg::distance(BgSegment(to_bg(a), to_bg(b)), ob.polygon) >= clearance_ - kToleranceMm;
}

bool Workspace::point_free(const Vec2& p) const {
  if (!point_in_arena_free(p)) return false;
  for (std::size_t j = 0; j < obstacles_.size(); ++j) {
    if (!point_clear_of(p, j)) return false;
  }
  return true;
}

bool Workspace::segment_free(const Vec2& a, const Vec2& b) const {
  if (!segment_in_arena_free(a, b)) return false;
  for (std::size_t j = 0; j < obstacles_.size(); ++j) {
    if (!segment_clear_of(a, b, j)) return false;
  }
  return true;
}

std::vector<std::size_t> Workspace::blockers(const Vec2& a, const Vec2& b) const {
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < obstacles_.size(); ++j) {
    if (!segment_clear_of(a, b, j)) out.push_back(j);
  }
  return out;
}

int Workspace::first_blocker(const Vec2& a, const Vec2& b) const {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t j : blockers(a, b)) {
    const double dist = bg::distance(to_bg(a), obstacles_[j].polygon);
    if (dist < best_d) {
      best_d = dist;
      best = static_cast<int>(j);
    }
  }
  return best;
}

int Workspace::obstacle_containing(const Vec2& p) const {
  for (std::size_t j = 0; j < obstacles_.size(); ++j) {
    if (bg::within(to_bg(p), obstacles_[j].polygon)) return static_cast<int>(j);
  }
  return -1;
}

Vec2 Workspace::project_to_free(const Vec2& p) const {
  // On a floor map: the nearest free cell of the robots' region (its centre), which the drawn-in
  // arena and obstacles make free of everything static.
  if (floor_) {
    if (point_free(p)) return p;
    return floor_->nearest_in_region(p, kFloorRegion).value_or(p);
  }
  Vec2 best = p;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& ring : rings_) {
    const std::size_t n = ring.pts.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 q = closest_on_segment(p, ring.pts[k], ring.pts[(k + 1) % n]);
      const double dist = (q - p).squaredNorm();
      if (dist < best_d) {
        best_d = dist;
        best = q;
      }
    }
  }
  return best;
}

bool Workspace::in_free_region(const Vec2& p) const {
  return on_floor(p) && bg::covered_by(to_bg(p), free_region_);
}

}  // namespace swarm::planning::detail
