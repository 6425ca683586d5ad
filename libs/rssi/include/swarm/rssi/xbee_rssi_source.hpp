#pragma once
// The xbee backend of swarm-rssi: swarm::devices::XbeeRssiRadio on one serial port, or one per
// robot ("xbee.robots"), driven on an io thread of its own. Requests for the same radio are
// queued and measured one after the other (a radio's sampler runs one request at a time and a
// new request would cancel the running one). A measurement with at least one kept reading is
// published (partial ones too, with their sample count); one with none is not.
#include <atomic>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "swarm/devices/xbee_rssi_radio.hpp"
#include "swarm/rssi/rssi_source.hpp"

namespace swarm::rssi {

/// Counters over the backend's life (every request ends in exactly one of ok/partial/timeout).
struct XbeeSourceCounters {
  std::uint64_t requests = 0, ok = 0, partial = 0, timeouts = 0;
  std::uint64_t overwritten = 0, db_timeouts = 0, outliers = 0;
  std::uint64_t garbage_bytes = 0, bad_frames = 0;  ///< summed over the radios' lines
};

/// The Measurement for one finished radio request (pure, for tests).
Measurement to_measurement(const devices::RssiResult& result);

class XbeeRssiSource final : public RssiSource {
 public:
  /// Opens every radio (std::runtime_error naming the device if one cannot be opened).
  XbeeRssiSource(const XbeeRssiSettings& settings, devices::LogFn log);
  ~XbeeRssiSource() override;

  std::string name() const override { return "xbee"; }
  void measure(const MeasureRequest& request, Done done) override;
  SourceStatus status() const override;
  XbeeSourceCounters counters() const;

 private:
  struct Job {
    MeasureRequest request;
    Done done;
  };
  struct Radio {
    std::unique_ptr<devices::XbeeRssiRadio> device;
    std::deque<Job> queue;
    bool busy = false;
  };
  void pump(Radio& radio);
  void finished(Radio& radio, const Job& job, const devices::RssiResult& result);
  void refresh_line_counters();
  void schedule_refresh();

  XbeeRssiSettings settings_;
  devices::LogFn log_;
  boost::asio::io_context io_;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work_;
  std::map<std::string, Radio> radios_;           // by device path; touched on the io thread only
  boost::asio::steady_timer refresh_timer_{io_};  // line garbage is counted between requests too
  mutable std::mutex mutex_;                      // guards counters_ and last_degraded_
  XbeeSourceCounters counters_;
  bool last_degraded_ = false;
  std::string last_problem_;
  std::thread thread_;
};

/// The xbee backend for make_rssi_source, logging to spdlog's default logger.
std::unique_ptr<RssiSource> make_xbee_rssi_source(const RssiServiceConfig& config);

}  // namespace swarm::rssi
