// The static stage (paper section IV-A): the step from x_i to x_{i+1} is checked against the
// expanded obstacles and, when it hits one, replaced by Strategy 1's random step or Strategy 2's
// Bug-1 circumnavigation; strategy "none" routes around obstacles instead.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "stages.hpp"
#include "swarm/planning/boundary_walk.hpp"
#include "visibility.hpp"

namespace swarm::planning::detail {
namespace {

constexpr double kArcEps = 1e-9;

std::string mm(double x) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(1);
  out << x;
  return out.str();
}

/// Points passed (vertices) and reached (end) walking `length` along ring from arc a0.
std::vector<Vec2> walk_ring(const FreeRing& ring, double a0, double length, bool forward) {
  std::vector<Vec2> out;
  const long n = static_cast<long>(ring.pts.size());
  const double p = ring.perimeter();
  auto unwrapped_arc = [&](long i) {
    const long m = ((i % n) + n) % n;
    const long wraps = (i - m) / n;
    return ring.cum[static_cast<std::size_t>(m)] + static_cast<double>(wraps) * p;
  };
  const long k0 = static_cast<long>(ring.edge_at(a0));
  if (forward) {
    const double a1 = a0 + length;
    for (long i = k0 + 1;; ++i) {
      const double arc = unwrapped_arc(i);
      if (arc >= a1 - kArcEps) break;
      if (arc > a0 + kArcEps) out.push_back(ring.pts[static_cast<std::size_t>(((i % n) + n) % n)]);
    }
    out.push_back(ring.point_at(a1));
  } else {
    const double a1 = a0 - length;
    for (long i = k0;; --i) {
      const double arc = unwrapped_arc(i);
      if (arc <= a1 + kArcEps) break;
      if (arc < a0 - kArcEps) out.push_back(ring.pts[static_cast<std::size_t>(((i % n) + n) % n)]);
    }
    out.push_back(ring.point_at(a1));
  }
  return out;
}

struct Exit {
  bool found = false;
  std::size_t ring = 0;
  double arc = 0.0;  ///< position of the exit point on the ring
  Vec2 point;
};

/// Where segment a-b first leaves the polygonal free region (a inside it).
Exit first_exit(const Workspace& ws, const Vec2& a, const Vec2& b) {
  struct Hit {
    double s;
    std::size_t ring;
    double arc;
    Vec2 p;
  };
  std::vector<Hit> hits;
  const BgSegment query(to_bg(a), to_bg(b));
  const double len = (b - a).norm();
  const auto& rings = ws.free_rings();
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const auto& ring = rings[r];
    const std::size_t n = ring.pts.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2& p0 = ring.pts[k];
      const Vec2& p1 = ring.pts[(k + 1) % n];
      std::vector<BgPoint> points;
      bg::intersection(query, BgSegment(to_bg(p0), to_bg(p1)), points);
      for (const auto& q : points) {
        const Vec2 v = to_vec(q);
        hits.push_back(
            Hit{len > 0 ? (v - a).norm() / len : 0.0, r, ring.cum[k] + (v - p0).norm(), v});
      }
    }
  }
  std::stable_sort(hits.begin(), hits.end(), [](const Hit& x, const Hit& y) { return x.s < y.s; });
  Exit exit;
  double prev = 0.0;
  for (std::size_t i = 0; i <= hits.size(); ++i) {
    const double next = i < hits.size() ? hits[i].s : 1.0;
    if (next - prev > 1e-12 && !ws.in_free_region(a + 0.5 * (prev + next) * (b - a))) {
      // The piece (prev, next) is outside: the exit is the hit at prev.
      for (std::size_t h = 0; h < hits.size(); ++h) {
        if (std::abs(hits[h].s - prev) <= 1e-12) {
          exit.found = true;
          exit.ring = hits[h].ring;
          exit.arc = hits[h].arc;
          exit.point = hits[h].p;
          return exit;
        }
      }
      return exit;
    }
    if (i < hits.size()) prev = hits[i].s;
  }
  return exit;
}

