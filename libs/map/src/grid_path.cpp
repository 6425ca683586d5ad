#include "swarm/map/grid_path.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace swarm::map {
namespace {

struct OpenEntry {
  double f;
  double g;  ///< the g the entry was pushed with; a smaller g since makes it stale
  std::int32_t node;
  bool operator>(const OpenEntry& o) const { return f > o.f; }
};

/// Drops every vertex that a free straight segment can skip (greedy, from the start).
std::vector<Eigen::Vector2d> shortcut(const InflatedGrid& grid,
                                      const std::vector<Eigen::Vector2d>& path) {
  std::vector<Eigen::Vector2d> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !grid.segment_free(path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace

double path_length(const std::vector<Eigen::Vector2d>& points) {
  double length = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k) length += (points[k] - points[k - 1]).norm();
  return length;
}

GridPlanner::GridPlanner(const InflatedGrid& grid) : grid_(grid) {
  const std::size_t n = grid_.grid().cells().size();
  g_.resize(n);
  parent_.resize(n);
  stamp_.assign(n, 0);
  closed_.resize(n);
}

Eigen::Vector2d GridPlanner::position(std::int32_t node) const {
  if (node < 0) return start_;  // the exact start point, parent of the start cell
  return grid_.grid().centre_of(grid_.grid().cell_at_index(static_cast<std::size_t>(node)));
}

void GridPlanner::reset_scratch() {
  if (++generation_ == 0) {  // wrapped: every stamp could look current
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
}

std::optional<std::vector<Eigen::Vector2d>> GridPlanner::path(const Eigen::Vector2d& a_mm,
                                                              const Eigen::Vector2d& b_mm) {
  expansions_ = 0;
  const OccupancyGrid& grid = grid_.grid();
  const auto start_cell = grid.cell_of(a_mm);
  const auto goal_cell = grid.cell_of(b_mm);
  if (!start_cell || !goal_cell) return std::nullopt;
  const int region = grid_.region_of(*start_cell);
  if (region < 0 || grid_.region_of(*goal_cell) != region) return std::nullopt;
  if (*start_cell == *goal_cell || grid_.segment_free(a_mm, b_mm)) {
    return std::vector<Eigen::Vector2d>{a_mm, b_mm};
  }

  reset_scratch();
  start_ = a_mm;
  constexpr std::int32_t kStartPoint = -1;
  const auto start = static_cast<std::int32_t>(grid.index(*start_cell));
  const auto goal = static_cast<std::int32_t>(grid.index(*goal_cell));
  const Eigen::Vector2d goal_centre = grid.centre_of(*goal_cell);
  auto h = [&](const Eigen::Vector2d& p) { return (goal_centre - p).norm(); };
  auto touch = [&](std::size_t i) {
    if (!seen(i)) {
      stamp_[i] = generation_;
      g_[i] = std::numeric_limits<double>::infinity();
      parent_[i] = kStartPoint;
      closed_[i] = 0;
    }
  };

  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open;
  touch(static_cast<std::size_t>(start));
  g_[static_cast<std::size_t>(start)] = (grid.centre_of(*start_cell) - a_mm).norm();
  parent_[static_cast<std::size_t>(start)] = kStartPoint;
  open.push({g_[static_cast<std::size_t>(start)] + h(grid.centre_of(*start_cell)),
             g_[static_cast<std::size_t>(start)], start});

  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  bool reached = false;
  while (!open.empty()) {
    const OpenEntry top = open.top();
    open.pop();
    const auto s = static_cast<std::size_t>(top.node);
    if (closed_[s] || top.g > g_[s]) continue;  // stale entry
    const CellIndex sc = grid.cell_at_index(s);
    const Eigen::Vector2d sp = grid.centre_of(sc);
    // Lazy Theta*: the parent was assumed visible when s was reached; check it now, and if it
    // is not, take the best closed neighbour instead (one always exists: the one s came from).
    if (parent_[s] != kStartPoint || s != static_cast<std::size_t>(start)) {
      const Eigen::Vector2d pp = position(parent_[s]);
      if (!grid_.segment_free(pp, sp)) {
        double best = std::numeric_limits<double>::infinity();
        std::int32_t best_parent = parent_[s];
        for (int k = 0; k < 8; ++k) {
          const CellIndex n{sc.col + kDx[k], sc.row + kDy[k]};
          if (grid_.blocked(n)) continue;
          const std::size_t ni = grid.index(n);
          if (!seen(ni) || !closed_[ni]) continue;
          if (k >= 4 && (grid_.blocked({sc.col + kDx[k], sc.row}) ||
                         grid_.blocked({sc.col, sc.row + kDy[k]}))) {
            continue;
          }
          const double cand = g_[ni] + (grid.centre_of(n) - sp).norm();
          if (cand < best) {
            best = cand;
            best_parent = static_cast<std::int32_t>(ni);
          }
        }
        parent_[s] = best_parent;
        g_[s] = best;
      }
    }
    closed_[s] = 1;
    ++expansions_;
    if (top.node == goal) {
      reached = true;
      break;
    }
    const std::int32_t ps = parent_[s];
    const Eigen::Vector2d pp = position(ps);
    const double gp = ps == kStartPoint ? 0.0 : g_[static_cast<std::size_t>(ps)];
    for (int k = 0; k < 8; ++k) {
      const CellIndex n{sc.col + kDx[k], sc.row + kDy[k]};
      if (grid_.blocked(n)) continue;
      if (k >= 4 &&
          (grid_.blocked({sc.col + kDx[k], sc.row}) || grid_.blocked({sc.col, sc.row + kDy[k]}))) {
        continue;  // no cutting a blocked corner
      }
      const std::size_t ni = grid.index(n);
      touch(ni);
      if (closed_[ni]) continue;
      const Eigen::Vector2d np = grid.centre_of(n);
      const double cand = gp + (np - pp).norm();  // path 2: straight from s's parent
      if (cand < g_[ni]) {
        g_[ni] = cand;
        parent_[ni] = ps;
        open.push({cand + h(np), cand, static_cast<std::int32_t>(ni)});
      }
    }
  }
  if (!reached) return std::nullopt;  // cannot happen within one region; kept for safety

  std::vector<Eigen::Vector2d> reversed{b_mm, goal_centre};
  for (std::int32_t node = parent_[static_cast<std::size_t>(goal)];;
       node = parent_[static_cast<std::size_t>(node)]) {
    reversed.push_back(position(node));
    if (node == kStartPoint) break;
  }
  std::vector<Eigen::Vector2d> points(reversed.rbegin(), reversed.rend());
  return shortcut(grid_, points);
}

}  // namespace swarm::map
