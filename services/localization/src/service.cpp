#include "swarm/localization/service.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/dds/log_bridge.hpp"
#include "swarm/localization/pose_source.hpp"
#include "swarm/service/health.hpp"

namespace swarm::localization {

namespace {
using Steady = std::chrono::steady_clock;
// An event-driven source is waited on for at most this long, so a signal or the deadline is
// noticed promptly (Shutdown::wait_for cannot wake a socket wait).
constexpr std::chrono::milliseconds kMaxInputWait{20};
// A changed health message at the same level is published at most this often (the level itself
// is published at once): a rate in the message would otherwise publish health on every tick.
constexpr std::chrono::seconds kMessageRefresh{1};
}  // namespace

RunSummary run(const LocalizationConfig& config, const swarm::service::CommonOptions& options) {
  auto log = spdlog::default_logger();
  const auto po = swarm::service::participant_options(options, config.domain, "swarm-localization");
  swarm::dds::Participant participant(po);
  const std::string run_id = swarm::service::resolve_run_id(options, config.run_id);

  auto source = make_pose_source(config, participant);
  const bool event_driven = source->cadence() == Cadence::EventDriven;
  swarm::dds::Writer<swarm::msg::RobotPose> writer(participant, swarm::dds::topics::kPoses);
  swarm::service::HealthReporter health(participant, "localization", source->name(), run_id);
  if (event_driven) {
    log->info(
        "publishing poses of {} as datagrams arrive, on domain {} ({} backend, health every {} s)",
        source->describe(), po.domain_id, source->name(), 1.0 / config.rate_hz);
  } else {
    log->info("publishing poses of {} at {} Hz on domain {} ({} backend)", source->describe(),
              config.rate_hz, po.domain_id, source->name());
  }

  RunSummary summary;
  auto publish = [&](std::vector<swarm::msg::RobotPose> poses) {
    for (auto& pose : poses) {
      if (pose.header().stamp_ns() == 0) pose.header().stamp_ns(swarm::service::wall_ns());
      pose.header().run_id(run_id);
      if (writer.write(pose)) {
        ++summary.published;
        health.count_out();
      }
    }
  };

  std::uint64_t rejected_counted = 0, received_counted = 0;
  auto last_level = swarm::service::HealthLevel::Stopping;
  std::string last_message;
  Steady::time_point last_set{};
  auto report_health = [&] {
    const std::uint64_t rejected = source->rejected(), received = source->received();
    health.count_rejected(rejected - rejected_counted);
    health.count_in(received - received_counted);
    rejected_counted = rejected;
    received_counted = received;
    const SourceStatus status = source->status(swarm::service::wall_ns());
    const auto now = Steady::now();
    if (status.level != last_level ||
        (status.message != last_message && now - last_set >= kMessageRefresh)) {
      health.set(status.level, status.message);
      if (status.level != last_level && last_level != swarm::service::HealthLevel::Stopping) {
        const bool ok = status.level == swarm::service::HealthLevel::Ok;
        log->log(ok ? spdlog::level::info : spdlog::level::warn, "health {}: {}",
                 ok                                                  ? "OK"
                 : status.level == swarm::service::HealthLevel::Warn ? "WARN"
                                                                     : "ERROR",
                 status.message);
      }
      last_level = status.level;
      last_message = status.message;
      last_set = now;
    }
  };

  // Each 1/rate_hz tick: a periodic source's poses, and health. In between, an event-driven
  // source is waited on and whatever arrived is published at once.
  swarm::Deadline deadline(options.duration_s);
  const auto period = std::chrono::duration_cast<Steady::duration>(
      std::chrono::duration<double>(1.0 / config.rate_hz));
  auto next_tick = Steady::now();
  while (!swarm::Shutdown::requested() && !deadline.expired()) {
    if (Steady::now() >= next_tick) {
      if (!event_driven) publish(source->poll(swarm::service::wall_ns()));
      report_health();
      next_tick += period;
      const auto now_tp = Steady::now();
      if (next_tick < now_tp) next_tick = now_tp;  // fell behind: do not burst to catch up
    }
    const auto until_tick = std::max(Steady::duration::zero(), next_tick - Steady::now());
    if (event_driven) {
      source->wait_for_input(
          deadline.remaining(std::min<std::chrono::nanoseconds>(until_tick, kMaxInputWait)));
      publish(source->poll(swarm::service::wall_ns()));
    } else {
      swarm::Shutdown::wait_for(deadline.remaining(until_tick));
    }
  }
  summary.rejected = source->rejected();
  health.count_rejected(summary.rejected - rejected_counted);
  health.count_in(source->received() - received_counted);  // the STOPPING report has the totals
  log->info("stopping: {} poses published, {} inputs rejected", summary.published,
            summary.rejected);
  return summary;
}

}  // namespace swarm::localization
