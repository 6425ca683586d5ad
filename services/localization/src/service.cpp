#include "swarm/localization/service.hpp"

#include <algorithm>
#include <chrono>

#include "swarm/core/logging.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/localization/pose_source.hpp"
#include "swarm/service/clock.hpp"
#include "swarm/service/health.hpp"
#include "swarm/service/service_context.hpp"
#include "swarm/service/stop_signal.hpp"

namespace swarm::localization {

namespace {
using Steady = std::chrono::steady_clock;
// An event-driven source is waited on for at most this long, so a signal or the deadline is
// noticed promptly (Shutdown::wait_for cannot wake a socket wait).
constexpr std::chrono::milliseconds kMaxInputWait{20};
// A changed health message at the same level is published at most this often (the level itself
// is published at once): a rate in the message would otherwise publish health on every tick.
constexpr std::chrono::seconds kMessageRefresh{1};

const char* level_name(swarm::service::HealthLevel level) {
  switch (level) {
    case swarm::service::HealthLevel::kOk:
      return "OK";
    case swarm::service::HealthLevel::kWarn:
      return "WARN";
    default:
      return "ERROR";
  }
}
}  // namespace

class LocalizationService::Impl {
 public:
  Impl(const LocalizationConfig& config, const swarm::service::CommonOptions& options)
      : config_(config),
        // No clock of its own: the sim backend follows the run's clock itself (it stamps poses).
        context_(options, config.domain, config.run_id, std::nullopt, "localization",
                 config.backend),
        source_(make_pose_source(config, context_.participant)),
        writer_(context_.participant, swarm::dds::topics::kPoses),
        period_(std::chrono::duration_cast<Steady::duration>(
            std::chrono::duration<double>(1.0 / config.rate_hz))) {}

  LocalizationSummary run();
  void stop() { context_.stop.request(); }

 private:
  bool event_driven() const { return source_->cadence() == Cadence::kEventDriven; }
  void log_start() const;
  void publish(std::vector<swarm::msg::RobotPose> poses);
  void count_inputs();
  void report_health();
  void wait_for_next(Steady::time_point next_tick);

  const LocalizationConfig config_;
  swarm::service::ServiceContext context_;  // participant, run id, health, stop
  std::unique_ptr<PoseSource> source_;
  swarm::dds::Writer<swarm::msg::RobotPose> writer_;
  const Steady::duration period_;
  LocalizationSummary summary_;
  std::uint64_t rejected_counted_ = 0, received_counted_ = 0;
  swarm::service::HealthLevel last_level_ = swarm::service::HealthLevel::kStopping;
  std::string last_message_;
  Steady::time_point last_set_{};
};

void LocalizationService::Impl::log_start() const {
  if (event_driven()) {
    spdlog::info(
        "publishing poses of {} as datagrams arrive, on domain {} ({} backend, health every {} s)",
        source_->describe(), context_.participant_options.domain_id, source_->name(),
        1.0 / config_.rate_hz);
  } else {
    spdlog::info("publishing poses of {} at {} Hz on domain {} ({} backend)", source_->describe(),
                 config_.rate_hz, context_.participant_options.domain_id, source_->name());
  }
}

void LocalizationService::Impl::publish(std::vector<swarm::msg::RobotPose> poses) {
  for (auto& pose : poses) {
    if (pose.header().stamp_ns() == 0) pose.header().stamp_ns(swarm::service::wall_ns());
    pose.header().run_id(context_.run_id);
    if (writer_.write(pose)) {
      ++summary_.published;
      context_.health.count_out();
    }
  }
}

// The source's counters since the last report, into health (the STOPPING report has the totals).
void LocalizationService::Impl::count_inputs() {
  const std::uint64_t rejected = source_->rejected(), received = source_->received();
  context_.health.count_rejected(rejected - rejected_counted_);
  context_.health.count_in(received - received_counted_);
  rejected_counted_ = rejected;
  received_counted_ = received;
}

void LocalizationService::Impl::report_health() {
  count_inputs();
  const SourceStatus status = source_->status(swarm::service::wall_ns());
  const auto now = Steady::now();
  if (status.level == last_level_ &&
      (status.message == last_message_ || now - last_set_ < kMessageRefresh)) {
    return;
  }
  context_.health.set(status.level, status.message);
  if (status.level != last_level_ && last_level_ != swarm::service::HealthLevel::kStopping) {
    const bool ok = status.level == swarm::service::HealthLevel::kOk;
    spdlog::log(ok ? spdlog::level::info : spdlog::level::warn, "health {}: {}",
                level_name(status.level), status.message);
  }
  last_level_ = status.level;
  last_message_ = status.message;
  last_set_ = now;
}

// Until the next tick: an event-driven source is waited on and whatever arrived is published at
// once; a periodic one sleeps.
void LocalizationService::Impl::wait_for_next(Steady::time_point next_tick) {
  const auto until_tick = std::max(Steady::duration::zero(), next_tick - Steady::now());
  if (event_driven()) {
    source_->wait_for_input(
        context_.stop.remaining(std::min<std::chrono::nanoseconds>(until_tick, kMaxInputWait)));
    publish(source_->poll(swarm::service::wall_ns()));
  } else {
    swarm::Shutdown::wait_for(
        context_.stop.remaining(std::min<std::chrono::nanoseconds>(until_tick, kMaxInputWait)));
  }
}

LocalizationSummary LocalizationService::Impl::run() {
  log_start();
  // Each 1/rate_hz tick: a periodic source's poses, and health.
  auto next_tick = Steady::now();
  while (!context_.stop.requested()) {
    if (Steady::now() >= next_tick) {
      if (!event_driven()) publish(source_->poll(swarm::service::wall_ns()));
      report_health();
      next_tick += period_;
      const auto now = Steady::now();
      if (next_tick < now) next_tick = now;  // fell behind: do not burst to catch up
    }
    wait_for_next(next_tick);
  }
  summary_.rejected = source_->rejected();
  count_inputs();
  spdlog::info("stopping: {} poses published, {} inputs rejected", summary_.published,
               summary_.rejected);
  return summary_;
}

LocalizationService::LocalizationService(const LocalizationConfig& config,
                                         const swarm::service::CommonOptions& options)
    : impl_(std::make_unique<Impl>(config, options)) {}
LocalizationService::~LocalizationService() = default;
LocalizationSummary LocalizationService::run() { return impl_->run(); }
void LocalizationService::stop() { impl_->stop(); }

}  // namespace swarm::localization
