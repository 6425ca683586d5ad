#pragma once
// Outlier rejection of a stop's readings: the XBee sampler's and the simulated sensor's, so a
// simulated stop is summarized exactly as a real one.
#include <vector>

namespace swarm::sensor {

struct RssiSummary {
  double mean_dbm = 0.0;    ///< mean of the kept readings
  double median_dbm = 0.0;  ///< median of all readings
  double spread_db = 0.0;   ///< standard deviation of the kept readings
  int kept = 0;
  int rejected = 0;
};

/// Rejects readings with |x - median| > max(mad_k * 1.4826 * MAD, min_db) (MAD: the median
/// absolute deviation) and summarizes the rest; readings must not be empty.
RssiSummary summarize_rssi(const std::vector<double>& readings_dbm, double mad_k, double min_db);

}  // namespace swarm::sensor
