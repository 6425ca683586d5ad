// Reading surveys: the two shared files, repeats averaged, the interpolated field's behaviour.
#include "swarm/field/survey.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "temp_dir.hpp"

namespace swarm::field {
namespace {

using testing::shared_survey;
using testing::TempDir;

TEST(Survey, LoadsBothSharedSurveys) {
  for (const char* name : {"flat-ble-a1.csv", "flat-ble-a2.csv"}) {
    SCOPED_TRACE(name);
    const auto samples = read_survey_csv(shared_survey(name));
    // About 3.9 thousand rows each (3942 and 3837 measurements).
    EXPECT_GT(samples.rssi_dbm.size(), 3800u);
    EXPECT_EQ(samples.positions_mm.size(), samples.rssi_dbm.size());
    const auto field = load_survey(shared_survey(name));
    const Bounds b = field->bounds();
    EXPECT_GT(b.width_mm(), 8000);  // 8.3 m x 6.9 m flat
    EXPECT_GT(b.height_mm(), 6500);
    EXPECT_TRUE(b.contains(field->argmax_mm()));
    EXPECT_NE(field->describe().find(name), std::string::npos);
    // The field lies within the range of the measurements.
    double lo = 0, hi = -200;
    for (double v : samples.rssi_dbm) lo = std::min(lo, v), hi = std::max(hi, v);
    for (double x = b.min_x_mm; x <= b.max_x_mm; x += 97) {
      for (double y = b.min_y_mm; y <= b.max_y_mm; y += 101) {
        const double v = field->rssi_dbm({x, y});
        ASSERT_GE(v, lo);
        ASSERT_LE(v, hi);
      }
    }
    EXPECT_LE(field->max_dbm(), hi);
  }
}

TEST(Survey, AveragesRepeatedSamplesAtOneSpot) {
  TempDir dir;
  const auto file = dir.write("repeats.csv",
                              "# repeated samples\nx_mm,y_mm,rssi_dbm\n"
                              "0,0,-50\n1000,0,-60\n0,1000,-70\n0,0,-40\n0,0,-45\n1000,1000,-55\n");
  const auto spots = average_repeats(read_survey_csv(file));
  ASSERT_EQ(spots.size(), 4u);
  EXPECT_EQ(spots.positions_mm[0], Eigen::Vector2d(0, 0));
  EXPECT_DOUBLE_EQ(spots.mean_rssi_dbm[0], -45.0);
  EXPECT_EQ(spots.sample_count[0], 3);
  // The 2x2 spots form a grid: the field is exactly their averages at the corners.
  const auto field = load_survey(file);
  EXPECT_DOUBLE_EQ(field->rssi_dbm({0, 0}), -45.0);
  EXPECT_DOUBLE_EQ(field->rssi_dbm({1000, 1000}), -55.0);
}

SurveySamples scattered() {
  // Five scattered spots (not a grid) around a strong one.
  SurveySamples s;
  s.source = "scattered";
  s.positions_mm = {{0, 0}, {1000, 0}, {0, 1000}, {1000, 1000}, {400, 600}};
  s.rssi_dbm = {-60, -60, -60, -60, -40};
  return s;
}

TEST(Survey, InterpolatorsAreExactOrCloseAtSurveyPoints) {
  const auto spots = average_repeats(scattered());
  SurveyOptions idw;
  idw.method = Interpolation::kIdw;
  SurveyOptions nearest;
  nearest.method = Interpolation::kNearest;
  SurveyOptions kernel;  // default
  for (std::size_t i = 0; i < spots.size(); ++i) {
    EXPECT_DOUBLE_EQ(SpotInterpolator(spots, idw).estimate(spots.positions_mm[i]),
                     spots.mean_rssi_dbm[i]);
    EXPECT_DOUBLE_EQ(SpotInterpolator(spots, nearest).estimate(spots.positions_mm[i]),
                     spots.mean_rssi_dbm[i]);
  }
  // The kernel estimator smooths: at a spot it is the spot's value pulled slightly towards
  // neighbours by their Gaussian weight (here >= 566 mm away with sigma 150 mm: below 1e-3 each).
  const double at_spot = SpotInterpolator(spots, kernel).estimate({400, 600});
  EXPECT_LT(at_spot, -40.0);
  EXPECT_GT(at_spot, -40.1);
}

TEST(Survey, InterpolationBetweenPointsStaysBetweenTheirValues) {
  const auto spots = average_repeats(scattered());
  for (auto method : {Interpolation::kGaussianKernel, Interpolation::kIdw}) {
    SurveyOptions o;
    o.method = method;
    const SpotInterpolator interp(spots, o);
    // On the way from a -60 corner to the -40 spot the estimate stays strictly between the two
    // values, near the corner's at the start and near the spot's at the end.
    for (int i = 1; i <= 9; ++i) {
      const double t = 0.1 * i;
      const Eigen::Vector2d p = Eigen::Vector2d(0, 0) + t * Eigen::Vector2d(400, 600);
      const double v = interp.estimate(p);
      EXPECT_GT(v, -60.0);
      EXPECT_LT(v, -40.0);
    }
    EXPECT_LT(interp.estimate({40, 60}), -55.0);
    EXPECT_GT(interp.estimate({360, 540}), -45.0);
  }
}

TEST(Survey, ScatteredSurveyBecomesAGridFieldOverItsBoundingBox) {
  SurveyOptions o;
  o.grid_step_mm = 25;
  const auto field = survey_field(scattered(), o);
  EXPECT_DOUBLE_EQ(field->bounds().max_x_mm, 1000);
  EXPECT_DOUBLE_EQ(field->bounds().max_y_mm, 1000);
  // Strongest near the -40 spot (kernel smoothing of a sparse survey peaks within a few grid
  // steps of it, where the other spots' weights are smallest).
  EXPECT_LT((field->argmax_mm() - Eigen::Vector2d(400, 600)).norm(), 150.0);
  EXPECT_GT(field->max_dbm(), -40.1);
  EXPECT_GT(field->rssi_dbm({400, 600}), -41);
  EXPECT_LT(field->rssi_dbm({20, 20}), -58);
}

}  // namespace
}  // namespace swarm::field
