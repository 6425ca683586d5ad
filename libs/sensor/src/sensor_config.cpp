#include "swarm/sensor/sensor_config.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "swarm/core/error.hpp"

namespace swarm::sensor {

void parse_noise_value(const ConfigNode& node, std::string_view key, SensorConfig& config) {
  if (!node.has(key)) return;
  const auto& value = node.json().at(std::string(key));
  if (value.is_string()) {
    if (value.get<std::string>() != "auto") {
      node.fail(key, "must be a number of dB >= 0 or \"auto\" (got \"" + value.get<std::string>() +
                         "\")");
    }
    config.noise_auto = true;
    config.noise_db = 0.0;
    return;
  }
  config.noise_db = node.number(key, std::nullopt, 0.0, 100.0);
  config.noise_auto = false;
}

SensorConfig parse_sensor_config(const ConfigNode& node, SensorConfig base) {
  node.reject_unknown_keys(
      {"noise_db", "model", "readings", "reading_interval_ms", "quantize_dbm", "outlier"});
  SensorConfig c = base;
  parse_noise_value(node, "noise_db", c);
  if (node.has("model")) {
    c.shape = node.string("model", std::nullopt, {"gaussian", "empirical"}) == "empirical"
                  ? NoiseShape::kEmpirical
                  : NoiseShape::kGaussian;
  }
  c.readings = static_cast<int>(node.integer("readings", c.readings, 1, 1000));
  c.reading_interval_ms = node.number("reading_interval_ms", c.reading_interval_ms, 0.0, 600000.0);
  if (!(c.reading_interval_ms > 0.0)) node.fail("reading_interval_ms", "must be positive (got 0)");
  c.quantize_dbm = node.boolean("quantize_dbm", c.quantize_dbm);
  if (node.has("outlier")) {
    parse_outlier_config(node.child("outlier"), c.outlier_mad_k, c.outlier_min_db);
  }
  return c;
}

void parse_outlier_config(const ConfigNode& node, double& mad_k, double& min_db) {
  node.reject_unknown_keys({"mad_k", "min_db"});
  mad_k = node.number("mad_k", mad_k, 0.1, 100.0);
  min_db = node.number("min_db", min_db, 0.0, 100.0);
}

void apply_noise_override(SensorConfig& config, const std::string& value,
                          const std::string& option) {
  if (value == "auto") {
    config.noise_auto = true;
    config.noise_db = 0.0;
    return;
  }
  std::size_t used = 0;
  double db = std::nan("");
  try {
    db = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || !std::isfinite(db) || db < 0.0 || db > 100.0) {
    throw_input_error("command line", option, "must be a number of dB in [0, 100] or \"auto\"",
                      value);
  }
  config.noise_db = db;
  config.noise_auto = false;
}

std::string describe(const SensorConfig& c) {
  char buf[160];
  const std::string noise =
      c.noise_auto ? std::string("survey's own")
                   : (std::snprintf(buf, sizeof buf, "%.2f dB", c.noise_db), std::string(buf));
  std::snprintf(buf, sizeof buf, "%s %s noise, %d reading%s of %g ms%s", noise.c_str(),
                c.shape == NoiseShape::kEmpirical ? "empirical" : "gaussian", c.readings,
                c.readings == 1 ? "" : "s", c.reading_interval_ms,
                c.quantize_dbm ? ", whole dBm" : "");
  return buf;
}

}  // namespace swarm::sensor
