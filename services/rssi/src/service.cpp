#include "swarm/rssi/service.hpp"

#include <atomic>
#include <chrono>
#include <variant>

#include "swarm/core/log_throttle.hpp"
#include "swarm/core/logging.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/rssi/arrival_tracker.hpp"
#include "swarm/rssi/rssi_source.hpp"
#include "swarm/service/clock.hpp"
#include "swarm/service/health.hpp"
#include "swarm/service/inbox.hpp"
#include "swarm/service/service_context.hpp"
#include "swarm/service/stop_signal.hpp"

namespace swarm::rssi {
namespace {

using SteadyClock = std::chrono::steady_clock;

/// Before sampling, give the transient-local history of rt/swarm/rssi this long to arrive, so a
/// restarted service skips the arrivals it already sampled (a duplicate would only be refused by
/// the optimizer, so this is an economy, not a correctness condition).
constexpr auto kHistoryGrace = std::chrono::milliseconds(250);
/// How often the backend's own account (timeouts, partial samples, line garbage) goes to health.
constexpr auto kSourceStatusPeriod = std::chrono::milliseconds(500);
/// The loop's longest wait for an input.
constexpr auto kIdleWait = std::chrono::milliseconds(20);

/// A measurement that failed: the tracker forgets the arrival, so a repeated status retries it.
struct Release {
  MeasureRequest request;
};

/// What the DDS and backend threads hand to the loop: arrivals, our own samples already on the bus
/// (history), and failed measurements.
using Input = std::variant<swarm::msg::RobotStatus, swarm::msg::RssiSample, Release>;

}  // namespace

class RssiService::Impl {
 public:
  Impl(const RssiServiceConfig& config, const swarm::service::CommonOptions& options)
      : config_(config),
        context_(options, config.domain, config.run_id, config.world.clock, "rssi", config.backend),
        tracker_(config_.world),
        writer_(context_.participant, swarm::dds::topics::kRssi),
        walk_writer_(context_.participant, swarm::dds::topics::kBoundaryRssi),
        // After the writer, so that it is destroyed first: an asynchronous backend's last
        // callbacks still find the writer.
        source_(make_rssi_source(config)),
        history_(context_.participant, swarm::dds::topics::kRssi, inbox_),
        statuses_(
            context_.participant, swarm::dds::topics::kRobotStatus, inbox_,
            [](const swarm::msg::RobotStatus& s) {
              return s.state() == swarm::msg::ROBOT_ARRIVED ||
                     s.state() == swarm::msg::ROBOT_SAMPLING;
            },
            [this] { context_.health.count_in(); }) {}

  SamplingSummary run();
  void stop() {
    context_.stop.request();
    inbox_.wake();
  }

 private:
  void log_start() const;
  void report_source_status();
  std::vector<MeasureRequest> requests_from(std::deque<Input> inputs);
  void on_measurement(const MeasureRequest& request, const Measurement& m);
  swarm::msg::RssiSample sample_of(const MeasureRequest& request, const Measurement& m) const;

