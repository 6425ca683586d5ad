#include "swarm/pso/gp_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// R dot products a[r] . b over [0, n), each summed the same way: four partial sums (index mod
// 4), combined as (s0 + s2) + (s1 + s3), then the last n mod 4 terms in order. A product has the
// same bits whichever R it is computed with, which is what lets a block of samples give the same
// factor as the samples one by one; four sums in flight (two SSE2 packets) instead of one
// dependent chain.
template <int R>
void dots(const double* const* a, const double* b, int n, double* out) {
  const int head = n & ~3;
#if defined(__SSE2__)
  __m128d lo[R], hi[R];
  for (int r = 0; r < R; ++r) lo[r] = hi[r] = _mm_setzero_pd();
  for (int m = 0; m < head; m += 4) {
    const __m128d b0 = _mm_loadu_pd(b + m), b1 = _mm_loadu_pd(b + m + 2);
    for (int r = 0; r < R; ++r) {
      lo[r] = _mm_add_pd(lo[r], _mm_mul_pd(_mm_loadu_pd(a[r] + m), b0));
      hi[r] = _mm_add_pd(hi[r], _mm_mul_pd(_mm_loadu_pd(a[r] + m + 2), b1));
    }
  }
  for (int r = 0; r < R; ++r) {
    const __m128d s = _mm_add_pd(lo[r], hi[r]);  // (s0 + s2, s1 + s3)
    out[r] = _mm_cvtsd_f64(s) + _mm_cvtsd_f64(_mm_unpackhi_pd(s, s));
  }
#else
  for (int r = 0; r < R; ++r) {
    double s[4] = {0.0, 0.0, 0.0, 0.0};
    for (int m = 0; m < head; m += 4) {
      for (int k = 0; k < 4; ++k) s[k] += a[r][m + k] * b[m + k];
    }
    out[r] = (s[0] + s[2]) + (s[1] + s[3]);
  }
#endif
  for (int r = 0; r < R; ++r) {
    for (int m = head; m < n; ++m) out[r] += a[r][m] * b[m];
  }
}

double dot(const double* a, const double* b, int n) {
  double s;
  dots<1>(&a, b, n, &s);
  return s;
}

/// dots() of B vectors, at most four at a time (more would not fit the SSE registers).
template <int B>
void dots_grouped(const double* const* a, const double* b, int n, double* out) {
  if constexpr (B <= 4) {
    dots<B>(a, b, n, out);
  } else {
    dots<4>(a, b, n, out);
    dots<B - 4>(a + 4, b, n, out + 4);
  }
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
  // Room for kReservedSamples up front, its pages present (PrefaultedAllocator): growing L and V
  // by reallocation copied several MB, and faulted fresh pages in, again and again as a search
  // went on. An engine reused for many runs keeps the room.
  const auto reserved = static_cast<std::size_t>(kReservedSamples);
  l_.reserve(reserved * (reserved + 1) / 2);
  v_.reserve(reserved * grid_.size());
  for (auto* per_sample : {&ys_, &z_, &alpha_}) per_sample->reserve(reserved);
  xs_.reserve(reserved);
  mu_.assign(grid_.size(), 0.0);
  var_.assign(grid_.size(), hyper_.signal_var);
  alpha_size_ = -1;
}

double GpModel::kernel(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return matern52((a - b).norm(), hyper_.length_mm, hyper_.signal_var);
}

void GpModel::add(const Eigen::Vector2d& p, double rssi_dbm) { add(&p, &rssi_dbm, 1); }

void GpModel::add(const Eigen::Vector2d* p, const double* rssi_dbm, int count) {
  // Rows not yet in the factor: a refit rebuilds every row, so rows pending before one are
  // simply left to it (the same factor as appending them first and then rebuilding).
  int pending_from = size();
  for (int s = 0; s < count; ++s) {
    xs_.push_back(p[s]);
    ys_.push_back(rssi_dbm[s]);
    if (is_refit_point(size())) {
      refit();
      pending_from = size();
    }
  }
  alpha_size_ = -1;
  append_rows(pending_from, size() - pending_from);
}

void GpModel::append_rows(int first, int count) {
  // In blocks of up to kBlock rows: each old row of L and V is then read once per block instead
  // of once per sample (V alone is n x G doubles, several MB at 1000 samples).
  while (count > 0) {
    const int b = std::min(count, kBlock);
    switch (b) {
      case 1:
        append_block<1>(first);
        break;
      case 2:
        append_block<2>(first);
        break;
      case 3:
        append_block<3>(first);
        break;
      case 4:
        append_block<4>(first);
        break;
      case 5:
        append_block<5>(first);
        break;
      case 6:
        append_block<6>(first);
        break;
      case 7:
        append_block<7>(first);
        break;
      default:
        append_block<8>(first);
        break;
    }
    first += b;
    count -= b;
  }
}

