// The paper's eq. (1) in dBm against hand-computed values.
#include "swarm/field/theoretical.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "swarm/core/error.hpp"

namespace swarm::field {
namespace {

TEST(Theoretical, MatchesHandComputedValues) {
  TheoreticalParams p;  // -28 dBm at (2500, 2500), alpha 2, d in metres
  const auto f = make_theoretical(p);
  EXPECT_DOUBLE_EQ(f->rssi_dbm({2500, 2500}), -28.0);
  // d = 1 m: -28 - 20 log10(2) = -34.0206
  EXPECT_NEAR(f->rssi_dbm({3500, 2500}), -34.0206, 1e-4);
  // d = 2.5 m: -28 - 20 log10(3.5) = -38.8814
  EXPECT_NEAR(f->rssi_dbm({2500, 0}), -38.8814, 1e-4);
  // d = 3 m (3-4-5 triangle scaled: dx 1.8 m, dy 2.4 m): -28 - 20 log10(4) = -40.0412
  EXPECT_NEAR(f->rssi_dbm({4300, 4900}), -40.0412, 1e-4);
  EXPECT_DOUBLE_EQ(f->max_dbm(), -28.0);
  EXPECT_EQ(f->argmax_mm(), Eigen::Vector2d(2500, 2500));
}

TEST(Theoretical, RatioFormAndDbmFormAgree) {
  // P_A = cP / (1 + d)^alpha with cP = 1e-3 mW (-30 dBm), alpha 3, d = 1.5 m.
  TheoreticalParams p;
  p.source_dbm = -30.0;
  p.alpha = 3.0;
  const double ratio_mw = 1e-3 / std::pow(1.0 + 1.5, 3.0);
  EXPECT_NEAR(theoretical_dbm(p, 1500.0), 10.0 * std::log10(ratio_mw), 1e-12);
}

TEST(Theoretical, ClampsOutsideBoundsAndDecaysMonotonically) {
  const auto f = make_theoretical({});
  EXPECT_DOUBLE_EQ(f->rssi_dbm({-100, 2500}), f->rssi_dbm({0, 2500}));
  double previous = 0.0;
  for (double x = 2500; x <= 5000; x += 100) {
    const double v = f->rssi_dbm({x, 2500});
    EXPECT_LT(v, previous);
    previous = v;
  }
}

TEST(Theoretical, RejectsBadParameters) {
  TheoreticalParams p;
  p.alpha = 0.0;
  EXPECT_THROW(make_theoretical(p), InputError);
  p = {};
  p.source_mm = {6000, 0};
  EXPECT_THROW(make_theoretical(p), InputError);
  p = {};
  p.bounds.max_x_mm = 0;
  EXPECT_THROW(make_theoretical(p), InputError);
}

}  // namespace
}  // namespace swarm::field
