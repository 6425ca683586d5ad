#include "swarm/planning/boundary_walk.hpp"

#include <stdexcept>

#include "bg.hpp"

namespace swarm::planning {
namespace {

using Vec2 = Eigen::Vector2d;

/// A loop vertex is "passed" only when it lies more than this (mm of arc) inside a stretch, so a
/// vertex that coincides with a sample point is not driven to twice.
constexpr double kArcEps = 1e-9;

std::vector<double> vertex_arcs(const std::vector<Vec2>& loop) {
  std::vector<double> arcs(loop.size(), 0.0);
  for (std::size_t i = 1; i < loop.size(); ++i)
    arcs[i] = arcs[i - 1] + (loop[i] - loop[i - 1]).norm();
  return arcs;
}

void check(const LoopWalk& walk) {
  if (walk.loop.size() < 2 || walk.sample_points.empty() ||
      walk.sample_points.size() != walk.sample_arcs_mm.size()) {
    throw std::invalid_argument(
        "LoopWalk: a loop of 2 points or more and one arc per sample point");
  }
}

/// Loop vertices with arc strictly inside (from, to), in walking order (descending when backward).
void append_passed(const std::vector<Vec2>& loop, const std::vector<double>& arcs, double from,
                   double to, bool forward, std::vector<Vec2>& out) {
  if (forward) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      if (arcs[i] > from + kArcEps && arcs[i] < to - kArcEps) out.push_back(loop[i]);
    }
  } else {
    for (std::size_t i = loop.size(); i-- > 0;) {
      if (arcs[i] < from - kArcEps && arcs[i] > to + kArcEps) out.push_back(loop[i]);
    }
  }
}

}  // namespace

std::vector<std::vector<Vec2>> loop_legs(const LoopWalk& walk) {
  check(walk);
  const std::vector<double> arcs = vertex_arcs(walk.loop);
  const std::size_t n = walk.sample_points.size();
  std::vector<std::vector<Vec2>> legs(n + 1);
  for (std::size_t k = 1; k < n; ++k) {
    append_passed(walk.loop, arcs, walk.sample_arcs_mm[k - 1], walk.sample_arcs_mm[k], true,
                  legs[k]);
    legs[k].push_back(walk.sample_points[k]);
  }
  append_passed(walk.loop, arcs, walk.sample_arcs_mm[n - 1], arcs.back(), true, legs[n]);
  legs[n].push_back(walk.loop.back());
  return legs;
}

LeaveChoice leave_at_strongest(const LoopWalk& walk,
                               const std::vector<std::optional<double>>& readings_dbm) {
  check(walk);
  LeaveChoice choice;
  for (std::size_t k = 0; k < walk.sample_points.size() && k < readings_dbm.size(); ++k) {
    if (!readings_dbm[k]) continue;
    if (!choice.measured || *readings_dbm[k] > *readings_dbm[choice.sample]) choice.sample = k;
    choice.measured = true;
  }
  const double ahead = walk.sample_arcs_mm[choice.sample];
  const double length = walk.length_mm;
  choice.forward = ahead <= length - ahead;
  // The robot stands at loop.back(), one circuit round: forward it passes the loop's vertices
  // from the start again, backward those behind it.
  const std::vector<double> arcs = vertex_arcs(walk.loop);
  if (choice.forward) {
    append_passed(walk.loop, arcs, 0.0, ahead, true, choice.path);
  } else {
    append_passed(walk.loop, arcs, arcs.back(), ahead, false, choice.path);
  }
  choice.path.push_back(walk.sample_points[choice.sample]);
  return choice;
}

LoopWalk leave_points_clear_of(const LoopWalk& walk,
                               const std::vector<const std::vector<Vec2>*>& paths,
                               double clearance_mm) {
  check(walk);
  LoopWalk kept = walk;
  kept.sample_points.assign(1, walk.sample_points[0]);
  kept.sample_arcs_mm.assign(1, walk.sample_arcs_mm[0]);
  for (std::size_t k = 1; k < walk.sample_points.size(); ++k) {
    bool clear = true;
    for (const auto* path : paths) {
      clear =
          clear && detail::polyline_point_distance(*path, walk.sample_points[k]) >= clearance_mm;
    }
    if (!clear) continue;
    kept.sample_points.push_back(walk.sample_points[k]);
    kept.sample_arcs_mm.push_back(walk.sample_arcs_mm[k]);
  }
  return kept;
}

}  // namespace swarm::planning