void random_step(const Workspace& ws, const PlanningOptions& o, const Vec2& s, const Vec2& t,
                 Rng& rng, RobotMove& plan) {
  plan.decision = StaticDecision::kStrategy1;
  const int j = ws.first_blocker(s, t);
  plan.hit_obstacle = j;
  // D_j of the expanded obstacle, so the step clears it with the robot's body; when only the wall
  // of a non-convex arena blocks, the step keeps the PSO's length.
  const double length = j >= 0 ? ws.obstacle(static_cast<std::size_t>(j)).diameter : (t - s).norm();
  for (int attempt = 1; attempt <= o.strategy1_max_tries; ++attempt) {
    const double angle = 2.0 * M_PI * uniform01(rng);
    const Vec2 e = s + length * Vec2(std::cos(angle), std::sin(angle));
    if (ws.segment_free(s, e)) {
      plan.strategy1_tries = attempt;
      plan.waypoints_mm.push_back(e);
      plan.changes.push_back({ChangeReason::kStrategy1RandomStep,
                              "step hit obstacle " + std::to_string(j) +
                                  ": random step of D_j = " + mm(length) + " mm after " +
                                  std::to_string(attempt) + " draw(s)"});
      return;
    }
  }
  plan.strategy1_tries = o.strategy1_max_tries;
  const Vec2 e = Router(ws).advance(s, t);
  append_path(plan.waypoints_mm, {e});
  plan.changes.push_back({ChangeReason::kStrategy1Fallback,
                          "no clear random step in " + std::to_string(o.strategy1_max_tries) +
                              " draws: stopped short of obstacle " + std::to_string(j) + " after " +
                              mm((e - s).norm()) + " mm of the original step"});
}

void bug1(const Workspace& ws, const PlanningOptions& o, const Vec2& s, const Vec2& t,
          const Sampler& sample, RobotMove& plan) {
  plan.decision = StaticDecision::kStrategy2;
  plan.hit_obstacle = ws.first_blocker(s, t);
  // A start in the thin margin between the exact clearance and the polygonal free region first
  // steps onto the region's boundary.
  Vec2 from = s;
  if (!ws.in_free_region(s)) {
    from = ws.project_to_free(s);
    append_path(plan.waypoints_mm, {from});
  }
  const Exit exit = first_exit(ws, from, t);
  if (!exit.found) {  // numerically ambiguous grazing: stop where the straight step stays free
    append_path(plan.waypoints_mm, {Router(ws).advance(from, t)});
    plan.decision = StaticDecision::kClear;
    return;
  }
  const FreeRing& ring = ws.free_rings()[exit.ring];
  const double perimeter = ring.perimeter();
  const double spacing = std::max(o.boundary_sample_spacing_mm, perimeter / o.boundary_max_samples);
  const auto count = static_cast<std::size_t>(std::max(1.0, std::ceil(perimeter / spacing - 1e-9)));
  LoopWalk walk;
  walk.loop = {exit.point};
  append_path(walk.loop, walk_ring(ring, exit.arc, perimeter, true));  // one full circuit
  walk.length_mm = perimeter;
  for (std::size_t k = 0; k < count; ++k) {
    const double arc = static_cast<double>(k) * spacing;
    walk.sample_points.push_back(ring.point_at(exit.arc + arc));
    walk.sample_arcs_mm.push_back(arc);
  }
  append_path(plan.waypoints_mm, {exit.point});
  // A start within 1e-9 mm of the exit point (a robot that left this obstacle here before) is
  // kept as the path's point: the loop starts exactly there, so the path ends with the loop.
  plan.walk_loop_start = plan.waypoints_mm.size() - 1;
  walk.loop.front() = plan.waypoints_mm.back();
  append_path(plan.waypoints_mm, walk.loop);
  std::ostringstream text;
  text << "step hit obstacle " << plan.hit_obstacle << ": circumnavigated " << mm(perimeter)
       << " mm sampling " << count << " points every " << mm(spacing) << " mm, ";
  if (!sample) {  // the robot measures on its walk and leaves at its own strongest reading
    for (std::size_t k = 0; k < count; ++k) {
      plan.boundary_samples.push_back({walk.sample_points[k],
                                       std::numeric_limits<double>::quiet_NaN(),
                                       walk.sample_arcs_mm[k]});
    }
    plan.leave_measured = true;
    plan.walk = std::move(walk);
    text << "leaving at the strongest reading measured on the walk";
    plan.changes.push_back({ChangeReason::kStrategy2BoundaryMax, text.str()});
    return;
  }
  std::vector<std::optional<double>> readings;
  for (std::size_t k = 0; k < count; ++k) {
    const double value = sample(walk.sample_points[k]);
    plan.boundary_samples.push_back({walk.sample_points[k], value, walk.sample_arcs_mm[k]});
    readings.emplace_back(value);
  }
  const LeaveChoice leave = leave_at_strongest(walk, readings);
  const double ahead = walk.sample_arcs_mm[leave.sample];
  append_path(plan.waypoints_mm, leave.path);
  plan.waypoints_mm.back() = walk.sample_points[leave.sample];  // exactly the sample point
  plan.final_value_dbm = plan.boundary_samples[leave.sample].value_dbm;
  plan.walk = std::move(walk);
  text << "strongest " << plan.boundary_samples[leave.sample].value_dbm << " dBm reached "
       << (leave.forward ? "forward" : "backward") << " ("
       << mm(leave.forward ? ahead : perimeter - ahead) << " mm)";
  plan.changes.push_back({ChangeReason::kStrategy2BoundaryMax, text.str()});
}

}  // namespace

