// The sensor model's statistics: mean and spread of the readings it gives, the empirical shape's
// tails, whole-dBm rounding, averaging with outlier rejection, and seeding per stop.
#include "swarm/sensor/sensor_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "swarm/core/error.hpp"
#include "swarm/field/survey.hpp"
#include "swarm/field/synthetic.hpp"

namespace {

using swarm::sensor::NoiseShape;
using swarm::sensor::ReadingKey;
using swarm::sensor::SensorConfig;
using swarm::sensor::SensorModel;

const std::string kSurveys = std::string(SWARM_SHARED_DIR) + "/data/surveys/";

struct Moments {
  double mean = 0, sd = 0, kurtosis = 0;
};

Moments moments_of(const SensorModel& model, double truth, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) {
    v.push_back(model
                    .measure(truth, ReadingKey{7, static_cast<std::uint32_t>(1 + i % 5),
                                               static_cast<std::uint32_t>(i / 5), 0})
                    .rssi_dbm);
  }
  Moments m;
  for (const double x : v) m.mean += x / n;
  double m2 = 0, m4 = 0;
  for (const double x : v) {
    m2 += (x - m.mean) * (x - m.mean) / n;
    m4 += std::pow(x - m.mean, 4) / n;
  }
  m.sd = std::sqrt(m2);
  m.kurtosis = m4 / (m2 * m2);
  return m;
}

SensorConfig gaussian(double sd, int readings = 1) {
  SensorConfig c;
  c.noise_db = sd;
  c.readings = readings;
  return c;
}

TEST(SensorModel, WithoutNoiseEveryReadingIsTheTruth) {
  const auto field = swarm::field::default_map();
  const SensorModel model(SensorConfig{}, *field, "test");
  EXPECT_TRUE(model.exact());
  const auto r = model.measure(-41.25, ReadingKey{1, 2, 3, 0});
  EXPECT_EQ(r.rssi_dbm, -41.25);
  EXPECT_EQ(r.kept, 1);
  EXPECT_EQ(r.spread_db, 0.0);
}

TEST(SensorModel, GaussianReadingsHaveTheConfiguredMeanAndSpread) {
  const auto field = swarm::field::default_map();
  const auto m = moments_of(SensorModel(gaussian(3.5), *field, "test"), -50.0, 40000);
  EXPECT_NEAR(m.mean, -50.0, 0.06);  // 4 standard errors of the mean (3.5 / 200)
  EXPECT_NEAR(m.sd, 3.5, 0.05);
  EXPECT_NEAR(m.kurtosis, 3.0, 0.12);  // a Gaussian's
}

TEST(SensorModel, AveragingReadingsShrinksTheSpreadBySqrtN) {
  const auto field = swarm::field::default_map();
  const auto one = moments_of(SensorModel(gaussian(4.0, 1), *field, "test"), -60.0, 20000);
  // Without outlier rejection the stop's value is the plain mean of its 9 readings.
  SensorConfig plain = gaussian(4.0, 9);
  plain.outlier_mad_k = 100;
  plain.outlier_min_db = 100;
  const auto mean9 = moments_of(SensorModel(plain, *field, "test"), -60.0, 20000);
  EXPECT_NEAR(mean9.mean, -60.0, 0.05);
  EXPECT_NEAR(mean9.sd, one.sd / 3.0, 0.04);
  // The XBee sampler's rejection (readings over max(3 x 1.4826 MAD, 3 dB) from the median) trims
  // a Gaussian of 4 dB hard, which moves the mean towards the median (whose spread is 1.25 x the
  // mean's): unbiased, and between the two.
  const auto kept9 = moments_of(SensorModel(gaussian(4.0, 9), *field, "test"), -60.0, 20000);
  EXPECT_NEAR(kept9.mean, -60.0, 0.05);
  EXPECT_GT(kept9.sd, mean9.sd);
  EXPECT_LT(kept9.sd, 1.25 * one.sd / 3.0);
}

