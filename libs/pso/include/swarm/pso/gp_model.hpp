#pragma once
// A Gaussian-process model of RSSI over the search box, for the surrogate variant: Matérn 5/2
// kernel, constant prior mean, Gaussian noise. Built sample by sample:
//   - add() appends one row to the Cholesky factor L of K + noise (O(n^2)), one row to
//     V = L^-1 K(X, grid) (O(n G)), and updates the posterior mean and variance on a fixed
//     candidate grid in O(G): no n x n refit per sample;
//   - the hyper-parameters (length scale, signal variance, noise, prior mean) are refitted by
//     maximizing the marginal likelihood over a small grid, only when the sample count reaches
//     the next refit point (8, 16, 32, ... up to kLastRefit samples); a refit rebuilds L and V.
// No randomness and a fixed order of operations: the same samples in the same order give the
// same model, bit for bit, which is how a snapshot is restored (the samples are replayed).
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "swarm/pso/params.hpp"
#include "swarm/pso/prefaulted_allocator.hpp"

namespace swarm::pso {

struct GpHyper {
  double length_mm = 1000.0;
  double signal_var = 1.0;  ///< dB^2
  double noise_var = 0.01;  ///< dB^2
  double mean = 0.0;        ///< dBm, the prior mean
};

struct GpSettings {
  double length_min_mm = 200.0;
  double length_max_mm = 3000.0;
  double noise_min_db = 0.1;    ///< the fitted noise standard deviation is at least this
  double grid_step_mm = 300.0;  ///< spacing of the candidate grid
};

class GpModel {
 public:
  /// Samples up to this count trigger refits; later ones only extend the factor (keeps the
  /// cost per sample bounded: a refit at n costs O(n^3)).
  static constexpr int kLastRefit = 256;
  /// A refit considers at most this many samples (evenly spaced in sample order).
  static constexpr int kFitSamples = 128;
  /// Samples the factor and V have room for from reset() on (more grow them as needed).
  static constexpr int kReservedSamples = 2048;

  /// Forgets every sample and lays the candidate grid over `box`.
  void reset(const Box& box, const GpSettings& settings);
  /// One reading `rssi_dbm` (higher is better) taken at `p`.
  void add(const Eigen::Vector2d& p, double rssi_dbm);
  /// `count` readings at once (an iteration's): the same model, bit for bit, as adding them one
  /// by one in this order, at a fraction of the cost (the factor and V are read once).
  void add(const Eigen::Vector2d* p, const double* rssi_dbm, int count);

  int size() const { return static_cast<int>(ys_.size()); }
  const GpHyper& hyper() const { return hyper_; }
  const std::vector<Eigen::Vector2d>& sample_positions() const { return xs_; }
  const std::vector<double>& sample_values() const { return ys_; }

  int grid_size() const { return static_cast<int>(grid_.size()); }
  const Eigen::Vector2d& grid_point(int g) const { return grid_[g]; }
  /// Posterior mean and variance at grid point g (kept current by add()).
  double grid_mean(int g) const { return mu_[g]; }
  double grid_var(int g) const { return var_[g]; }

  /// Posterior mean at any point, O(n) (after the first call per sample count, which solves
  /// for the weights in O(n^2)).
  double mean_at(const Eigen::Vector2d& p) const;
  /// mean_at(p) from k[j] = kernel(p, sample j) for every sample (kept by a caller that asks
  /// about the same points again and again): O(n) multiply-adds, no kernel evaluations.
  double mean_from_kernels(const double* k) const;
  /// mean_from_kernels(k[c]) into out[c] for `count` points, the same values at a fraction of
  /// the time (the sums of several points interleave).
  void means_from_kernels(const double* const* k, int count, double* out) const;
  /// Incremented by every refit: kernel values computed before it are stale.
  int generation() const { return generation_; }
  /// Posterior variance at any point, O(n^2).
  double var_at(const Eigen::Vector2d& p) const;
  /// The model's maximum: the best grid mean refined by a pattern search on the mean, within
  /// the box. Meaningful once size() > 0.
  Eigen::Vector2d mean_argmax() const;
  /// Posterior mean at sample i: its reading with the noise the model sees in it taken out,
  /// y_i - noise_var * alpha_i (the identity K alpha = y - noise_var alpha - mean), so O(1)
  /// after the weights.
  double sample_mean(int i) const;
  /// The sample with the highest posterior mean (-1 without samples): where the model, not one
  /// lucky reading, puts the strongest spot it has measured. O(n) after the weights.
  int best_sample() const;

  double kernel(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// Log marginal likelihood of the samples `idx` under `h` (for the fit and the tests).
  double log_marginal_likelihood(const std::vector<int>& idx, const GpHyper& h) const;

 private:
  void refit();
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  static double cholesky_solve(RowMatrix& k, const Eigen::VectorXd& r, double& q);
  void rebuild();
  /// Rows [first, first + count) of L, z and V, for samples already in xs_ and ys_.
  void append_rows(int first, int count);
  template <int B>
  void append_block(int first);
  template <int B>
  void append_v_rows(int first, double* const* li);
  static constexpr int kBlock = 8;
  const double* row(int i) const { return &l_[static_cast<std::size_t>(i) * (i + 1) / 2]; }
  void update_weights() const;

  Box box_;
  GpSettings settings_;
  GpHyper hyper_;
  std::vector<Eigen::Vector2d> grid_;
  std::vector<Eigen::Vector2d> xs_;
  std::vector<double> ys_;
  // L and V: several MB, mapped with their pages present (see prefaulted_allocator.hpp)
  std::vector<double, PrefaultedAllocator<double>> l_;  // L, lower triangle packed by rows
  std::vector<double> z_;                               // L^-1 (y - mean)
  std::vector<double, PrefaultedAllocator<double>> v_;  // V, n rows of grid_size() values
  std::vector<double> mu_, var_;
  mutable std::vector<double> alpha_;  // (K + noise)^-1 (y - mean), computed on demand
  mutable int alpha_size_ = -1;
  int generation_ = 0;
  std::vector<double> scratch_;
};

}  // namespace swarm::pso
