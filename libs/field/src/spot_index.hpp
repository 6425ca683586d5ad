#pragma once
// Bucket grid over scattered points for k-nearest-neighbour queries (private to swarm_field).
#include <Eigen/Core>
#include <utility>
#include <vector>

namespace swarm::field::detail {

class SpotIndex {
 public:
  explicit SpotIndex(const std::vector<Eigen::Vector2d>& points);
  /// The k nearest points to p as (squared distance, index), nearest first, skipping points closer
  /// than exclusion_radius to excluded_centre (exclusion_radius < 0: skip none). `out` is reused.
  void k_nearest(const Eigen::Vector2d& p, int k, const Eigen::Vector2d& excluded_centre,
                 double exclusion_radius, std::vector<std::pair<double, int>>& out) const;

 private:
  const std::vector<Eigen::Vector2d>& points_;
  double min_x_ = 0.0, min_y_ = 0.0, cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<int> cell_start_;  // CSR layout: points of cell c are order_[cell_start_[c] ..]
  std::vector<int> order_;
};

}  // namespace swarm::field::detail