  const RssiServiceConfig config_;
  swarm::service::ServiceContext context_;  // participant, run id, clock, health, stop
  ArrivalTracker tracker_;                  // the loop's alone
  swarm::service::Inbox<Input> inbox_;
  // Used by the backend's callbacks: declared (so destroyed) before the backend.
  swarm::LogThrottle problems_;
  std::atomic<std::uint64_t> published_{0}, walk_published_{0}, failed_{0};
  swarm::dds::Writer<swarm::msg::RssiSample> writer_;
  swarm::dds::Writer<swarm::msg::RssiSample> walk_writer_;  // Strategy 2's stops
  std::unique_ptr<RssiSource> source_;
  swarm::service::QueuedReader<swarm::msg::RssiSample, Input> history_;
  swarm::service::QueuedReader<swarm::msg::RobotStatus, Input> statuses_;
  std::uint64_t rejected_ = 0;
  std::uint64_t dropped_reported_ = 0;
  bool degraded_ = false;
};

void RssiService::Impl::log_start() const {
  auto log = spdlog::default_logger();
  if (config_.backend == "xbee") {
    log->info(
        "sampling arrivals of {} robot(s) (xbee backend on {}{}, {} reading(s) per sample, "
        "source {:016X}) on domain {}",
        config_.world.robots.size(), config_.xbee.serial.device,
        config_.xbee.robot_devices.empty()
            ? std::string()
            : " and " + std::to_string(config_.xbee.robot_devices.size()) + " robot radio(s)",
        config_.xbee.rssi.samples_per_request, config_.xbee.rssi.source_address64,
        context_.participant_options.domain_id);
  } else {
    log->info(
        "sampling arrivals of {} robot(s) on {} ({} backend, sensor: {}; {:.2f} dB a reading) "
        "on domain {}",
        config_.world.robots.size(), config_.world.field->describe(), source_->name(),
        sensor::describe(config_.sensor), config_.sensor_model->noise_db(),
        context_.participant_options.domain_id);
  }
}

void RssiService::Impl::report_source_status() {
  const SourceStatus s = source_->status();
  if (s.dropped > dropped_reported_) {
    context_.health.count_rejected(s.dropped - dropped_reported_);
    dropped_reported_ = s.dropped;
  }
  if (s.degraded && !degraded_) spdlog::warn("{}", s.text);
  degraded_ = s.degraded;
  if (!s.text.empty()) {
    context_.health.set(
        degraded_ ? swarm::service::HealthLevel::kWarn : swarm::service::HealthLevel::kOk, s.text);
  }
}

std::vector<MeasureRequest> RssiService::Impl::requests_from(std::deque<Input> inputs) {
  // Samples on the bus first: an arrival taken in the same batch as its sample (a restart's
  // history) is not measured again.
  for (const auto& in : inputs) {
    if (const auto* s = std::get_if<swarm::msg::RssiSample>(&in)) {
      tracker_.mark_published(s->robot_id(), s->iteration());
    } else if (const auto* r = std::get_if<Release>(&in)) {
      tracker_.release(r->request);
    }
  }
  std::vector<MeasureRequest> requests;
  for (const auto& in : inputs) {
    const auto* status = std::get_if<swarm::msg::RobotStatus>(&in);
    if (!status) continue;
    const auto r = tracker_.on_status(*status);
    if (r.verdict == ArrivalTracker::Verdict::kRejected) {
      ++rejected_;
      context_.health.count_rejected();
      if (auto quiet = problems_.admit("status")) {
        spdlog::warn("dropped: {} ({} rejected so far){}", r.problem, rejected_,
                     swarm::LogThrottle::more(*quiet));
      }
    } else if (r.verdict == ArrivalTracker::Verdict::kSample) {
      requests.push_back(r.request);
    }
  }
  return requests;
}

swarm::msg::RssiSample RssiService::Impl::sample_of(const MeasureRequest& request,
                                                    const Measurement& m) const {
  swarm::msg::RssiSample sample;
  sample.header().stamp_ns(context_.clock->now_ns());
  sample.header().run_id(context_.run_id);
  sample.robot_id(request.robot_id);
  sample.iteration(request.iteration);
  sample.position().x_mm(request.position_mm.x());
  sample.position().y_mm(request.position_mm.y());
  sample.rssi_dbm(m.rssi_dbm);
  sample.sample_count(m.sample_count);
  sample.rejected_count(m.rejected_count);
  sample.spread_db(m.spread_db);
  sample.source(source_->source_of(request.robot_id));
  sample.walk_point(request.walk_point);
  return sample;
}

// On the loop thread (sim) or the backend's (xbee): publishes at once; the tracker is only told
// through the inbox.
void RssiService::Impl::on_measurement(const MeasureRequest& request, const Measurement& m) {
  if (!m.ok) {
    ++failed_;
    if (auto quiet = problems_.admit("no reading")) {
      spdlog::warn("robot {} iteration {}: no reading: {}{}", request.robot_id, request.iteration,
                   m.detail, swarm::LogThrottle::more(*quiet));
    }
    inbox_.push(Release{request});
    return;
  }
  const bool walk = request.walk_point > 0;
  if (!(walk ? walk_writer_ : writer_).write(sample_of(request, m))) {
    spdlog::error("robot {} iteration {}: the sample could not be published", request.robot_id,
                  request.iteration);
    inbox_.push(Release{request});
    return;
  }
  ++(walk ? walk_published_ : published_);
  context_.health.count_out();
  spdlog::info("robot {} iteration {}{}: {:.2f} dBm at ({:.1f}, {:.1f}), {} reading(s){}{}",
               request.robot_id, request.iteration,
               walk ? fmt::format(" walk point {}", request.walk_point) : std::string(), m.rssi_dbm,
               request.position_mm.x(), request.position_mm.y(), m.sample_count,
               m.partial ? ", partial: " : "", m.detail);
}

SamplingSummary RssiService::Impl::run() {
  log_start();
  context_.health.set(swarm::service::HealthLevel::kOk, "waiting for arrivals");
  const auto started = SteadyClock::now();
  auto last_status = started;
  while (!context_.stop.requested()) {
    if (SteadyClock::now() - last_status >= kSourceStatusPeriod) {
      last_status = SteadyClock::now();
      report_source_status();
    }
    if (SteadyClock::now() - started < kHistoryGrace) {
      swarm::Shutdown::wait_for(kIdleWait);
      continue;
    }
    for (const auto& request : requests_from(inbox_.take(kIdleWait))) {
      source_->measure(request,
                       [this, request](const Measurement& m) { on_measurement(request, m); });
    }
  }
  SamplingSummary summary{published_.load(), rejected_, failed_.load(), walk_published_.load()};
  spdlog::info(
      "stopping: {} sample(s) and {} walk reading(s) published, {} status(es) rejected, {} "
      "measurement(s) failed",
      summary.samples, summary.walk_readings, summary.rejected, summary.failed);
  if (const SourceStatus s = source_->status(); !s.text.empty()) spdlog::info("{}", s.text);
  return summary;
}

RssiService::RssiService(const RssiServiceConfig& config,
                         const swarm::service::CommonOptions& options)
    : impl_(std::make_unique<Impl>(config, options)) {}
RssiService::~RssiService() = default;
SamplingSummary RssiService::run() { return impl_->run(); }
void RssiService::stop() { impl_->stop(); }

}  // namespace swarm::rssi
