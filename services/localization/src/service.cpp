#include "swarm/localization/service.hpp"

#include <chrono>
#include <thread>

#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/dds/log_bridge.hpp"
#include "swarm/localization/pose_source.hpp"
#include "swarm/service/health.hpp"

namespace swarm::localization {

RunSummary run(const LocalizationConfig& config, const swarm::service::CommonOptions& options) {
  auto log = spdlog::default_logger();
  swarm::dds::ParticipantOptions po;
  po.domain_id = swarm::service::resolve_domain(options, config.domain);
  po.name = "swarm-localization";
  po.profiles_file = options.dds_profiles;
  swarm::dds::Participant participant(po);
  const std::string run_id = !options.run_id.empty() ? options.run_id : config.run_id;

  auto source = make_pose_source(config, participant);
  swarm::dds::Writer<swarm::msg::RobotPose> writer(participant, swarm::dds::topics::kPoses);
  swarm::service::HealthReporter health(participant, "localization", source->name(), run_id);
  log->info("publishing poses of {} robot(s) at {} Hz on domain {} ({} backend)",
            config.sim.robots.size(), config.rate_hz, po.domain_id, source->name());
  health.set(swarm::service::HealthLevel::Ok, "publishing");

  swarm::Deadline deadline(options.duration_s);
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / config.rate_hz));
  auto next = std::chrono::steady_clock::now();
  RunSummary summary;
  while (!swarm::Shutdown::requested() && !deadline.expired()) {
    const std::int64_t now = swarm::service::wall_ns();
    for (auto& pose : source->poll(now)) {
      pose.header().stamp_ns(swarm::service::wall_ns());
      pose.header().run_id(run_id);
      if (writer.write(pose)) {
        ++summary.published;
        health.count_out();
      }
    }
    next += period;
    const auto now_tp = std::chrono::steady_clock::now();
    if (next < now_tp) next = now_tp;  // fell behind: do not burst to catch up
    swarm::Shutdown::wait_for(deadline.remaining(next - now_tp));
  }
  summary.rejected = source->rejected();
  health.count_rejected(summary.rejected);
  log->info("stopping: {} poses published, {} inputs rejected", summary.published, summary.rejected);
  return summary;
}

}  // namespace swarm::localization
