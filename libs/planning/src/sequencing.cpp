// Dynamic obstacles, second step (paper section IV-B): if the planned paths keep 2R apart the
// robots move at once; otherwise one robot moves at a time while the others stand still as
// obstacles, each along the shortest path over the reduced visibility graph.
//
// Order: robot q goes before p when p's path passes within 2R of q's start (q must get out of the
// way), and after p when it passes within 2R of q's end (q would be in the way). Kahn's algorithm
// with the lowest index first; a cycle is broken at the robot with fewest unmet predecessors.
// A robot whose target is still blocked by robots in its turn goes to the nearest reachable point
// and gets a second turn after everyone else has moved (e.g. two robots swapping places).
#include <algorithm>
#include <cmath>
#include <queue>

#include "point_grid.hpp"
#include "stages.hpp"
#include "visibility.hpp"

namespace swarm::planning::detail {
namespace {

constexpr double kTol = Workspace::kToleranceMm;

bool near_point(const std::vector<Vec2>& path, const Vec2& c, double limit) {
  if (path.size() == 1) return (path.front() - c).norm() < limit;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (point_segment_distance(c, path[i], path[i + 1]) < limit) return true;
  }
  return false;
}

std::vector<std::size_t> move_order(const std::vector<std::vector<Vec2>>& paths, double limit) {
  const std::size_t n = paths.size();
  std::vector<std::vector<std::size_t>> after(n);  // after[q]: robots that must wait for q
  std::vector<int> waiting(n, 0);
  // Only starts and ends near p's path can be in its way: the grids find those.
  std::vector<Vec2> starts(n);
  std::vector<Vec2> ends(n);
  for (std::size_t q = 0; q < n; ++q) {
    starts[q] = paths[q].front();
    ends[q] = paths[q].back();
  }
  const PointGrid start_grid(starts, limit);
  const PointGrid end_grid(ends, limit);
  std::vector<std::size_t> near;
  for (std::size_t p = 0; p < n; ++p) {
    const Box box = bounds(paths[p], 0.0);
    const Vec2 lo(box.lo_x, box.lo_y);
    const Vec2 hi(box.hi_x, box.hi_y);
    start_grid.candidates(lo, hi, limit, near);
    for (std::size_t q : near) {
      if (q != p && near_point(paths[p], starts[q], limit)) {  // q's start is in p's way
        after[q].push_back(p);
        ++waiting[p];
      }
    }
    end_grid.candidates(lo, hi, limit, near);
    for (std::size_t q : near) {
      if (q != p && near_point(paths[p], ends[q], limit)) {  // q's end would be in p's way
        after[p].push_back(q);
        ++waiting[q];
      }
    }
  }
  std::vector<char> done(n, 0);
  std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> ready;
  for (std::size_t p = 0; p < n; ++p) {
    if (waiting[p] == 0) ready.push(p);
  }
  std::vector<std::size_t> order;
  while (order.size() < n) {
    if (ready.empty()) {  // a cycle: release the robot waiting for the fewest others
      std::size_t pick = n;
      for (std::size_t p = 0; p < n; ++p) {
        if (!done[p] && (pick == n || waiting[p] < waiting[pick])) pick = p;
      }
      waiting[pick] = 0;
      ready.push(pick);
    }
    const std::size_t p = ready.top();
    ready.pop();
    if (done[p]) continue;
    done[p] = 1;
    order.push_back(p);
    for (std::size_t q : after[p]) {
      if (!done[q] && --waiting[q] <= 0) ready.push(q);
    }
  }
  return order;
}

/// The largest t in [0, 1] at which a + t (b - a) keeps `clearance` from every disc centre, or a
/// negative number when no point of the segment does.
double last_clear_fraction(const Vec2& a, const Vec2& b, const std::vector<Vec2>& discs,
                           double clearance) {
  const Vec2 d = b - a;
  const double dd = d.squaredNorm();
  struct Span {
    double lo, hi;
  };
  std::vector<Span> spans;  // the t at which the point is closer than clearance to a disc
  for (const Vec2& c : discs) {
    const Vec2 f = a - c;
    const double bq = f.dot(d);
    const double cq = f.squaredNorm() - clearance * clearance;
    if (dd == 0.0) {
      if (cq < 0.0) spans.push_back({-1e300, 1e300});
      continue;
    }
    const double disc = bq * bq - dd * cq;
    if (disc <= 0.0) continue;
    const double root = std::sqrt(disc);
    spans.push_back({(-bq - root) / dd, (-bq + root) / dd});
  }
  double t = 1.0;
  for (bool moved = true; moved && t >= 0.0;) {
    moved = false;
    for (const Span& s : spans) {
      if (t > s.lo && t < s.hi) {
        t = s.lo;
        moved = true;
      }
    }
  }
  return t;
}

/// A blocked turn ends where the robot could get no farther, exactly 2R from a standing robot.
/// A robot stops only within its stop tolerance of a goal, so it may end a few mm closer, and the
/// next iteration would start closer than 2R. Back the stop off along the path until it keeps
/// 2R + gap (Algorithm 2's separation of end points) from every standing robot; gap 0 (the
/// paper) changes nothing.
void back_off_stop(std::vector<Vec2>& path, std::size_t turn_start, const std::vector<Vec2>& discs,
                   double clearance) {
  while (path.size() > turn_start + 1) {
    const Vec2 a = path[path.size() - 2];
    const Vec2 b = path.back();
    const double t = last_clear_fraction(a, b, discs, clearance);
    if (t >= 1.0) return;
    if (t > 0.0) {
      path.back() = a + t * (b - a);
      return;
    }
    path.pop_back();  // no clear point on this leg: back to its start
  }
}

/// One turn of robot p: drive its intended polyline from its current position, detouring around
/// the stationary robots; returns true if it reached the polyline's end.
bool drive_turn(const Workspace& ws, const Router& router, const std::vector<Vec2>& intended,
                bool escape_first, std::vector<Vec2>& path) {
  for (std::size_t i = 1; i < intended.size(); ++i) {
    const Vec2& v = intended[i];
    const bool last = i + 1 == intended.size();
    const Vec2 cur = path.back();
    if (i == 1 && escape_first) {  // leaving the clearance zone: only robots can block it
      if (router.blocking_disc(cur, v) < 0) append_path(path, {v});
      continue;
    }
    if (router.segment_free(cur, v)) {
      append_path(path, {v});
      continue;
    }
    if (!last) {
      if (!router.point_free(v)) continue;  // a boundary point occupied by a robot: bypass it
      if (auto detour = router.shortest_path(cur, v)) append_path(path, *detour);
      continue;
    }
    const Router::Reach reach = router.path_or_nearest(cur, v);
    append_path(path, reach.path);
    return reach.reached;
  }
  (void)ws;
  return intended.size() < 2 || (path.back() - intended.back()).norm() < 1e-9;
}

}  // namespace