TEST(SensorModel, QuantizedReadingsAreWholeDbmAndUnbiased) {
  const auto field = swarm::field::default_map();
  SensorConfig c = gaussian(2.0);
  c.quantize_dbm = true;
  const SensorModel model(c, *field, "test");
  EXPECT_FALSE(model.exact());
  double sum = 0;
  for (std::uint32_t i = 0; i < 20000; ++i) {
    const double r = model.measure(-47.3, ReadingKey{3, 1, i, 0}).rssi_dbm;
    ASSERT_EQ(r, std::round(r));
    sum += r;
  }
  EXPECT_NEAR(sum / 20000, -47.3, 0.05);
  // Without noise, rounding alone: the nearest whole dBm.
  SensorConfig exact;
  exact.quantize_dbm = true;
  EXPECT_EQ(SensorModel(exact, *field, "test").measure(-47.3, {}).rssi_dbm, -47.0);
}

TEST(SensorModel, TheSameKeyGivesTheSameReadingsAndOthersDiffer) {
  const auto field = swarm::field::default_map();
  const SensorModel a(gaussian(3.0, 5), *field, "test");
  const SensorModel b(gaussian(3.0, 5), *field, "test");
  const ReadingKey key{11, 2, 7, 0};
  EXPECT_EQ(a.measure(-50, key).rssi_dbm, b.measure(-50, key).rssi_dbm);
  EXPECT_EQ(a.measure(-50, key).spread_db, b.measure(-50, key).spread_db);
  for (const ReadingKey other : {ReadingKey{12, 2, 7, 0}, ReadingKey{11, 3, 7, 0},
                                 ReadingKey{11, 2, 8, 0}, ReadingKey{11, 2, 7, 1}}) {
    EXPECT_NE(a.measure(-50, key).rssi_dbm, a.measure(-50, other).rssi_dbm);
  }
}

TEST(SensorModel, AutoTakesTheSurveysOwnWithinSpotNoise) {
  const auto survey = swarm::field::load_survey(kSurveys + "flat-ble-a1.csv");
  ASSERT_NE(survey->reading_noise(), nullptr);
  // 1345 spots of flat-ble-a1 were measured more than once; their pooled spread is 3.70 dB.
  EXPECT_EQ(survey->reading_noise()->spots, 1345);
  EXPECT_NEAR(survey->reading_noise()->sd_db, 3.70, 0.01);
  SensorConfig c;
  c.noise_auto = true;
  const SensorModel model(c, *survey, "test");
  EXPECT_NEAR(model.noise_db(), 3.70, 0.01);
  EXPECT_NEAR(moments_of(model, -60, 40000).sd, 3.70, 0.06);
}

TEST(SensorModel, TheEmpiricalShapeDrawsTheSurveysResidualsWithTheirHeavierTails) {
  const auto survey = swarm::field::load_survey(kSurveys + "flat-ble-a2.csv");
  SensorConfig c;
  c.noise_db = 3.5;
  c.shape = NoiseShape::kEmpirical;
  const auto m = moments_of(SensorModel(c, *survey, "test"), -60, 40000);
  EXPECT_NEAR(m.mean, -60.0, 0.08);
  EXPECT_NEAR(m.sd, 3.5, 0.08);  // scaled to the configured figure
  EXPECT_GT(m.kurtosis, 3.3);    // heavier tails than the Gaussian's 3
}

TEST(SensorModel, AutoOrEmpiricalOnAFieldWithoutRepeatedReadingsIsAnInputError) {
  const auto field = swarm::field::default_map();
  SensorConfig c;
  c.noise_auto = true;
  try {
    SensorModel(c, *field, "exp.json");
    FAIL() << "no error";
  } catch (const swarm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exp.json: sensor.noise_db"), std::string::npos)
        << e.what();
  }
  SensorConfig empirical = gaussian(2.0);
  empirical.shape = NoiseShape::kEmpirical;
  EXPECT_THROW(SensorModel(empirical, *field, "exp.json"), swarm::InputError);
}

TEST(SensorModel, AStopTakesItsReadingsTime) {
  const auto field = swarm::field::default_map();
  SensorConfig c = gaussian(1.0, 4);
  c.reading_interval_ms = 250;
  EXPECT_DOUBLE_EQ(SensorModel(c, *field, "test").stop_seconds(), 1.0);
}

}  // namespace
