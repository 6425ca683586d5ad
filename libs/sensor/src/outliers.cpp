#include "swarm/sensor/outliers.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::sensor {
namespace {

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
}

}  // namespace

RssiSummary summarize_rssi(const std::vector<double>& readings, double mad_k, double min_db) {
  RssiSummary s;
  if (readings.empty()) return s;
  s.median_dbm = median_of(readings);
  std::vector<double> dev;
  dev.reserve(readings.size());
  for (double r : readings) dev.push_back(std::fabs(r - s.median_dbm));
  const double mad = median_of(dev);
  const double limit = std::max(mad_k * 1.4826 * mad, min_db);
  double sum = 0.0;
  for (double r : readings) {
    if (std::fabs(r - s.median_dbm) <= limit) {
      sum += r;
      ++s.kept;
    } else {
      ++s.rejected;
    }
  }
  s.mean_dbm = sum / s.kept;  // the median itself is always kept, so kept >= 1
  double squares = 0.0;
  for (double r : readings) {
    if (std::fabs(r - s.median_dbm) <= limit) squares += (r - s.mean_dbm) * (r - s.mean_dbm);
  }
  s.spread_db = std::sqrt(squares / s.kept);
  return s;
}

}  // namespace swarm::sensor