std::string point_text(const Vec2& p) { return "(" + mm(p.x()) + ", " + mm(p.y()) + ")"; }

void append_path(std::vector<Vec2>& path, const std::vector<Vec2>& pts) {
  for (const auto& p : pts) {
    if (!path.empty() && (path.back() - p).norm() < 1e-9) continue;
    path.push_back(p);
  }
}

void plan_static_stage(const Workspace& ws, const PlanningOptions& o, const Vec2& start,
                       const Vec2& requested, const Sampler& sample, Rng& rng, RobotMove& plan) {
  Vec2 target = requested;
  if (!ws.point_in_arena_free(target)) {
    target = ws.project_to_free(target);
    plan.changes.push_back(
        {ChangeReason::kClampedToArena, "target " + point_text(requested) +
                                            " is outside the arena less the clearance: moved to " +
                                            point_text(target)});
  }
  if (ws.segment_free(start, target)) {
    append_path(plan.waypoints_mm, {target});
    return;
  }
  switch (o.strategy) {
    case StaticStrategy::kStrategy1:
      random_step(ws, o, start, target, rng, plan);
      return;
    case StaticStrategy::kStrategy2:
      bug1(ws, o, start, target, sample, plan);
      return;
    case StaticStrategy::kNone:
      break;
  }
  plan.decision = StaticDecision::kRouted;
  plan.hit_obstacle = ws.first_blocker(start, target);
  if (!ws.point_free(target)) {
    const Vec2 moved = ws.project_to_free(target);
    plan.changes.push_back(
        {ChangeReason::kTargetInObstacle, "target " + point_text(target) +
                                              " is within the clearance of an obstacle: moved to " +
                                              point_text(moved)});
    target = moved;
  }
  const Router router(ws);
  Router::Reach reach = router.path_or_nearest(start, target);
  append_path(plan.waypoints_mm, reach.path);
  if (!reach.reached) {
    plan.changes.push_back(
        {ChangeReason::kUnreachable, "target " + point_text(target) +
                                         " is enclosed by obstacles: nearest reachable point " +
                                         point_text(plan.waypoints_mm.back())});
  }
}

}  // namespace swarm::planning::detail