void sequence_moves(const Workspace& ws, double robot_radius, double stop_gap,
                    const std::vector<char>& escape, SwarmMoves& plan) {
  const std::size_t n = plan.robots.size();
  const double two_r = 2.0 * robot_radius;
  const double limit = two_r - kTol;
  std::vector<std::vector<Vec2>> intended(n);
  std::vector<Box> boxes(n);
  for (std::size_t i = 0; i < n; ++i) {
    intended[i] = plan.robots[i].waypoints_mm;
    boxes[i] = bounds(intended[i], two_r);
  }

  bool conflict = false;
  for (std::size_t p = 0; p < n && !conflict; ++p) {
    for (std::size_t q = p + 1; q < n && !conflict; ++q) {
      if (!overlap(boxes[p], boxes[q])) continue;
      conflict = bg::distance(to_bg_line(intended[p]), to_bg_line(intended[q])) < limit;
    }
  }
  plan.turn_order.clear();
  if (!conflict) {
    plan.mode = MoveMode::kSimultaneous;
    for (std::size_t i = 0; i < n; ++i) {
      plan.turn_order.push_back(i);
      plan.robots[i].turn_ends = {plan.robots[i].waypoints_mm.size() - 1};
    }
    return;
  }

  plan.mode = MoveMode::kSequential;
  const std::vector<std::size_t> order = move_order(intended, limit);
  std::vector<Vec2> start(n);
  for (std::size_t i = 0; i < n; ++i) start[i] = intended[i].front();
  PointGrid position(start, two_r);  // where every robot stands between turns
  std::vector<char> blocked(n, 0);

  auto take_turn = [&](std::size_t p, const std::vector<Vec2>& goal_path, bool escape_first) {
    const Router router(ws, position, p, two_r);
    std::vector<Vec2>& path = plan.robots[p].waypoints_mm;
    const std::size_t turn_start = path.size() - 1;
    const bool reached = drive_turn(ws, router, goal_path, escape_first, path);
    if (!reached && stop_gap > 0.0) {
      std::vector<Vec2> others;
      for (std::size_t q = 0; q < n; ++q) {
        if (q != p) others.push_back(position.point(q));
      }
      back_off_stop(path, turn_start, others, two_r + stop_gap);
    }
    plan.robots[p].turn_ends.push_back(path.size() - 1);
    plan.turn_order.push_back(p);
    position.move(p, path.back());
    return reached;
  };

  for (std::size_t p : order) {
    plan.robots[p].waypoints_mm = {intended[p].front()};
    plan.robots[p].turn_ends.clear();
    blocked[p] = take_turn(p, intended[p], escape[p] != 0) ? 0 : 1;
  }
  for (std::size_t p : order) {
    if (!blocked[p]) continue;
    const std::vector<Vec2> rest = {position.point(p), intended[p].back()};
    blocked[p] = take_turn(p, rest, false) ? 0 : 1;
  }
  for (std::size_t p = 0; p < n; ++p) {
    if (!blocked[p]) continue;
    plan.robots[p].changes.push_back(
        {ChangeReason::kUnreachable, "end point " + point_text(intended[p].back()) +
                                         " blocked by other robots in both turns: stopped at " +
                                         point_text(position.point(p))});
  }
}

}  // namespace swarm::planning::detail
