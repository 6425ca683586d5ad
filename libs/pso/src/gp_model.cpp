#include "swarm/pso/gp_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarm::pso {
namespace {

// Added to a pivot that rounding drove to zero or below (two samples at one spot with tiny
// noise): keeps the factor defined; the model then treats them as one noisier sample.
constexpr double kMinPivot = 1e-9;
constexpr double kSqrt5 = 2.23606797749979;

bool is_refit_point(int n) {
  if (n <= 8) return true;
  return n <= GpModel::kLastRefit && (n & (n - 1)) == 0;
}

double matern52(double r, double length, double signal_var) {
  const double s = kSqrt5 * r / length;
  return signal_var * (1.0 + s + s * s / 3.0) * std::exp(-s);
}

double dot(const double* a, const double* b, int n) {
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

void GpModel::reset(const Box& box, const GpSettings& settings) {
  box_ = box;
  settings_ = settings;
  hyper_ = GpHyper{};
  // Grid nodes centred in the box, at most grid_step_mm apart, the box's edges included.
  const double step = settings.grid_step_mm;
  const Eigen::Vector2d size = box.hi - box.lo;
  const int nx = std::max(2, static_cast<int>(std::ceil(size.x() / step)) + 1);
  const int ny = std::max(2, static_cast<int>(std::ceil(size.y() / step)) + 1);
  grid_.clear();
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      grid_.emplace_back(box.lo.x() + size.x() * i / (nx - 1),
                         box.lo.y() + size.y() * j / (ny - 1));
    }
  }
  xs_.clear();
  ys_.clear();
  l_.clear();
  z_.clear();
  v_.clear();
  mu_.assign(grid_.size(), 0.0);
  var_.assign(grid_.size(), hyper_.signal_var);
  alpha_size_ = -1;
}

double GpModel::kernel(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return matern52((a - b).norm(), hyper_.length_mm, hyper_.signal_var);
}

void GpModel::add(const Eigen::Vector2d& p, double rssi_dbm) {
  xs_.push_back(p);
  ys_.push_back(rssi_dbm);
  alpha_size_ = -1;
  if (is_refit_point(size())) {
    refit();
  } else {
    append_row(size() - 1);
  }
}

void GpModel::append_row(int i) {
  const double noise = hyper_.noise_var;
  const Eigen::Vector2d& xi = xs_[i];
  const std::size_t start = l_.size();
  l_.resize(start + static_cast<std::size_t>(i) + 1);
  double* li = &l_[start];
  double sum_sq = 0.0;
  for (int j = 0; j < i; ++j) {
    const double lij = (kernel(xi, xs_[j]) - dot(li, row(j), j)) / row(j)[j];
    li[j] = lij;
    sum_sq += lij * lij;
  }
  const double pivot = hyper_.signal_var + noise - sum_sq;
  const double lii = std::sqrt(std::max(pivot, kMinPivot));
  li[i] = lii;
  const double zi = (ys_[i] - hyper_.mean - dot(li, z_.data(), i)) / lii;
  z_.push_back(zi);

  // The new row of V = L^-1 K(X, grid), then the posterior on the grid.
  const int g_count = grid_size();
  scratch_.resize(static_cast<std::size_t>(g_count));
  double* vr = scratch_.data();
  for (int g = 0; g < g_count; ++g) vr[g] = kernel(xi, grid_[g]);
  for (int j = 0; j < i; ++j) {
    const double lij = li[j];
    const double* vj = &v_[static_cast<std::size_t>(j) * g_count];
    for (int g = 0; g < g_count; ++g) vr[g] -= lij * vj[g];
  }
  for (int g = 0; g < g_count; ++g) {
    vr[g] /= lii;
    var_[g] = std::max(var_[g] - vr[g] * vr[g], 0.0);
    mu_[g] += vr[g] * zi;
  }
  v_.insert(v_.end(), vr, vr + g_count);
}

void GpModel::rebuild() {
  l_.clear();
  z_.clear();
  v_.clear();
  mu_.assign(grid_.size(), hyper_.mean);
  var_.assign(grid_.size(), hyper_.signal_var);
  alpha_size_ = -1;
  for (int i = 0; i < size(); ++i) append_row(i);
}

double GpModel::log_marginal_likelihood(const std::vector<int>& idx, const GpHyper& h) const {
  const int n = static_cast<int>(idx.size());
  Eigen::MatrixXd k(n, n);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b <= a; ++b) {
      k(a, b) = matern52((xs_[idx[a]] - xs_[idx[b]]).norm(), h.length_mm, h.signal_var);
    }
    k(a, a) += h.noise_var;
  }
  Eigen::VectorXd r(n);
  for (int a = 0; a < n; ++a) r[a] = ys_[idx[a]] - h.mean;
  double q = 0.0;
  const double log_det = cholesky_solve(k, r, q);
  return -0.5 * q - log_det - 0.5 * n * std::log(2.0 * M_PI);
}

