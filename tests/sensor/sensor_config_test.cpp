// The "sensor" object and --noise: what they accept, and one error naming file, key and value for
// what they do not.
#include "swarm/sensor/sensor_config.hpp"

#include <gtest/gtest.h>

#include "swarm/core/error.hpp"

namespace {

using swarm::ConfigNode;
using swarm::InputError;
using swarm::sensor::SensorConfig;

SensorConfig parse(const std::string& text) {
  return swarm::sensor::parse_sensor_config(ConfigNode::parse(text, "exp.json"));
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SensorConfig, ReadsEveryKey) {
  const auto c = parse(R"({"noise_db": 3.5, "model": "empirical", "readings": 5,
                           "reading_interval_ms": 50, "quantize_dbm": true,
                           "outlier": {"mad_k": 2.5, "min_db": 1}})");
  EXPECT_EQ(c.noise_db, 3.5);
  EXPECT_FALSE(c.noise_auto);
  EXPECT_EQ(c.shape, swarm::sensor::NoiseShape::kEmpirical);
  EXPECT_EQ(c.readings, 5);
  EXPECT_EQ(c.reading_interval_ms, 50);
  EXPECT_TRUE(c.quantize_dbm);
  EXPECT_EQ(c.outlier_mad_k, 2.5);
  EXPECT_EQ(c.outlier_min_db, 1);
  EXPECT_TRUE(parse(R"({"noise_db": "auto"})").noise_auto);
  const auto d = parse("{}");
  EXPECT_EQ(d.noise_db, 0.0);
  EXPECT_EQ(d.readings, 1);
  EXPECT_FALSE(d.noise_auto);
  EXPECT_FALSE(d.quantize_dbm);
}

TEST(SensorConfig, BadValuesNameTheFileTheKeyAndTheValue) {
  EXPECT_EQ(error_of(R"({"noise_db": -1})"), "exp.json: noise_db: must be in [0, 100] (got -1)");
  EXPECT_NE(error_of(R"({"noise_db": "loud"})").find("exp.json: noise_db"), std::string::npos);
  EXPECT_NE(error_of(R"({"noise_db": "loud"})").find("loud"), std::string::npos);
  EXPECT_NE(error_of(R"({"readings": 0})").find("exp.json: readings"), std::string::npos);
  EXPECT_NE(error_of(R"({"reading_interval_ms": 0})").find("exp.json: reading_interval_ms"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"reading_interval_ms": -5})").find("(got -5)"), std::string::npos);
  EXPECT_NE(error_of(R"({"model": "laplace"})").find("exp.json: model"), std::string::npos);
  EXPECT_NE(error_of(R"({"noise": 1})").find("noise"), std::string::npos);
}

TEST(SensorConfig, TheCommandLinesNoiseOverridesAndIsChecked) {
  SensorConfig c;
  swarm::sensor::apply_noise_override(c, "4.5");
  EXPECT_EQ(c.noise_db, 4.5);
  swarm::sensor::apply_noise_override(c, "auto");
  EXPECT_TRUE(c.noise_auto);
  for (const char* bad : {"-1", "nan", "3dB", "", "inf"}) {
    try {
      swarm::sensor::apply_noise_override(c, bad);
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--noise"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
