#pragma once
// Boost.Geometry types used inside the library (callers only ever see Eigen vectors and Polygon).
// Boost.Geometry 1.74 trips GCC 12's -Wmaybe-uninitialized inside its envelope code (a false
// positive in the library's headers); silence it there only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>
#pragma GCC diagnostic pop

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <vector>

#include "swarm/planning/obstacle_map.hpp"

namespace swarm::planning::detail {

namespace bg = boost::geometry;
using Vec2 = Eigen::Vector2d;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint>;  // clockwise, closed: interior on the right
using BgMulti = bg::model::multi_polygon<BgPolygon>;
using BgBox = bg::model::box<BgPoint>;
using BgSegment = bg::model::segment<BgPoint>;
using BgLine = bg::model::linestring<BgPoint>;
using BgRing = BgPolygon::ring_type;

inline BgPoint to_bg(const Vec2& v) { return BgPoint(v.x(), v.y()); }
inline Vec2 to_vec(const BgPoint& p) { return Vec2(p.x(), p.y()); }

/// A Polygon (already validated) as a corrected Boost polygon.
BgPolygon to_bg_polygon(const Polygon& polygon);

/// Cross product z of (b - a) x (c - a): > 0 when c is left of a->b.
inline double cross(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// Closest point to p on segment a-b.
inline Vec2 closest_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return a;
  double s = (p - a).dot(d) / len2;
  s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
  return a + s * d;
}

inline double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  return (p - closest_on_segment(p, a, b)).norm();
}

/// A path's bounding box grown by a distance: two paths whose boxes do not overlap cannot come
/// closer than it (the quick reject before an exact polyline distance).
struct Box {
  double lo_x, lo_y, hi_x, hi_y;
};

inline Box bounds(const std::vector<Vec2>& pts, double grow) {
  Box b{1e300, 1e300, -1e300, -1e300};
  for (const auto& p : pts) {
    b.lo_x = std::min(b.lo_x, p.x());
    b.lo_y = std::min(b.lo_y, p.y());
    b.hi_x = std::max(b.hi_x, p.x());
    b.hi_y = std::max(b.hi_y, p.y());
  }
  b.lo_x -= grow;
  b.lo_y -= grow;
  b.hi_x += grow;
  b.hi_y += grow;
  return b;
}

inline bool overlap(const Box& a, const Box& b) {
  return a.lo_x <= b.hi_x && b.lo_x <= a.hi_x && a.lo_y <= b.hi_y && b.lo_y <= a.hi_y;
}

/// A polyline as a Boost.Geometry linestring; a single point (a robot that stays) becomes a
/// degenerate line of two equal points.
inline BgLine to_bg_line(const std::vector<Vec2>& pts) {
  BgLine line;
  for (const auto& p : pts) line.push_back(to_bg(p));
  if (line.size() == 1) line.push_back(line.front());
  return line;
}

/// Distance from p to the polyline (a single point's distance for one point, infinity for none).
inline double polyline_point_distance(const std::vector<Vec2>& line, const Vec2& p) {
  if (line.size() == 1) return (line[0] - p).norm();
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < line.size(); ++i) {
    d = std::min(d, point_segment_distance(p, line[i - 1], line[i]));
  }
  return d;
}

}  // namespace swarm::planning::detail
