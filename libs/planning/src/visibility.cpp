#include "visibility.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <cmath>
#include <limits>
#include <numeric>

namespace swarm::planning::detail {
namespace {

constexpr int kDiscCorners = 8;

using Graph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                          boost::property<boost::edge_weight_t, double>>;

struct Node {
  Vec2 p;
  Vec2 prev;
  Vec2 next;
  bool tangent_test = false;  ///< start and goal connect in every direction
};

/// The line u->w is tangent to u's boundary at u: both ring neighbours lie on one side of it.
bool tangent_at(const Node& u, const Vec2& w) {
  if (!u.tangent_test) return true;
  const double s1 = cross(u.p, w, u.prev);
  const double s2 = cross(u.p, w, u.next);
  const double scale = (w - u.p).norm() * ((u.prev - u.p).norm() + (u.next - u.p).norm());
  return s1 * s2 >= -1e-12 * scale * scale;
}

}  // namespace

Router::Router(const Workspace& workspace) : ws_(workspace) {}

Router::Router(const Workspace& workspace, const PointGrid& robots, std::size_t moving,
               double disc_radius)
    : ws_(workspace), robots_(&robots), moving_(moving), disc_radius_(disc_radius) {
  // A circumscribed octagon around the disc (plus the node margin): its edges never cut the disc.
  const double rho = (disc_radius + Workspace::kNodeMarginMm) / std::cos(M_PI / kDiscCorners);
  std::vector<Vec2> corners;
  for (int k = 0; k < kDiscCorners; ++k) {
    const double angle = 2.0 * M_PI * k / kDiscCorners;
    corners.emplace_back(rho * std::cos(angle), rho * std::sin(angle));
  }
  for (int k = 0; k < kDiscCorners; ++k) {
    disc_template_.push_back(
        GraphNode{corners[static_cast<std::size_t>(k)],
                  corners[static_cast<std::size_t>((k + kDiscCorners - 1) % kDiscCorners)],
                  corners[static_cast<std::size_t>((k + 1) % kDiscCorners)]});
  }
}

int Router::blocking_disc(const Vec2& a, const Vec2& b) const {
  if (robots_ == nullptr) return -1;
  const double limit = disc_radius_ - Workspace::kToleranceMm;
  robots_->candidates(a, b, limit, near_);
  for (std::size_t k : near_) {
    if (k == moving_) continue;
    const Vec2& c = robots_->point(k);
    // Quick reject on the bounding box before the distance.
    if (c.x() < std::min(a.x(), b.x()) - limit || c.x() > std::max(a.x(), b.x()) + limit ||
        c.y() < std::min(a.y(), b.y()) - limit || c.y() > std::max(a.y(), b.y()) + limit) {
      continue;
    }
    if (point_segment_distance(c, a, b) < limit) return static_cast<int>(k);
  }
  return -1;
}

bool Router::point_free(const Vec2& p) const {
  return ws_.point_free(p) && blocking_disc(p, p) < 0;
}

bool Router::segment_free(const Vec2& a, const Vec2& b) const {
  return ws_.segment_free(a, b) && blocking_disc(a, b) < 0;
}

namespace {

/// The obstacles and robot discs one search takes into account: those that blocked the straight
/// line or a path of an earlier round. A search grows them until its path is clear of all, so a
/// graph holds the few obstacles near the way, not all of a large map.
class SearchScope {
 public:
  SearchScope(const Workspace& ws, const PointGrid* robots, std::size_t moving,
              const std::vector<GraphNode>& disc_template, double limit)
      : ws_(ws),
        robots_(robots),
        moving_(moving),
        disc_template_(disc_template),
        limit_(limit),
        use_obstacle_(ws.obstacle_count(), 0),
        use_disc_(robots != nullptr ? robots->size() : 0, 0) {}

  /// Takes in what blocks p->q; true when that added something.
  bool include_blockers(const Vec2& p, const Vec2& q) {
    bool added = false;
    for (std::size_t j : ws_.blockers(p, q)) {
      if (!use_obstacle_[j]) {
        use_obstacle_[j] = 1;
        added = true;
      }
    }
    if (robots_ == nullptr) return added;
    robots_->candidates(p, q, limit_, near_);
    for (std::size_t k : near_) {
      if (k != moving_ && !use_disc_[k] &&
          point_segment_distance(robots_->point(k), p, q) < limit_) {
        use_disc_[k] = 1;
        discs_in_scope_.push_back(k);
        added = true;
      }
    }
    return added;
  }

  /// The robots standing still: all but the moving one.
  std::size_t standing_count() const {
    return robots_ != nullptr && robots_->size() > 0 ? robots_->size() - 1 : 0;
  }

