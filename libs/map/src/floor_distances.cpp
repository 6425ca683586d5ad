#include "swarm/map/floor_distances.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/two_bit_color_map.hpp>
#include <cmath>
#include <limits>

namespace swarm::map {

struct FloorDistances::Graph {
  using Type =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                            boost::property<boost::edge_weight_t, double>>;
  Type g;
};

FloorDistances::FloorDistances(const InflatedGrid& grid, int region, double cell_mm)
    : graph_(std::make_unique<Graph>()) {
  const OccupancyGrid& fine = grid.grid();
  const int f = std::max(1, static_cast<int>(std::lround(cell_mm / fine.resolution_mm())));
  cell_mm_ = f * fine.resolution_mm();
  origin_mm_ = fine.origin_mm();
  cols_ = (fine.width() + f - 1) / f;
  rows_ = (fine.height() + f - 1) / f;
  vertex_.assign(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_), -1);
  for (int row = 0; row < fine.height(); ++row) {
    for (int col = 0; col < fine.width(); ++col) {
      if (grid.region_of(CellIndex{col, row}) != region) continue;
      // Free; the free cells are numbered below, row by row.
      vertex_[static_cast<std::size_t>(row / f) * static_cast<std::size_t>(cols_) +
              static_cast<std::size_t>(col / f)] = 0;
    }
  }
  for (std::size_t c = 0; c < vertex_.size(); ++c) {
    if (vertex_[c] < 0) continue;
    vertex_[c] = static_cast<long>(cell_.size());
    cell_.push_back(static_cast<int>(c));
  }
  graph_->g = Graph::Type(cell_.size());
  auto free_at = [&](int col, int row) {
    return col >= 0 && row >= 0 && col < cols_ && row < rows_ &&
           vertex_[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) +
                   static_cast<std::size_t>(col)] >= 0;
  };
  auto vertex_at = [&](int col, int row) {
    return static_cast<std::size_t>(
        vertex_[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) +
                static_cast<std::size_t>(col)]);
  };
  // 16 neighbours: the 8 around and the knight's moves, each edge added once (from the lower
  // cell), a move only past free cells (the cells its segment crosses), so no way cuts a corner.
  // Knight's moves bring open-floor distances within 2.7 % of the straight line (octile: 8.3 %).
  struct Move {
    int dc, dr;
    std::vector<std::pair<int, int>> past;  ///< cells the move's segment crosses, besides its ends
  };
  const std::vector<Move> moves{{1, 0, {}},
                                {0, 1, {}},
                                {1, 1, {{1, 0}, {0, 1}}},
                                {-1, 1, {{-1, 0}, {0, 1}}},
                                {2, 1, {{1, 0}, {1, 1}}},
                                {1, 2, {{0, 1}, {1, 1}}},
                                {-1, 2, {{0, 1}, {-1, 1}}},
                                {-2, 1, {{-1, 0}, {-1, 1}}}};
  for (int row = 0; row < rows_; ++row) {
    for (int col = 0; col < cols_; ++col) {
      if (!free_at(col, row)) continue;
      const auto v = vertex_at(col, row);
      for (const Move& m : moves) {
        bool clear = free_at(col + m.dc, row + m.dr);
        for (const auto& [c, r] : m.past) clear = clear && free_at(col + c, row + r);
        if (!clear) continue;
        boost::add_edge(v, vertex_at(col + m.dc, row + m.dr), cell_mm_ * std::hypot(m.dc, m.dr),
                        graph_->g);
      }
    }
  }
}

FloorDistances::~FloorDistances() = default;

std::size_t FloorDistances::free_cells() const { return cell_.size(); }

long FloorDistances::vertex_of(const Eigen::Vector2d& p_mm) const {
  const Eigen::Vector2d q = (p_mm - origin_mm_) / cell_mm_;
  if (!(q.x() >= 0.0) || !(q.y() >= 0.0)) return -1;
  const auto col = static_cast<long>(q.x());
  const auto row = static_cast<long>(q.y());
  if (col >= cols_ || row >= rows_) return -1;
  return vertex_[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) +
                 static_cast<std::size_t>(col)];
}

Eigen::Vector2d FloorDistances::centre_of(long vertex) const {
  const int c = cell_[static_cast<std::size_t>(vertex)];
  return origin_mm_ + cell_mm_ * Eigen::Vector2d((c % cols_) + 0.5, (c / cols_) + 0.5);
}

std::vector<double> FloorDistances::from(const std::vector<Eigen::Vector2d>& sources,
                                         const std::vector<Eigen::Vector2d>& targets) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t n = cell_.size();
  std::vector<double> dist(n, kInf);
  // One start per coarse cell, at the distance of its nearest source from the cell's centre (the
  // mutable heap Dijkstra runs on holds each vertex once).
  std::vector<std::size_t> starts;
  for (const auto& s : sources) {
    const long v = vertex_of(s);
    if (v < 0) continue;
    const auto i = static_cast<std::size_t>(v);
    const double offset = (s - centre_of(v)).norm();
    if (dist[i] == kInf) starts.push_back(i);
    dist[i] = std::min(dist[i], offset);
  }
  std::vector<double> out(targets.size(), kInf);
  if (starts.empty()) return out;
  const auto index = boost::get(boost::vertex_index, graph_->g);
  boost::two_bit_color_map<decltype(index)> color(n, index);
  boost::dijkstra_shortest_paths_no_init(
      graph_->g, starts.begin(), starts.end(), boost::dummy_property_map(),
      boost::make_iterator_property_map(dist.begin(), index),
      boost::get(boost::edge_weight, graph_->g), index, std::less<double>(),
      boost::closed_plus<double>(kInf), 0.0, boost::default_dijkstra_visitor(), color);
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const long v = vertex_of(targets[t]);
    if (v < 0 || dist[static_cast<std::size_t>(v)] == kInf) continue;
    out[t] = dist[static_cast<std::size_t>(v)] + (targets[t] - centre_of(v)).norm();
  }
  return out;
}

}  // namespace swarm::map
