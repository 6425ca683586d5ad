#include "swarm/rssi/service.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>

#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/rssi/arrival_tracker.hpp"
#include "swarm/rssi/rssi_source.hpp"
#include "swarm/service/clock.hpp"
#include "swarm/service/health.hpp"

namespace swarm::rssi {
namespace {

using SteadyClock = std::chrono::steady_clock;

/// Before sampling, give the transient-local history of rt/swarm/rssi this long to arrive, so a
/// restarted service skips the arrivals it already sampled (a duplicate would only be refused by
/// the optimizer, so this is an economy, not a correctness condition).
constexpr auto kHistoryGrace = std::chrono::milliseconds(250);

/// Logs the first few of a kind of problem, then every hundredth: bad input cannot flood the log.
bool worth_logging(std::uint64_t count) { return count <= 10 || count % 100 == 0; }

}  // namespace

RunSummary run(const RssiServiceConfig& config, const swarm::service::CommonOptions& options) {
  auto log = spdlog::default_logger();
  const auto po = swarm::service::participant_options(options, config.domain, "swarm-rssi");
  swarm::dds::Participant participant(po);
  const std::string run_id = swarm::service::resolve_run_id(options, config.run_id);
  auto clock = swarm::service::make_clock(config.world.clock, participant);
  swarm::service::HealthReporter health(participant, "rssi", config.backend, run_id);

  std::mutex mutex;  // guards tracker and arrivals
  std::condition_variable wake;
  ArrivalTracker tracker(config.world);
  std::deque<swarm::msg::RobotStatus> arrivals;
  std::uint64_t arrivals_received = 0, arrivals_seen = 0;  // guarded by mutex
  std::atomic<std::uint64_t> published{0}, failed{0};
  std::uint64_t rejected = 0;

  swarm::dds::Writer<swarm::msg::RssiSample> writer(participant, swarm::dds::topics::kRssi);
  // Made after the writer so that it is destroyed first: an asynchronous backend's last callbacks
  // still find the writer.
  auto source = make_rssi_source(config);
  swarm::dds::Reader<swarm::msg::RssiSample> history(
      participant, swarm::dds::topics::kRssi,
      [&](const swarm::msg::RssiSample& s, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex);
        tracker.mark_published(s.robot_id(), s.iteration());
      });
  swarm::dds::Reader<swarm::msg::RobotStatus> status(
      participant, swarm::dds::topics::kRobotStatus,
      [&](const swarm::msg::RobotStatus& s, const eprosima::fastdds::dds::SampleInfo&) {
        health.count_in();
        if (s.state() != swarm::msg::ROBOT_ARRIVED) return;
        {
          std::lock_guard<std::mutex> lock(mutex);
          arrivals.push_back(s);
          ++arrivals_received;
        }
        wake.notify_one();
      });

  if (config.backend == "xbee") {
    log->info(
        "sampling arrivals of {} robot(s) (xbee backend on {}{}, {} reading(s) per sample, "
        "source {:016X}) on domain {}",
        config.world.robots.size(), config.xbee.serial.device,
        config.xbee.robot_devices.empty()
            ? std::string()
            : " and " + std::to_string(config.xbee.robot_devices.size()) + " robot radio(s)",
        config.xbee.rssi.samples_per_request, config.xbee.rssi.source_address64, po.domain_id);
  } else {
    log->info(
        "sampling arrivals of {} robot(s) on {} ({} backend, {} reading(s) per sample, noise "
        "{} dB{}) on domain {}",
        config.world.robots.size(), config.world.field->describe(), source->name(), config.samples,
        config.noise_db, config.quantize_dbm ? ", whole dBm" : "", po.domain_id);
  }
  health.set(swarm::service::HealthLevel::Ok, "waiting for arrivals");

  const auto started = SteadyClock::now();
  auto last_status = started;
  std::uint64_t dropped_reported = 0;
  bool degraded = false;
  swarm::Deadline deadline(options.duration_s);
  while (!swarm::Shutdown::requested() && !deadline.expired()) {
    if (SteadyClock::now() - last_status >= std::chrono::milliseconds(500)) {
      // The backend's own trouble (timeouts, partial samples, line garbage) goes into health.
      last_status = SteadyClock::now();
      const SourceStatus s = source->status();
      if (s.dropped > dropped_reported) {
        health.count_rejected(s.dropped - dropped_reported);
        dropped_reported = s.dropped;
      }
      if (s.degraded && !degraded) log->warn("{}", s.text);
      degraded = s.degraded;
      if (!s.text.empty()) {
        health.set(degraded ? swarm::service::HealthLevel::Warn : swarm::service::HealthLevel::Ok,
                   s.text);
      }
    }
    std::vector<MeasureRequest> requests;
    {
      std::unique_lock<std::mutex> lock(mutex);
      // An arrival wakes the loop at once, also one that came while it was measuring.
      wake.wait_for(lock, std::chrono::milliseconds(20),
                    [&] { return arrivals_received != arrivals_seen; });
      arrivals_seen = arrivals_received;
      if (SteadyClock::now() - started < kHistoryGrace) continue;
      while (!arrivals.empty()) {
        const auto s = std::move(arrivals.front());
        arrivals.pop_front();
        const auto r = tracker.on_status(s);
        if (r.verdict == ArrivalTracker::Verdict::kRejected) {
          ++rejected;
          health.count_rejected();
          if (worth_logging(rejected))
            log->warn("dropped: {} ({} rejected so far)", r.problem, rejected);
        } else if (r.verdict == ArrivalTracker::Verdict::kSample) {
          requests.push_back(r.request);
        }
      }
    }
    for (const auto& request : requests) {
      source->measure(request, [&, request](const Measurement& m) {
        if (!m.ok) {
          const auto n = ++failed;
          if (worth_logging(n)) {
            log->warn("robot {} iteration {}: no reading: {}", request.robot_id, request.iteration,
                      m.detail);
          }
          std::lock_guard<std::mutex> lock(mutex);
          tracker.release(request.robot_id, request.iteration);
          return;
        }
        swarm::msg::RssiSample sample;
        sample.header().stamp_ns(clock->now_ns());
        sample.header().run_id(run_id);
        sample.robot_id(request.robot_id);
        sample.iteration(request.iteration);
        sample.position().x_mm(request.position_mm.x());
        sample.position().y_mm(request.position_mm.y());
        sample.rssi_dbm(m.rssi_dbm);
        sample.sample_count(m.sample_count);
        sample.rejected_count(m.rejected_count);
        sample.spread_db(m.spread_db);
        sample.source(source->source_of(request.robot_id));
        if (!writer.write(sample)) {
          log->error("robot {} iteration {}: the sample could not be published", request.robot_id,
                     request.iteration);
          std::lock_guard<std::mutex> lock(mutex);
          tracker.release(request.robot_id, request.iteration);
          return;
        }
        ++published;
        health.count_out();
        log->info("robot {} iteration {}: {:.2f} dBm at ({:.1f}, {:.1f}), {} reading(s){}{}",
                  request.robot_id, request.iteration, m.rssi_dbm, request.position_mm.x(),
                  request.position_mm.y(), m.sample_count, m.partial ? ", partial: " : "",
                  m.detail);
      });
    }
  }
  RunSummary summary{published.load(), rejected, failed.load()};
  log->info("stopping: {} sample(s) published, {} status(es) rejected, {} measurement(s) failed",
            summary.samples, summary.rejected, summary.failed);
  if (const SourceStatus s = source->status(); !s.text.empty()) log->info("{}", s.text);
  return summary;
}

}  // namespace swarm::rssi