  /// The graph's nodes: start (0), goal (1), then the corners of the obstacles and discs in scope
  /// that no disc in scope covers (discs in index order).
  std::vector<Node> nodes(const Vec2& a, const Vec2& b) const {
    std::vector<Node> nodes{Node{a, a, a, false}, Node{b, b, b, false}};
    for (std::size_t j = 0; j < ws_.obstacle_count(); ++j) {
      if (!use_obstacle_[j]) continue;
      for (const auto& n : ws_.obstacle(j).nodes) {
        if (free_of_discs(n.p)) nodes.push_back(Node{n.p, n.prev, n.next, true});
      }
    }
    std::vector<std::size_t> discs = discs_in_scope_;
    std::sort(discs.begin(), discs.end());
    for (std::size_t k : discs) add_disc_nodes(k, a, b, nodes);
    return nodes;
  }

  bool edge_free(const Vec2& p, const Vec2& q) const {
    if (!ws_.segment_in_arena_free(p, q)) return false;
    for (std::size_t j = 0; j < ws_.obstacle_count(); ++j) {
      if (use_obstacle_[j] && !ws_.segment_clear_of(p, q, j)) return false;
    }
    for (std::size_t k : discs_in_scope_) {
      if (point_segment_distance(robots_->point(k), p, q) < limit_) return false;
    }
    return true;
  }

 private:
  bool free_of_discs(const Vec2& p) const {
    for (std::size_t k : discs_in_scope_) {
      if ((robots_->point(k) - p).norm() < limit_) return false;
    }
    return true;
  }

  void add_disc_nodes(std::size_t k, const Vec2& a, const Vec2& b, std::vector<Node>& nodes) const {
    const double rho = disc_template_.front().p.norm();
    const Vec2& centre = robots_->point(k);
    // A start or goal between the disc and its octagon (a robot parked exactly 2R away) would
    // see no octagon corner; the point pushed radially out onto the corner circle sees the two
    // nearest corners along chords that stay clear of the disc.
    for (const Vec2* end : {&a, &b}) {
      const Vec2 off = *end - centre;
      const double r = off.norm();
      if (r >= limit_ && r < rho) {
        const Vec2 p = centre + off * (rho * (1.0 + 1e-9) / r);
        if (free_of_discs(p) && ws_.point_free(p)) nodes.push_back(Node{p, p, p, false});
      }
    }
    for (const auto& t : disc_template_) {
      const Vec2 p = centre + t.p;
      if (!free_of_discs(p) || !ws_.point_free(p)) continue;
      nodes.push_back(Node{p, centre + t.prev, centre + t.next, true});
    }
  }