double GpModel::cholesky_solve(Eigen::MatrixXd& k, const Eigen::VectorXd& r, double& q) {
  // In place on the lower triangle, with the same pivot floor as append_row(); returns
  // log det(L) and q = |L^-1 r|^2.
  const int n = static_cast<int>(k.rows());
  for (int j = 0; j < n; ++j) {
    double d = k(j, j);
    for (int m = 0; m < j; ++m) d -= k(j, m) * k(j, m);
    k(j, j) = std::sqrt(std::max(d, kMinPivot));
    for (int a = j + 1; a < n; ++a) {
      double s = k(a, j);
      for (int m = 0; m < j; ++m) s -= k(a, m) * k(j, m);
      k(a, j) = s / k(j, j);
    }
  }
  double log_det = 0.0;
  q = 0.0;
  Eigen::VectorXd w = r;
  for (int a = 0; a < n; ++a) {
    double s = w[a];
    for (int m = 0; m < a; ++m) s -= k(a, m) * w[m];
    w[a] = s / k(a, a);
    q += w[a] * w[a];
    log_det += std::log(k(a, a));
  }
  return log_det;
}

void GpModel::refit() {
  const int n = size();
  std::vector<int> idx;
  const int m = std::min(n, kFitSamples);
  for (int a = 0; a < m; ++a) idx.push_back(static_cast<int>(static_cast<long long>(a) * n / m));
  double mean = 0.0, sq = 0.0;
  for (int a : idx) mean += ys_[a];
  mean /= m;
  for (int a : idx) sq += (ys_[a] - mean) * (ys_[a] - mean);
  const double sample_var = std::max(sq / m, 1.0);
  const double noise_floor = settings_.noise_min_db * settings_.noise_min_db;
  GpHyper best{std::sqrt(settings_.length_min_mm * settings_.length_max_mm), sample_var,
               std::max(0.01 * sample_var, noise_floor), mean};
  if (n >= 5) {
    // Grid search over length scale (log-spaced in the allowed range) and noise fraction eta;
    // the signal variance is profiled out: K = s (C + eta I) has the optimum s = q / m, with
    // q = r^T (C + eta I)^-1 r, so each pair costs one Cholesky of the correlation matrix.
    constexpr int kLengths = 7;
    Eigen::VectorXd r(m);
    for (int a = 0; a < m; ++a) r[a] = ys_[idx[a]] - mean;
    double best_lml = -std::numeric_limits<double>::infinity();
    Eigen::MatrixXd c(m, m), work(m, m);
    for (int a = 0; a < kLengths; ++a) {
      const double t = static_cast<double>(a) / (kLengths - 1);
      const double length =
          settings_.length_min_mm * std::pow(settings_.length_max_mm / settings_.length_min_mm, t);
      for (int i = 0; i < m; ++i) {
        for (int j = 0; j <= i; ++j)
          c(i, j) = matern52((xs_[idx[i]] - xs_[idx[j]]).norm(), length, 1.0);
      }
      for (double eta : {0.003, 0.03, 0.15}) {
        work = c;
        for (int i = 0; i < m; ++i) work(i, i) += eta;
        double q = 0.0;
        const double log_det = cholesky_solve(work, r, q);
        const double sf2 = std::max(q / m, 1e-6);
        const double lml = -0.5 * m * std::log(sf2) - log_det;
        if (lml > best_lml) {
          best_lml = lml;
          best = GpHyper{length, sf2, std::max(eta * sf2, noise_floor), mean};
        }
      }
    }
  }
  hyper_ = best;
  rebuild();
}

void GpModel::update_weights() const {
  if (alpha_size_ == size()) return;
  const int n = size();
  alpha_.assign(z_.begin(), z_.end());
  // Back substitution with L^T, reading L by rows.
  for (int j = n - 1; j >= 0; --j) {
    const double* lj = row(j);
    alpha_[j] /= lj[j];
    const double aj = alpha_[j];
    for (int i = 0; i < j; ++i) alpha_[i] -= lj[i] * aj;
  }
  alpha_size_ = n;
}

double GpModel::mean_at(const Eigen::Vector2d& p) const {
  update_weights();
  double s = hyper_.mean;
  for (int j = 0; j < size(); ++j) s += kernel(p, xs_[j]) * alpha_[j];
  return s;
}

double GpModel::var_at(const Eigen::Vector2d& p) const {
  const int n = size();
  std::vector<double> w(static_cast<std::size_t>(n));
  double sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double* li = row(i);
    const double wi = (kernel(p, xs_[i]) - dot(li, w.data(), i)) / li[i];
    w[i] = wi;
    sum_sq += wi * wi;
  }
  return std::max(hyper_.signal_var - sum_sq, 0.0);
}

Eigen::Vector2d GpModel::mean_argmax() const {
  int best_g = 0;
  for (int g = 1; g < grid_size(); ++g) {
    if (mu_[g] > mu_[best_g]) best_g = g;
  }
  Eigen::Vector2d p = grid_[best_g];
  double best = mean_at(p);
  double step = settings_.grid_step_mm / 2.0;
  static const Eigen::Vector2d kDirections[8] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                                 {1, 1}, {-1, 1}, {1, -1}, {-1, -1}};
  for (int round = 0; round < 100 && step > 10.0; ++round) {
    Eigen::Vector2d next = p;
    for (const auto& d : kDirections) {
      const Eigen::Vector2d q = (p + step * d).cwiseMax(box_.lo).cwiseMin(box_.hi);
      const double value = mean_at(q);
      if (value > best) {
        best = value;
        next = q;
      }
    }
    if (next == p) {
      step /= 2.0;
    } else {
      p = next;
    }
  }
  return p;
}

}  // namespace swarm::pso
