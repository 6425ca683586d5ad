// The synthetic map generator and the default map: determinism, the source as unique maximum,
// whole-dBm values, multimodality, the broad trend.
#include "swarm/field/synthetic.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "swarm/core/error.hpp"
#include "swarm/field/grid_field.hpp"
#include "swarm/field/theoretical.hpp"

namespace swarm::field {
namespace {

const GridField& as_grid(const FieldPtr& f) { return dynamic_cast<const GridField&>(*f); }

// The documented range (docs/field.md) for the default roughness, sampled at the 50 mm grid.
constexpr int kMinMaxima = 80;  // seeds 1..300 give 97..138
constexpr int kMaxMaxima = 160;

TEST(Synthetic, SameSeedSameMapBitForBit) {
  SyntheticMapParams p = default_map_params();
  p.seed = 7;
  const auto a = make_synthetic(p);
  const auto b = make_synthetic(p);
  EXPECT_EQ(as_grid(a).values(), as_grid(b).values());
  p.seed = 8;
  EXPECT_NE(as_grid(a).values(), as_grid(make_synthetic(p)).values());
}

TEST(Synthetic, DefaultMapIsFixedAndShared) {
  EXPECT_EQ(default_map(), default_map());
  EXPECT_EQ(as_grid(default_map()).values(),
            as_grid(make_synthetic(default_map_params())).values());
  const Bounds b = default_map()->bounds();
  EXPECT_DOUBLE_EQ(b.min_x_mm, 0);
  EXPECT_DOUBLE_EQ(b.max_x_mm, 5000);
  EXPECT_DOUBLE_EQ(b.max_y_mm, 5000);
}

TEST(Synthetic, SourceIsTheUniqueMaximumAtTheCentre) {
  for (std::uint64_t seed :
       {default_map_params().seed, std::uint64_t{1}, std::uint64_t{2}, std::uint64_t{3}}) {
    SyntheticMapParams p = default_map_params();
    p.seed = seed;
    const auto f = make_synthetic(p);
    const auto& g = as_grid(f);
    EXPECT_DOUBLE_EQ(f->max_dbm(), -28.0);
    EXPECT_EQ(f->argmax_mm(), Eigen::Vector2d(2500, 2500));
    EXPECT_DOUBLE_EQ(f->rssi_dbm({2500, 2500}), -28.0);
    // The -28 dBm nodes are exactly the source plateau (within 150 mm of the source), and every
    // other node is at least 1 dB weaker.
    for (int iy = 0; iy < g.geometry().ny; ++iy) {
      for (int ix = 0; ix < g.geometry().nx; ++ix) {
        const double d = (g.geometry().node_mm(ix, iy) - Eigen::Vector2d(2500, 2500)).norm();
        if (d <= p.source_plateau_radius_mm) {
          ASSERT_EQ(g.node_value(ix, iy), -28.0);
        } else {
          ASSERT_LE(g.node_value(ix, iy), -29.0) << "seed " << seed << " node " << ix << "," << iy;
        }
      }
    }
    // So there is exactly one local maximum at -28: the plateau, centred on the source.
    const auto maxima = find_local_maxima(*f, 50.0);
    EXPECT_EQ(maxima[0].position_mm, Eigen::Vector2d(2500, 2500));
    EXPECT_EQ(maxima[0].plateau_nodes, 29);  // nodes within 150 mm on a 50 mm grid
    EXPECT_LT(maxima[1].value_dbm, -28.0);
    EXPECT_DOUBLE_EQ(f->rssi_dbm({2500, 2640}), -28.0);  // between plateau nodes
    EXPECT_LT(f->rssi_dbm({2500, 2690}), -28.0);         // past the plateau's edge: weaker
  }
}

TEST(Synthetic, WithoutPlateauTheSourceIsASingleNode) {
  SyntheticMapParams p = default_map_params();
  p.source_plateau_radius_mm = 0;
  const auto f = make_synthetic(p);
  int at_max = 0;
  for (double v : as_grid(f).values()) at_max += v >= -28.0;
  EXPECT_EQ(at_max, 1);
  EXPECT_EQ(f->argmax_mm(), Eigen::Vector2d(2500, 2500));
  EXPECT_LT(f->rssi_dbm({2510, 2500}), -28.0);
}

TEST(Synthetic, NodeValuesAreWholeDbmAndBetweenNodesBilinear) {
  const auto& g = as_grid(default_map());
  for (double v : g.values()) ASSERT_EQ(v, std::round(v));
  const double a = g.node_value(10, 20), b = g.node_value(11, 20);
  EXPECT_DOUBLE_EQ(g.rssi_dbm({525, 1000}), 0.5 * (a + b));
}

TEST(Synthetic, DefaultMapHasManyLocalMaximaInTheDocumentedRange) {
  const int n = count_local_maxima(*default_map(), 50.0);
  std::printf("default map: %d local maxima at 50 mm\n", n);
  EXPECT_GE(n, kMinMaxima);
  EXPECT_LE(n, kMaxMaxima);
  // And at least two strong traps (-29 .. -31 dBm) besides the source, as in Table I's failures.
  const auto maxima = find_local_maxima(*default_map(), 50.0);
  int traps = 0;
  for (const auto& m : maxima) traps += m.value_dbm < -28.0 && m.value_dbm >= -31.0;
  EXPECT_GE(traps, 2);
  EXPECT_EQ(maxima.front().position_mm, Eigen::Vector2d(2500, 2500));
  EXPECT_DOUBLE_EQ(maxima.front().value_dbm, -28.0);
}

TEST(Synthetic, OtherSeedsAreAsRough) {
  SyntheticMapParams p = default_map_params();
  for (std::uint64_t seed = 100; seed < 105; ++seed) {
    p.seed = seed;
    const int n = count_local_maxima(*make_synthetic(p), 50.0);
    EXPECT_GE(n, kMinMaxima) << "seed " << seed;
    EXPECT_LE(n, kMaxMaxima) << "seed " << seed;
  }
}

TEST(Synthetic, DecaysFromTheCentreTowardsTheEdges) {
  const auto& g = as_grid(default_map());
  double edge_sum = 0.0, centre_sum = 0.0;
  int edge_n = 0, centre_n = 0;
  for (int iy = 0; iy < g.geometry().ny; ++iy) {
    for (int ix = 0; ix < g.geometry().nx; ++ix) {
      const double d = (g.geometry().node_mm(ix, iy) - Eigen::Vector2d(2500, 2500)).norm();
      if (d < 500) centre_sum += g.node_value(ix, iy), ++centre_n;
      if (ix == 0 || iy == 0 || ix == g.geometry().nx - 1 || iy == g.geometry().ny - 1) {
        edge_sum += g.node_value(ix, iy), ++edge_n;
      }
    }
  }
  const double centre = centre_sum / centre_n, edge = edge_sum / edge_n;
  std::printf("default map: mean %.1f dBm within 0.5 m of the source, %.1f dBm on the edges\n",
              centre, edge);
  EXPECT_GT(centre, -36.0);
  EXPECT_LT(edge, -45.0);
  EXPECT_GT(edge, -60.0);
}

TEST(Synthetic, WithoutRoughnessItIsTheSmoothTrendWithOneMaximum) {
  SyntheticMapParams p = default_map_params();
  p.shadowing_sigma_db = 0;
  p.fading_sigma_db = 0;
  p.quantize_to_whole_dbm = false;
  const auto f = make_synthetic(p);
  EXPECT_EQ(count_local_maxima(*f, 50.0), 1);
  EXPECT_NEAR(f->rssi_dbm({3500, 2500}), -28.0 - 40.0 * std::log10(2.0), 1e-9);
}

TEST(Synthetic, RejectsBadParameters) {
  SyntheticMapParams p = default_map_params();
  p.shadowing_sigma_db = -1;
  EXPECT_THROW(make_synthetic(p), InputError);
  p = default_map_params();
  p.source_mm = {-1, 0};
  EXPECT_THROW(make_synthetic(p), InputError);
  p = default_map_params();
  p.grid_step_mm = 0;
  EXPECT_THROW(make_synthetic(p), InputError);
}

TEST(LocalMaxima, CountsPlateausOnceAndFindsEachPeak) {
  GridGeometry g;
  g.nx = 5;
  g.ny = 3;
  g.step_x_mm = g.step_y_mm = 100;
  // Two peaks (-30 single node, -35 two-node plateau) and a flat low background.
  const GridField f(g,
                    {-50, -50, -50, -50, -50,  //
                     -50, -30, -50, -35, -35,  //
                     -50, -50, -50, -50, -50},
                    "two peaks");
  const auto maxima = find_local_maxima(f, 100);
  ASSERT_EQ(maxima.size(), 2u);
  EXPECT_DOUBLE_EQ(maxima[0].value_dbm, -30);
  EXPECT_EQ(maxima[0].position_mm, Eigen::Vector2d(100, 100));
  EXPECT_EQ(maxima[1].plateau_nodes, 2);
  EXPECT_EQ(count_local_maxima(*make_theoretical({}), 50), 1);
}

}  // namespace
}  // namespace swarm::field
