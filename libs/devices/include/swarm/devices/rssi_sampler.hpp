#pragma once
// RSSI measurement with an XBee ZB, without I/O: frames and times in, AT frames out (FramePort).
//
// The 0x90 receive packet carries no RSSI. Right after a packet from the source arrives, the
// sampler sends the local AT command DB; the 0x88 reply's byte is the RSSI of the *last* packet the
// module received, as -dBm. Any other packet or acknowledgement that arrives between the source
// packet and the reply may have overwritten it, so such a reading is discarded ("overwritten").
// One DB query at a time; a reply that does not come within db_timeout_s is counted and dropped.
// A request collects N readings, rejects outliers (median absolute deviation) and reports the
// mean of the rest with the counts; it ends early with what it has after request_timeout_s.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "swarm/devices/frame_port.hpp"
#include "swarm/devices/log.hpp"
#include "swarm/sensor/outliers.hpp"

namespace swarm {
class ConfigNode;
}

namespace swarm::devices {

struct RssiConfig {
  std::uint64_t source_address64 = 0;  // the RF source's XBee; 0 = any sender is the source
  int samples_per_request = 5;
  double db_timeout_s = 0.25;
  double request_timeout_s = 5.0;
  double outlier_mad_k = 3.0;  // reject |x - median| > max(k * 1.4826 * MAD, outlier_min_db)
  double outlier_min_db = 3.0;
};

/// {"source_address": "0013A20040AD142E", "samples": 5, "db_timeout_s": 0.25,
///  "request_timeout_s": 5, "outlier": {"mad_k": 3, "min_db": 3}}; throws InputError.
RssiConfig parse_rssi_config(const ConfigNode& node);

// The outlier rejection is the sensor library's, shared with the simulated sensor.
using swarm::sensor::RssiSummary;
using swarm::sensor::summarize_rssi;

enum class RssiStatus {
  kOk,         // all N readings collected
  kPartial,    // timed out with some readings (sample_count < requested)
  kTimeout,    // timed out with none
  kCancelled,  // replaced by a newer request
};
const char* rssi_status_name(RssiStatus s);

struct RssiResult {
  RssiStatus status = RssiStatus::kTimeout;
  double dbm = 0.0;  // mean of kept readings (valid when sample_count > 0)
  double median_dbm = 0.0;
  double spread_db = 0.0;  // standard deviation of the kept readings
  int requested = 0;
  int sample_count = 0;  // readings kept after outlier rejection
  int outliers = 0;
  int overwritten = 0;  // readings discarded because other traffic came in between
  int db_timeouts = 0;
  std::vector<double> readings_dbm;  // all readings, in arrival order
  long long started_ns = 0, finished_ns = 0;
};

struct RssiStats {
  std::uint64_t source_packets = 0;
  std::uint64_t other_packets = 0;
  std::uint64_t db_queries = 0;
  std::uint64_t readings = 0;
  std::uint64_t overwritten = 0;
  std::uint64_t db_timeouts = 0;
  std::uint64_t db_errors = 0;     // status != 0 or no data byte or a 0 reading
  std::uint64_t late_replies = 0;  // a DB reply after its timeout
  std::uint64_t bad_frames = 0;    // frame data that did not decode
  std::uint64_t requests = 0;
};

class RssiSampler {
 public:
  using Done = std::function<void(const RssiResult&)>;
  /// Throws InputError for an invalid configuration.
  RssiSampler(RssiConfig config, FramePort& out, LogFn log = {});

  /// Starts collecting n readings (n <= 0: config.samples_per_request). A pending request is
  /// finished as kCancelled first. `done` runs exactly once, from on_frame() or poll().
  void request(int n, long long now_ns, Done done);
  void on_frame(const codecs::Bytes& frame_data, long long now_ns);
  /// Applies timeouts; call every few ms while busy().
  void poll(long long now_ns);
  bool busy() const { return active_.has_value(); }
  const RssiStats& stats() const { return stats_; }
  const RssiConfig& config() const { return config_; }

 private:
  struct Active {
    RssiResult result;
    Done done;
    int wanted = 0;
  };
  void finish(RssiStatus status, long long now_ns);
  std::uint8_t next_frame_id();

  RssiConfig config_;
  FramePort& out_;
  LogFn log_;
  std::optional<Active> active_;
  bool db_outstanding_ = false;
  bool interfered_ = false;
  std::uint8_t db_frame_id_ = 0;
  std::uint8_t last_frame_id_ = 0;
  long long db_sent_ns_ = 0;
  RssiStats stats_;
};

}  // namespace swarm::devices