template <int B>
void GpModel::append_block(int first) {
  // Rows first .. first + B - 1 of L, z and V, with, for every entry, exactly the operations
  // (and their order) of appending the rows one by one: the results do not depend on how the
  // samples were grouped, which is what lets restore() replay a snapshot sample by sample.
  static_assert(B >= 1 && B <= kBlock, "block size");
  l_.resize(static_cast<std::size_t>(first + B) * (first + B + 1) / 2);
  double* li[B];
  for (int a = 0; a < B; ++a)
    li[a] = &l_[static_cast<std::size_t>(first + a) * (first + a + 1) / 2];
  // Columns of the old rows: the B dot products with each old row in one pass over it.
  for (int j = 0; j < first; ++j) {
    const double* rj = row(j);
    double s[B];
    dots_grouped<B>(li, rj, j, s);
    for (int a = 0; a < B; ++a) li[a][j] = (kernel(xs_[first + a], xs_[j]) - s[a]) / rj[j];
  }
  // The block's own columns, the diagonal and z, row by row.
  for (int a = 0; a < B; ++a) {
    const int i = first + a;
    for (int j = first; j < i; ++j) {
      li[a][j] = (kernel(xs_[i], xs_[j]) - dot(li[a], row(j), j)) / row(j)[j];
    }
    const double sum_sq = dot(li[a], li[a], i);
    const double pivot = hyper_.signal_var + hyper_.noise_var - sum_sq;
    li[a][i] = std::sqrt(std::max(pivot, kMinPivot));
    z_.push_back((ys_[i] - hyper_.mean - dot(li[a], z_.data(), i)) / li[a][i]);
  }
  append_v_rows<B>(first, li);
}

template <int B>
void GpModel::append_v_rows(int first, double* const* li) {
  // The new rows of V = L^-1 K(X, grid), then the posterior on the grid. Per tile of the grid
  // (kept in the L1 cache with the B new rows' part of it), the old rows of V stream past once,
  // four at a time; per entry, the same subtractions in the same order as the one-row-at-a-time
  // recurrence out -= L(i, j) V(j), j ascending.
  using Span = Eigen::Map<Eigen::ArrayXd>;
  using ConstSpan = Eigen::Map<const Eigen::ArrayXd>;
  constexpr int kTile = 256;
  const int g_count = grid_size();
  const std::size_t stride = static_cast<std::size_t>(g_count);
  scratch_.resize(static_cast<std::size_t>(B) * stride);
  double* vr[B];
  for (int a = 0; a < B; ++a) vr[a] = &scratch_[a * stride];
  for (int a = 0; a < B; ++a) {
    for (int g = 0; g < g_count; ++g) vr[a][g] = kernel(xs_[first + a], grid_[g]);
  }
  for (int g0 = 0; g0 < g_count; g0 += kTile) {
    const Eigen::Index len = std::min(kTile, g_count - g0);
    const double* v = v_.data() + g0;
    int j = 0;
    for (; j + 4 <= first; j += 4) {
      const ConstSpan v0(v + j * stride, len), v1(v + (j + 1) * stride, len),
          v2(v + (j + 2) * stride, len), v3(v + (j + 3) * stride, len);
      for (int a = 0; a < B; ++a) {
        Span out(vr[a] + g0, len);
        const double* l = li[a] + j;
        out = out - l[0] * v0 - l[1] * v1 - l[2] * v2 - l[3] * v3;
      }
    }
    for (; j < first; ++j) {
      const ConstSpan vj(v + j * stride, len);
      for (int a = 0; a < B; ++a) {
        Span out(vr[a] + g0, len);
        out = out - li[a][j] * vj;
      }
    }
  }
  for (int a = 0; a < B; ++a) {
    double* out = vr[a];
    for (int j = first; j < first + a; ++j) {
      const double lij = li[a][j];
      const double* vj = vr[j - first];
      for (int c = 0; c < g_count; ++c) out[c] -= lij * vj[c];
    }
    const double lii = li[a][first + a];
    const double zi = z_[static_cast<std::size_t>(first + a)];
    for (int c = 0; c < g_count; ++c) {
      out[c] /= lii;
      var_[c] = std::max(var_[c] - out[c] * out[c], 0.0);
      mu_[c] += out[c] * zi;
    }
  }
  for (int a = 0; a < B; ++a) v_.insert(v_.end(), vr[a], vr[a] + g_count);
}

void GpModel::rebuild() {
  l_.clear();
  z_.clear();
  v_.clear();
  mu_.assign(grid_.size(), hyper_.mean);
  var_.assign(grid_.size(), hyper_.signal_var);
  alpha_size_ = -1;
  append_rows(0, size());
}

