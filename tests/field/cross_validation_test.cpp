// Leave-one-out error of the survey interpolators on the two shared surveys. Prints the figures
// quoted in docs/field.md and checks the ordering that justifies the default method.
#include <gtest/gtest.h>

#include <cstdio>

#include "swarm/field/survey.hpp"
#include "temp_dir.hpp"

namespace swarm::field {
namespace {

struct Method {
  const char* name;
  SurveyOptions options;
};

std::vector<Method> methods() {
  SurveyOptions kernel;  // the default
  SurveyOptions idw;
  idw.method = Interpolation::kIdw;
  idw.neighbours = 8;
  SurveyOptions nearest;
  nearest.method = Interpolation::kNearest;
  return {{"gaussian_kernel k=16 sigma=150mm", kernel}, {"idw k=8 p=2", idw}, {"nearest", nearest}};
}

TEST(CrossValidation, KernelSmoothingBeatsIdwAndNearestOnBothSurveys) {
  for (const char* name : {"flat-ble-a1.csv", "flat-ble-a2.csv"}) {
    const auto spots = average_repeats(read_survey_csv(testing::shared_survey(name)));
    for (double radius : {0.0, 250.0}) {
      std::vector<InterpolationError> errors;
      for (const auto& m : methods()) {
        errors.push_back(leave_one_out_error(spots, m.options, radius));
        std::printf("LOO %-16s exclusion %3.0f mm  %-34s RMSE %.2f dB  MAE %.2f dB  (%zu spots)\n",
                    name, radius, m.name, errors.back().rmse_db, errors.back().mae_db,
                    errors.back().spots);
      }
      EXPECT_EQ(errors[0].spots, spots.size());
      EXPECT_LT(errors[0].rmse_db, errors[1].rmse_db) << name << " radius " << radius;
      EXPECT_LT(errors[0].rmse_db, errors[2].rmse_db) << name << " radius " << radius;
      EXPECT_LT(errors[0].mae_db, errors[2].mae_db) << name << " radius " << radius;
      // Sanity: BLE RSSI noise is several dB; an error far above that would mean a broken index.
      EXPECT_LT(errors[0].rmse_db, 10.0);
    }
  }
}

TEST(CrossValidation, LeavesTheSpotItselfOut) {
  // On a constant field nearest-neighbour is exact, so the error is 0.
  SurveySpots spots;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      spots.positions_mm.emplace_back(100.0 * i, 100.0 * j);
      spots.mean_rssi_dbm.push_back(-50.0);
      spots.sample_count.push_back(1);
    }
  }
  SurveyOptions o;
  o.method = Interpolation::kNearest;
  EXPECT_DOUBLE_EQ(leave_one_out_error(spots, o).rmse_db, 0.0);
  // One outlier: left out, it is mispredicted by exactly its offset; the others barely notice.
  spots.mean_rssi_dbm[55] = -40.0;
  const auto e = leave_one_out_error(spots, o);
  EXPECT_GT(e.mae_db, 0.0);
  EXPECT_GE(e.rmse_db, 10.0 / 10.0);  // at least the outlier's own 10 dB over 100 spots
}

}  // namespace
}  // namespace swarm::field
