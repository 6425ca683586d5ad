// The Gaussian-process model of the surrogate variant: the incremental factor agrees with a full
// solve, the fit prefers the right length scale, the same samples give the same bits, added one
// by one or in batches.
#include "swarm/pso/gp_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "swarm/pso/random.hpp"

namespace swarm::pso {
namespace {

const Box kBox{{0.0, 0.0}, {5000.0, 4000.0}};

double smooth(const Eigen::Vector2d& p) {
  return -30.0 - (p - Eigen::Vector2d(3200, 1500)).norm() / 200.0 + std::sin(p.x() / 900.0);
}

GpModel filled(int n, std::uint64_t seed, double (*f)(const Eigen::Vector2d&) = smooth) {
  GpModel m;
  m.reset(kBox, GpSettings{});
  Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p(rng.uniform(0, 5000), rng.uniform(0, 4000));
    m.add(p, f(p));
  }
  return m;
}

// The posterior from a dense solve of (K + noise) with the model's own hyper-parameters.
void dense_posterior(const GpModel& m, const Eigen::Vector2d& p, double& mean, double& var) {
  const int n = m.size();
  Eigen::MatrixXd k(n, n);
  Eigen::VectorXd ks(n), r(n);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b)
      k(a, b) = m.kernel(m.sample_positions()[a], m.sample_positions()[b]);
    k(a, a) += m.hyper().noise_var;
    ks[a] = m.kernel(p, m.sample_positions()[a]);
    r[a] = m.sample_values()[a] - m.hyper().mean;
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(k);
  mean = m.hyper().mean + ks.dot(llt.solve(r));
  var = m.hyper().signal_var - ks.dot(llt.solve(ks));
}

TEST(GpModel, IncrementalPosteriorMatchesDenseSolve) {
  // 300 samples: past the last refit (256), so the last 44 rows were appended incrementally.
  const GpModel m = filled(300, 7);
  for (int g = 0; g < m.grid_size(); g += 37) {
    double mean = 0, var = 0;
    dense_posterior(m, m.grid_point(g), mean, var);
    EXPECT_NEAR(m.grid_mean(g), mean, 1e-6) << "grid point " << g;
    EXPECT_NEAR(m.grid_var(g), std::max(var, 0.0), 1e-6) << "grid point " << g;
    EXPECT_NEAR(m.mean_at(m.grid_point(g)), mean, 1e-6);
    EXPECT_NEAR(m.var_at(m.grid_point(g)), std::max(var, 0.0), 1e-6);
  }
}

TEST(GpModel, PredictsASmoothFieldBetweenSamples) {
  const GpModel m = filled(120, 3);
  double worst = 0.0;
  Rng rng(99);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector2d p(rng.uniform(500, 4500), rng.uniform(500, 3500));
    worst = std::max(worst, std::fabs(m.mean_at(p) - smooth(p)));
  }
  EXPECT_LT(worst, 1.0);
  const Eigen::Vector2d top = m.mean_argmax();
  EXPECT_LT((top - Eigen::Vector2d(3200, 1500)).norm(), 400.0) << top.transpose();
}

double wiggly(const Eigen::Vector2d& p) {
  return 5.0 * std::sin(p.x() / 120.0) * std::cos(p.y() / 150.0);
}
double broad(const Eigen::Vector2d& p) { return 5.0 * std::sin(p.x() / 2500.0 + p.y() / 3000.0); }

TEST(GpModel, FitPicksAShorterLengthScaleForARougherField) {
  const GpModel rough = filled(200, 5, wiggly);
  const GpModel smooth_field = filled(200, 5, broad);
  EXPECT_LT(rough.hyper().length_mm, smooth_field.hyper().length_mm);
  EXPECT_LE(rough.hyper().length_mm, 400.0);
  EXPECT_GE(smooth_field.hyper().length_mm, 1000.0);
}

TEST(GpModel, SameSamplesSameBits) {
  const GpModel a = filled(150, 11), b = filled(150, 11);
  for (int g = 0; g < a.grid_size(); ++g) {
    ASSERT_EQ(a.grid_mean(g), b.grid_mean(g));
    ASSERT_EQ(a.grid_var(g), b.grid_var(g));
  }
  EXPECT_EQ(a.mean_argmax(), b.mean_argmax());
}

TEST(GpModel, BatchesGiveTheBitsOfSampleBySample) {
  // Batches of 1 to 12 (blocks of up to 8 rows, refit points inside batches, 256 crossed), as
  // swarms of any size add them, against the samples one by one.
  const GpModel one_by_one = filled(300, 21);
  GpModel batched;
  batched.reset(kBox, GpSettings{});
  const auto& xs = one_by_one.sample_positions();
  const auto& ys = one_by_one.sample_values();
  for (int i = 0, count = 1; i < one_by_one.size(); i += count, count = count % 12 + 1) {
    const int n = std::min(count, one_by_one.size() - i);
    batched.add(&xs[static_cast<std::size_t>(i)], &ys[static_cast<std::size_t>(i)], n);
  }
  ASSERT_EQ(batched.size(), one_by_one.size());
  EXPECT_EQ(batched.hyper().length_mm, one_by_one.hyper().length_mm);
  EXPECT_EQ(batched.hyper().signal_var, one_by_one.hyper().signal_var);
  for (int g = 0; g < batched.grid_size(); ++g) {
    ASSERT_EQ(batched.grid_mean(g), one_by_one.grid_mean(g)) << "grid point " << g;
    ASSERT_EQ(batched.grid_var(g), one_by_one.grid_var(g)) << "grid point " << g;
  }
  const Eigen::Vector2d p(1234.0, 2345.0);
  EXPECT_EQ(batched.mean_at(p), one_by_one.mean_at(p));
  EXPECT_EQ(batched.var_at(p), one_by_one.var_at(p));
}

TEST(GpModel, KernelValuesGiveTheMeanOfMeanAt) {
  const GpModel m = filled(90, 5);
  const Eigen::Vector2d p(2100.0, 700.0);
  std::vector<double> k;
  for (const auto& x : m.sample_positions()) k.push_back(m.kernel(p, x));
  EXPECT_EQ(m.mean_from_kernels(k.data()), m.mean_at(p));
}

TEST(GpModel, RepeatedSamplesAtOneSpotStayFinite) {
  GpModel m;
  m.reset(kBox, GpSettings{});
  for (int i = 0; i < 40; ++i) m.add({1000.0, 1000.0}, -40.0 - (i % 3));
  for (int g = 0; g < m.grid_size(); ++g) {
    ASSERT_TRUE(std::isfinite(m.grid_mean(g)));
    ASSERT_GE(m.grid_var(g), 0.0);
  }
  EXPECT_NEAR(m.mean_at({1000.0, 1000.0}), -41.0, 0.5);
}

}  // namespace
}  // namespace swarm::pso