double GpModel::log_marginal_likelihood(const std::vector<int>& idx, const GpHyper& h) const {
  const int n = static_cast<int>(idx.size());
  RowMatrix k(n, n);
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

double GpModel::cholesky_solve(RowMatrix& k, const Eigen::VectorXd& r, double& q) {
  // In place on the lower triangle, with the same pivot floor as append_block(); returns
  // log det(L) and q = |L^-1 r|^2. Row-major, so every inner product runs along two rows; four
  // rows at a time, so four independent sums are in flight (each sum keeps its order).
  const int n = static_cast<int>(k.rows());
  for (int j = 0; j < n; ++j) {
    const double* rj = k.row(j).data();
    double d = rj[j];
    for (int m = 0; m < j; ++m) d -= rj[m] * rj[m];
    const double pivot = std::sqrt(std::max(d, kMinPivot));
    k(j, j) = pivot;
    int a = j + 1;
    for (; a + 4 <= n; a += 4) {
      const double *r0 = k.row(a).data(), *r1 = k.row(a + 1).data(), *r2 = k.row(a + 2).data(),
                   *r3 = k.row(a + 3).data();
      double s0 = r0[j], s1 = r1[j], s2 = r2[j], s3 = r3[j];
      for (int m = 0; m < j; ++m) {
        s0 -= r0[m] * rj[m];
        s1 -= r1[m] * rj[m];
        s2 -= r2[m] * rj[m];
        s3 -= r3[m] * rj[m];
      }
      k(a, j) = s0 / pivot;
      k(a + 1, j) = s1 / pivot;
      k(a + 2, j) = s2 / pivot;
      k(a + 3, j) = s3 / pivot;
    }
    for (; a < n; ++a) {
      const double* ra = k.row(a).data();
      double s = ra[j];
      for (int m = 0; m < j; ++m) s -= ra[m] * rj[m];
      k(a, j) = s / pivot;
    }
  }
  double log_det = 0.0;
  q = 0.0;
  Eigen::VectorXd w = r;
  for (int a = 0; a < n; ++a) {
    const double* ra = k.row(a).data();
    double s = w[a];
    for (int m = 0; m < a; ++m) s -= ra[m] * w[m];
    w[a] = s / ra[a];
    q += w[a] * w[a];
    log_det += std::log(ra[a]);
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
    RowMatrix distance(m, m), c(m, m), work(m, m);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j <= i; ++j) distance(i, j) = (xs_[idx[i]] - xs_[idx[j]]).norm();
    }
    for (int a = 0; a < kLengths; ++a) {
      const double t = static_cast<double>(a) / (kLengths - 1);
      const double length =
          settings_.length_min_mm * std::pow(settings_.length_max_mm / settings_.length_min_mm, t);
      for (int i = 0; i < m; ++i) {
        for (int j = 0; j <= i; ++j) c(i, j) = matern52(distance(i, j), length, 1.0);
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
  ++generation_;
  rebuild();
}

void GpModel::update_weights() const {
  if (alpha_size_ == size()) return;
  const int n = size();
  alpha_.assign(z_.begin(), z_.end());
  // Back substitution with L^T, reading L by rows; each row's update is one Eigen packet
  // expression (alpha and L are both double*, so the plain loop stayed scalar).
  for (int j = n - 1; j >= 0; --j) {
    const double* lj = row(j);
    alpha_[j] /= lj[j];
    const double aj = alpha_[j];
    Eigen::Map<Eigen::ArrayXd>(alpha_.data(), j) -= Eigen::Map<const Eigen::ArrayXd>(lj, j) * aj;
  }
  alpha_size_ = n;
}

double GpModel::mean_at(const Eigen::Vector2d& p) const {
  update_weights();
  double s = hyper_.mean;
  for (int j = 0; j < size(); ++j) s += kernel(p, xs_[j]) * alpha_[j];
  return s;
}

double GpModel::sample_mean(int i) const {
  update_weights();
  return ys_[static_cast<std::size_t>(i)] - hyper_.noise_var * alpha_[static_cast<std::size_t>(i)];
}

int GpModel::best_sample() const {
  update_weights();
  int best = -1;
  double best_mean = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < size(); ++i) {
    const double m = sample_mean(i);
    if (m > best_mean) {
      best_mean = m;
      best = i;
    }
  }
  return best;
}

double GpModel::mean_from_kernels(const double* k) const {
  update_weights();  // the same sum as mean_at(), term by term
  double s = hyper_.mean;
  for (int j = 0; j < size(); ++j) s += k[j] * alpha_[j];
  return s;
}

void GpModel::means_from_kernels(const double* const* k, int count, double* out) const {
  // Four points at a time: one sum alone waits on each addition, four interleave (each sum
  // keeps mean_from_kernels()'s terms and order, so the values are the same to the bit).
  update_weights();
  const int n = size();
  const double* w = alpha_.data();
  int c = 0;
  for (; c + 4 <= count; c += 4) {
    const double *k0 = k[c], *k1 = k[c + 1], *k2 = k[c + 2], *k3 = k[c + 3];
    double s0 = hyper_.mean, s1 = hyper_.mean, s2 = hyper_.mean, s3 = hyper_.mean;
    for (int j = 0; j < n; ++j) {
      s0 += k0[j] * w[j];
      s1 += k1[j] * w[j];
      s2 += k2[j] * w[j];
      s3 += k3[j] * w[j];
    }
    out[c] = s0;
    out[c + 1] = s1;
    out[c + 2] = s2;
    out[c + 3] = s3;
  }
  for (; c < count; ++c) out[c] = mean_from_kernels(k[c]);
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
