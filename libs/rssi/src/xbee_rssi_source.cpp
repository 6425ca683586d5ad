#include "swarm/rssi/xbee_rssi_source.hpp"

#include <boost/asio/post.hpp>
#include <chrono>

#include "swarm/core/error.hpp"
#include "swarm/devices/spdlog_sink.hpp"

namespace swarm::rssi {
namespace asio = boost::asio;

Measurement to_measurement(const devices::RssiResult& r) {
  Measurement m;
  m.ok = r.sample_count > 0 && r.status != devices::RssiStatus::kCancelled;
  m.partial = m.ok && r.status == devices::RssiStatus::kPartial;
  m.rssi_dbm = r.dbm;
  m.sample_count = static_cast<std::uint16_t>(r.sample_count);
  m.rejected_count = static_cast<std::uint16_t>(r.outliers);
  m.spread_db = r.spread_db;
  if (!m.ok || m.partial) {
    m.detail = std::string(devices::rssi_status_name(r.status)) + ": " +
               std::to_string(r.readings_dbm.size()) + " of " + std::to_string(r.requested) +
               " reading(s), " + std::to_string(r.overwritten) + " overwritten by other traffic, " +
               std::to_string(r.db_timeouts) + " DB timeout(s)";
  }
  return m;
}

XbeeRssiSource::XbeeRssiSource(const XbeeRssiSettings& settings, devices::LogFn log)
    : settings_(settings), log_(std::move(log)), work_(asio::make_work_guard(io_)) {
  auto open = [&](const std::string& device) {
    if (radios_.count(device)) return;
    devices::SerialConfig serial = settings_.serial;
    serial.device = device;
    Radio radio;
    radio.device = std::make_unique<devices::XbeeRssiRadio>(io_, serial, settings_.rssi, log_);
    radios_.emplace(device, std::move(radio));
  };
  open(settings_.serial.device);
  for (const auto& [id, device] : settings_.robot_devices) open(device);
  for (auto& [device, radio] : radios_) radio.device->start();
  schedule_refresh();
  thread_ = std::thread([this] { io_.run(); });
}

XbeeRssiSource::~XbeeRssiSource() {
  // Requests still queued are dropped: the service is stopping. The radios close in their
  // destructors, after the io thread has stopped touching them.
  io_.stop();
  if (thread_.joinable()) thread_.join();
}

void XbeeRssiSource::schedule_refresh() {
  refresh_timer_.expires_after(std::chrono::milliseconds(500));
  refresh_timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec) return;
    refresh_line_counters();
    schedule_refresh();
  });
}

void XbeeRssiSource::measure(const MeasureRequest& request, Done done) {
  asio::post(io_, [this, request, done = std::move(done)]() mutable {
    auto& radio = radios_.at(settings_.device_of(request.robot_id));
    radio.queue.push_back({request, std::move(done)});
    pump(radio);
  });
}

void XbeeRssiSource::pump(Radio& radio) {
  if (radio.busy || radio.queue.empty()) return;
  radio.busy = true;
  auto job = std::make_shared<Job>(std::move(radio.queue.front()));
  radio.queue.pop_front();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counters_.requests;
  }
  radio.device->measure(
      0, [this, &radio, job](const devices::RssiResult& result) { finished(radio, *job, result); });
}

void XbeeRssiSource::finished(Radio& radio, const Job& job, const devices::RssiResult& result) {
  const Measurement m = to_measurement(result);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!m.ok) {
      ++counters_.timeouts;
    } else if (m.partial) {
      ++counters_.partial;
    } else {
      ++counters_.ok;
    }
    counters_.overwritten += static_cast<std::uint64_t>(result.overwritten);
    counters_.db_timeouts += static_cast<std::uint64_t>(result.db_timeouts);
    counters_.outliers += static_cast<std::uint64_t>(result.outliers);
    last_degraded_ = !m.ok || m.partial;
    if (last_degraded_) {
      last_problem_ = "robot " + std::to_string(job.request.robot_id) + " iteration " +
                      std::to_string(job.request.iteration) + ": " + m.detail;
    }
  }
  refresh_line_counters();
  // The radio is free before `done` runs: the callback may be slow (it publishes).
  radio.busy = false;
  if (job.done) job.done(m);
  pump(radio);
}

void XbeeRssiSource::refresh_line_counters() {
  std::uint64_t garbage = 0, bad = 0;
  for (const auto& [device, radio] : radios_) {
    const auto& line = radio.device->link_stats();
    garbage += line.garbage_bytes;
    bad += line.rejected() + radio.device->stats().bad_frames;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  counters_.garbage_bytes = garbage;
  counters_.bad_frames = bad;
}

XbeeSourceCounters XbeeRssiSource::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

SourceStatus XbeeRssiSource::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  SourceStatus s;
  const auto& c = counters_;
  s.degraded = last_degraded_;
  s.dropped = c.garbage_bytes + c.bad_frames;
  s.text = "xbee: " + std::to_string(c.requests) + " request(s): " + std::to_string(c.ok) +
           " ok, " + std::to_string(c.partial) + " partial, " + std::to_string(c.timeouts) +
           " timed out; " + std::to_string(c.overwritten) + " reading(s) overwritten, " +
           std::to_string(c.db_timeouts) + " DB timeout(s), " + std::to_string(s.dropped) +
           " garbage byte(s)/bad frame(s)";
  if (last_degraded_) s.text += "; latest: " + last_problem_;
  return s;
}

std::unique_ptr<RssiSource> make_xbee_rssi_source(const RssiServiceConfig& config) {
  try {
    return std::make_unique<XbeeRssiSource>(config.xbee, devices::spdlog_sink());
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    // The configured port is not there (unplugged, wrong name): the configuration is wrong.
    throw_input_error("rssi xbee backend", "xbee.serial.device", e.what(),
                      config.xbee.serial.device);
  }
}

}  // namespace swarm::rssi
