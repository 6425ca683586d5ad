#include "swarm/map/grid_path.hpp"

#include <cmath>
#include <limits>
#include <queue>

#include "traversal.hpp"

namespace swarm::map {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

struct OpenEntry {
  double f;
  double g;  ///< the g the entry was pushed with; a smaller g since makes it stale
  std::int32_t node;
  bool operator>(const OpenEntry& o) const { return f > o.f; }
};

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

bool GridPlanner::segment_clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return detail::segment_cells_clear(grid_.grid(), a, b,
                                     [this](CellIndex c) { return blocked(c); });
}

/// Drops every vertex that a free straight segment can skip (greedy, from the start).
std::vector<Eigen::Vector2d> GridPlanner::shortcut(const std::vector<Eigen::Vector2d>& path) const {
  std::vector<Eigen::Vector2d> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !segment_clear(path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

Eigen::Vector2d GridPlanner::position(std::int32_t node) const {
  if (node < 0) return start_;  // the exact start point, parent of the start cell
  return grid_.grid().centre_of(grid_.grid().cell_at_index(static_cast<std::size_t>(node)));
}

bool GridPlanner::diagonal_blocked(CellIndex c, int k) const {
  return k >= 4 && (blocked({c.col + kDx[k], c.row}) || blocked({c.col, c.row + kDy[k]}));
}

void GridPlanner::adopt_best_closed_neighbour(std::size_t s) {
  const OccupancyGrid& grid = grid_.grid();
  const CellIndex sc = grid.cell_at_index(s);
  const Eigen::Vector2d sp = grid.centre_of(sc);
  double best = std::numeric_limits<double>::infinity();
  std::int32_t best_parent = parent_[s];
  for (int k = 0; k < 8; ++k) {
    const CellIndex n{sc.col + kDx[k], sc.row + kDy[k]};
    if (blocked(n) || diagonal_blocked(sc, k)) continue;
    const std::size_t ni = grid.index(n);
    if (!seen(ni) || !closed_[ni]) continue;
    const double cand = g_[ni] + (grid.centre_of(n) - sp).norm();
    if (cand < best) {
      best = cand;
      best_parent = static_cast<std::int32_t>(ni);
    }
  }
  parent_[s] = best_parent;
  g_[s] = best;
}

std::vector<Eigen::Vector2d> GridPlanner::trace_back(std::int32_t end, bool reached,
                                                     const Eigen::Vector2d& b_mm) const {
  std::vector<Eigen::Vector2d> reversed;
  if (reached) reversed.push_back(b_mm);
  reversed.push_back(position(end));
  // The start cell's parent is the start point itself, so the chain always ends there.
  for (std::int32_t node = parent_[static_cast<std::size_t>(end)];;
       node = parent_[static_cast<std::size_t>(node)]) {
    reversed.push_back(position(node));
    if (node == kStartPoint) break;
  }
  return {reversed.rbegin(), reversed.rend()};
}

void GridPlanner::reset_scratch() {
  if (++generation_ == 0) {  // wrapped: every stamp could look current
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
}

std::optional<std::vector<Eigen::Vector2d>> GridPlanner::path(const Eigen::Vector2d& a_mm,
                                                              const Eigen::Vector2d& b_mm) {
  const int region = grid_.region_of(a_mm);
  if (region < 0 || grid_.region_of(b_mm) != region) {  // nothing connects them: no search
    expansions_ = 0;
    return std::nullopt;
  }
  Reach r = reach(a_mm, b_mm);
  if (!r.reached) return std::nullopt;
  return std::move(r.points);
}

GridPlanner::Reach GridPlanner::reach(const Eigen::Vector2d& a_mm, const Eigen::Vector2d& b_mm,
                                      const std::vector<std::uint8_t>* extra) {
  expansions_ = 0;
  extra_ = extra;
  const OccupancyGrid& grid = grid_.grid();
  Reach out;
  const auto start_cell = grid.cell_of(a_mm);
  if (!start_cell || blocked(*start_cell)) return out;
  const auto goal_cell = grid.cell_of(b_mm);
  const bool goal_open = goal_cell && !blocked(*goal_cell);
  if (goal_open && (*start_cell == *goal_cell || segment_clear(a_mm, b_mm))) {
    out.points = {a_mm, b_mm};
    out.reached = true;
    return out;
  }

  reset_scratch();
  start_ = a_mm;
  constexpr std::int32_t kNoGoal = -2;
  const auto start = static_cast<std::int32_t>(grid.index(*start_cell));
  const std::int32_t goal = goal_open ? static_cast<std::int32_t>(grid.index(*goal_cell)) : kNoGoal;
  // Toward the goal's centre, or toward b itself when b is blocked or off the grid (the search
  // then covers the region and keeps the cell nearest to b).
  const Eigen::Vector2d aim = goal_open ? grid.centre_of(*goal_cell) : b_mm;
  auto h = [&](const Eigen::Vector2d& p) { return (aim - p).norm(); };
  auto touch = [&](std::size_t i) {
    if (!seen(i)) {
      stamp_[i] = generation_;
      g_[i] = std::numeric_limits<double>::infinity();
      parent_[i] = kStartPoint;
      closed_[i] = 0;
    }
  };

  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open;
  const auto si = static_cast<std::size_t>(start);
  touch(si);
  g_[si] = (grid.centre_of(*start_cell) - a_mm).norm();
  parent_[si] = kStartPoint;
  open.push({g_[si] + h(grid.centre_of(*start_cell)), g_[si], start});

  bool reached = false;
  std::int32_t nearest = start;
  double nearest_d2 = (grid.centre_of(*start_cell) - b_mm).squaredNorm();
  while (!open.empty()) {
    const OpenEntry top = open.top();
    open.pop();
    const auto s = static_cast<std::size_t>(top.node);
    if (closed_[s] || top.g > g_[s]) continue;  // stale entry
    const CellIndex sc = grid.cell_at_index(s);
    const Eigen::Vector2d sp = grid.centre_of(sc);
    // Lazy Theta*: the parent was assumed visible when s was reached; check it now, and if it
    // is not, take the best closed neighbour instead (one always exists: the one s came from).
    if (s != si && !segment_clear(position(parent_[s]), sp)) adopt_best_closed_neighbour(s);
    closed_[s] = 1;
    ++expansions_;
    const double d2 = (sp - b_mm).squaredNorm();
    if (d2 < nearest_d2) {
      nearest_d2 = d2;
      nearest = top.node;
    }
    if (top.node == goal) {
      reached = true;
      break;
    }
    const std::int32_t ps = parent_[s];
    const Eigen::Vector2d pp = position(ps);
    const double gp = ps == kStartPoint ? 0.0 : g_[static_cast<std::size_t>(ps)];
    for (int k = 0; k < 8; ++k) {
      const CellIndex n{sc.col + kDx[k], sc.row + kDy[k]};
      if (blocked(n) || diagonal_blocked(sc, k)) continue;  // no cutting a blocked corner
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

  out.points = shortcut(trace_back(reached ? goal : nearest, reached, b_mm));
  out.reached = reached;
  return out;
}

}  // namespace swarm::map