  const Workspace& ws_;
  const PointGrid* robots_;
  std::size_t moving_;
  const std::vector<GraphNode>& disc_template_;
  const double limit_;
  std::vector<char> use_obstacle_;
  std::vector<char> use_disc_;
  std::vector<std::size_t> discs_in_scope_;  ///< the k with use_disc_[k], in the order taken in
  std::vector<std::size_t> near_;            ///< scratch for the grid's candidates
};

/// Dijkstra from node 0 over the visibility graph of `nodes` (tangent, free edges).
struct ShortestPaths {
  std::vector<std::size_t> pred;
  std::vector<double> dist;
  bool reaches(std::size_t v) const { return dist[v] < std::numeric_limits<double>::max(); }
};

ShortestPaths shortest_paths(const std::vector<Node>& nodes, const SearchScope& scope) {
  Graph graph(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    for (std::size_t j = i + 1; j < nodes.size(); ++j) {
      if (!tangent_at(nodes[i], nodes[j].p) || !tangent_at(nodes[j], nodes[i].p)) continue;
      if (!scope.edge_free(nodes[i].p, nodes[j].p)) continue;
      boost::add_edge(i, j, (nodes[i].p - nodes[j].p).norm(), graph);
    }
  }
  ShortestPaths sp{std::vector<std::size_t>(nodes.size()), std::vector<double>(nodes.size())};
  const auto index = boost::get(boost::vertex_index, graph);
  boost::dijkstra_shortest_paths(
      graph, std::size_t{0},
      boost::predecessor_map(boost::make_iterator_property_map(sp.pred.begin(), index))
          .distance_map(boost::make_iterator_property_map(sp.dist.begin(), index)));
  return sp;
}

/// The path from node 0 to node 1 (reached).
std::vector<Vec2> path_to_goal(const std::vector<Node>& nodes, const ShortestPaths& sp) {
  std::vector<Vec2> path;
  for (std::size_t v = 1;; v = sp.pred[v]) {
    path.push_back(nodes[v].p);
    if (v == 0 || sp.pred[v] == v) break;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

Router::Search Router::search(const Vec2& a, const Vec2& b) const {
  SearchScope scope(ws_, robots_, moving_, disc_template_, disc_radius_ - Workspace::kToleranceMm);
  scope.include_blockers(a, b);
  Search result;
  const std::size_t max_rounds = ws_.obstacle_count() + scope.standing_count() + 2;
  for (std::size_t round = 0; round < max_rounds; ++round) {
    const auto nodes = scope.nodes(a, b);
    const auto sp = shortest_paths(nodes, scope);
    if (!sp.reaches(1)) {
      result.reached = false;
      for (std::size_t i = 2; i < nodes.size(); ++i) {
        if (sp.reaches(i)) result.reachable.push_back(nodes[i].p);
      }
      return result;
    }
    auto path = path_to_goal(nodes, sp);
    bool grew = false;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      grew = scope.include_blockers(path[i], path[i + 1]) || grew;
    }
    if (!grew) {
      result.reached = true;
      result.path = std::move(path);
      return result;
    }
  }
  // Every obstacle and robot is in the graph by now, so this is not reached; be safe anyway.
  result.reached = false;
  return result;
}

Router::Reach Router::floor_reach(const Vec2& a, const Vec2& b) const {
  const std::vector<std::uint8_t>* extra = nullptr;
  if (robots_ != nullptr) {
    if (!robot_cells_built_) {
      std::vector<Vec2> others;
      for (std::size_t k = 0; k < robots_->size(); ++k) {
        if (k != moving_) others.push_back(robots_->point(k));
      }
      ws_.floor()->stamp_discs(others, disc_radius_, robot_cells_);
      robot_cells_built_ = true;
    }
    extra = &robot_cells_;
  }
  const auto planner = ws_.floor_planner();
  map::GridPlanner::Reach found = planner->reach(a, b, extra);
  Reach out;
  out.path = {a};
  if (found.points.size() < 2) return out;  // a itself is blocked on the grid: stay
  for (std::size_t k = 1; k < found.points.size(); ++k) {
    const Vec2& from = out.path.back();
    const Vec2& to = found.points[k];
    if (segment_free(from, to)) {
      out.path.push_back(to);
      continue;
    }
    const Vec2 end = advance(from, to);
    if ((end - from).norm() > 0.0) out.path.push_back(end);
    return out;
  }
  out.reached = found.reached;
  return out;
}

std::optional<std::vector<Vec2>> Router::shortest_path(const Vec2& a, const Vec2& b) const {
  if (segment_free(a, b)) return std::vector<Vec2>{a, b};
  if (ws_.floor() != nullptr) {
    Reach r = floor_reach(a, b);
    if (!r.reached) return std::nullopt;
    return std::move(r.path);
  }
  Search s = search(a, b);
  if (!s.reached) return std::nullopt;
  return s.path;
}

Vec2 Router::advance(const Vec2& a, const Vec2& b) const {
  if (segment_free(a, b)) return b;
  if (!point_free(a)) return a;
  // A prefix of a free prefix is free, so the free length is found by bisection.
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (segment_free(a, a + mid * (b - a))) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return a + lo * (b - a);
}

Router::Reach Router::path_or_nearest(const Vec2& a, const Vec2& b) const {
  Reach out;
  if (segment_free(a, b)) {
    out.path = {a, b};
    out.reached = true;
    return out;
  }
  if (ws_.floor() != nullptr) return floor_reach(a, b);
  Search s = search(a, b);
  if (s.reached) {
    out.path = std::move(s.path);
    out.reached = true;
    return out;
  }
  // Candidates: the start and the reachable nodes nearest to the goal.
  std::vector<Vec2> candidates = s.reachable;
  std::stable_sort(candidates.begin(), candidates.end(), [&b](const Vec2& p, const Vec2& q) {
    return (p - b).squaredNorm() < (q - b).squaredNorm();
  });
  constexpr std::size_t kMaxCandidates = 6;
  if (candidates.size() > kMaxCandidates) candidates.resize(kMaxCandidates);

  out.path = {a};
  Vec2 best_end = advance(a, b);
  if ((best_end - a).norm() > 0.0) out.path.push_back(best_end);
  double best_gap = (best_end - b).norm();
  double best_length = (best_end - a).norm();
  for (const Vec2& c : candidates) {
    Search to_c = search(a, c);
    if (!to_c.reached && !segment_free(a, c)) continue;
    std::vector<Vec2> path = to_c.reached ? to_c.path : std::vector<Vec2>{a, c};
    const Vec2 end = advance(c, b);
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) length += (path[i + 1] - path[i]).norm();
    length += (end - c).norm();
    const double gap = (end - b).norm();
    // Prefer the closest end; among ends equally close (1 mm), the shorter drive.
    if (gap < best_gap - 1.0 || (gap < best_gap + 1.0 && length < best_length)) {
      if (end != c) path.push_back(end);
      out.path = std::move(path);
      best_gap = gap;
      best_length = length;
    }
  }
  out.reached = false;
  return out;
}

}  // namespace swarm::planning::detail
