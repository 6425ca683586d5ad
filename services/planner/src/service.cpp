#include "swarm/planner/service.hpp"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <set>

#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/planner/arrivals.hpp"
#include "swarm/planner/iteration_planner.hpp"
#include "swarm/service/clock.hpp"
#include "swarm/service/health.hpp"

namespace swarm::planner {
namespace {

using SteadyClock = std::chrono::steady_clock;

/// What the DDS callbacks hand to the planning loop.
struct Inbox {
  std::mutex mutex;
  std::condition_variable wake;
  Positions poses;
  std::optional<swarm::msg::IterationTargets> targets;  // the latest, not yet planned
  SteadyClock::time_point targets_at;
  std::uint64_t targets_received =
      0;                 // counts arrivals, so the loop never sleeps on unseen targets
  ArrivalBook arrivals;  // where the gateway says each robot stopped
  std::uint64_t arrivals_received = 0;
  std::uint64_t bad_poses = 0;
};

constexpr std::size_t kMaxProblemLinesPerIteration = 10;  // the log stays readable on bad input

}  // namespace

RunSummary run(const PlannerConfig& config, const swarm::service::CommonOptions& options) {
  auto log = spdlog::default_logger();
  const IterationPlanner planner(config);  // before DDS: a bad map or option fails fast
  const auto po = swarm::service::participant_options(options, config.domain, "swarm-planner");
  swarm::dds::Participant participant(po);
  const std::string run_id = swarm::service::resolve_run_id(options, config.run_id);
  auto clock = swarm::service::make_clock(config.world.clock, participant);
  swarm::service::HealthReporter health(participant, "planner", "", run_id);

  Inbox inbox;
  swarm::dds::Writer<swarm::msg::IterationPlan> writer(participant, swarm::dds::topics::kPlans);
  swarm::dds::Reader<swarm::msg::RobotPose> poses(
      participant, swarm::dds::topics::kPoses,
      [&](const swarm::msg::RobotPose& p, const eprosima::fastdds::dds::SampleInfo&) {
        health.count_in();
        std::lock_guard<std::mutex> lock(inbox.mutex);
        if (!std::isfinite(p.x_mm()) || !std::isfinite(p.y_mm())) {
          ++inbox.bad_poses;
          return;
        }
        inbox.poses[p.robot_id()] = {p.x_mm(), p.y_mm()};
      });
  swarm::dds::Reader<swarm::msg::RobotStatus> statuses(
      participant, swarm::dds::topics::kRobotStatus,
      [&](const swarm::msg::RobotStatus& s, const eprosima::fastdds::dds::SampleInfo&) {
        if (s.state() != swarm::msg::ROBOT_ARRIVED) return;
        health.count_in();
        {
          std::lock_guard<std::mutex> lock(inbox.mutex);
          inbox.arrivals.on_arrival(s.header().run_id().to_string(), s.robot_id(), s.iteration(),
                                    {s.position().x_mm(), s.position().y_mm()});
          ++inbox.arrivals_received;
        }
        inbox.wake.notify_one();
      });
  swarm::dds::Reader<swarm::msg::IterationTargets> targets(
      participant, swarm::dds::topics::kTargets,
      [&](const swarm::msg::IterationTargets& t, const eprosima::fastdds::dds::SampleInfo&) {
        health.count_in();
        {
          std::lock_guard<std::mutex> lock(inbox.mutex);
          inbox.targets = t;
          inbox.targets_at = SteadyClock::now();
          ++inbox.targets_received;
        }
        inbox.wake.notify_one();
      });

  log->info(
      "planning with {} for {} robot(s) among {} obstacle(s) (collision avoidance {}{}) on "
      "domain {}",
      planning::to_string(config.options.strategy), config.world.robots.size(),
      config.world.obstacles->obstacles().size(), config.options.collision_avoidance ? "on" : "off",
      planner.pass_through() ? ": targets pass through unchanged" : "", po.domain_id);
  health.set(swarm::service::HealthLevel::Ok, "waiting for targets");

  const auto started = SteadyClock::now();
  const auto pose_wait = std::chrono::milliseconds(config.pose_wait_ms);
  const auto arrival_wait = std::chrono::milliseconds(config.arrival_wait_ms);
  std::set<std::uint32_t>
      waited_out;  // robots whose first pose never came: planned from their start
  IterationGate gate;
  RunSummary summary;
  std::uint64_t bad_poses_counted = 0;
  std::uint64_t targets_seen = 0, arrivals_seen = 0;
  swarm::Deadline deadline(options.duration_s);
  while (!swarm::Shutdown::requested() && !deadline.expired()) {
    std::optional<swarm::msg::IterationTargets> job;
    Positions positions;
    {
      std::unique_lock<std::mutex> lock(inbox.mutex);
      // New targets (also when they came while it was planning) and arrivals wake the loop at
      // once; otherwise it looks every 20 ms (shutdown, the waits for poses and arrivals).
      inbox.wake.wait_for(lock, std::chrono::milliseconds(20), [&] {
        return inbox.targets_received != targets_seen || inbox.arrivals_received != arrivals_seen;
      });
      targets_seen = inbox.targets_received;
      arrivals_seen = inbox.arrivals_received;
      if (inbox.bad_poses > bad_poses_counted) {
        health.count_rejected(inbox.bad_poses - bad_poses_counted);
        summary.rejected += inbox.bad_poses - bad_poses_counted;
        log->warn("{} pose(s) with non-finite positions dropped so far", inbox.bad_poses);
        bad_poses_counted = inbox.bad_poses;
      }
      if (!inbox.targets) continue;
      const auto& t = *inbox.targets;
      const auto verdict = gate.check(t.header().run_id().to_string(), t.iteration());
      if (verdict != IterationGate::Verdict::kPlan) {
        log->debug("targets of iteration {} {}", t.iteration(),
                   verdict == IterationGate::Verdict::kStale ? "are stale" : "are already planned");
        inbox.targets.reset();
        continue;
      }
      // The world's robots the targets name (others are held outside planning).
      std::vector<std::uint32_t> in_world;
      for (const auto& target : t.targets()) {
        if (config.world.index_of(target.robot_id()) >= 0) in_world.push_back(target.robot_id());
      }
      // Wait (once per robot) for the first pose of every one of them.
      std::vector<std::uint32_t> missing;
      for (const auto id : in_world) {
        if (!inbox.poses.count(id) && !waited_out.count(id)) missing.push_back(id);
      }
      if (!missing.empty()) {
        if (SteadyClock::now() - std::max(started, inbox.targets_at) < pose_wait) continue;
        for (const auto id : missing) {
          log->warn("no pose of robot {} within {} ms: planning from its world start", id,
                    config.pose_wait_ms);
          waited_out.insert(id);
        }
      }
      // Plan from where every robot stopped in the previous iteration (arrivals.hpp). Its arrival
      // normally comes before the targets (one hop against three); a late one is waited for.
      const std::string run = t.header().run_id().to_string();
      const auto late = inbox.arrivals.missing(run, t.iteration(), in_world);
      if (!late.empty()) {
        if (SteadyClock::now() - std::max(started, inbox.targets_at) < arrival_wait) continue;
        std::string ids;
        for (const auto id : late) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
        log->warn(
            "iteration {}: no arrival of robot(s) {} from iteration {} within {} ms: planned "
            "from their latest poses",
            t.iteration(), ids, t.iteration() - 1, config.arrival_wait_ms);
      }
      job = std::move(inbox.targets);
      inbox.targets.reset();
      positions = inbox.poses;
      inbox.arrivals.apply(run, t.iteration(), positions);
    }

    const PlanOutcome outcome = planner.plan(*job, positions);
    auto message = outcome.message;
    message.header().stamp_ns(clock->now_ns());
    message.header().run_id(run_id.empty() ? job->header().run_id().to_string() : run_id);
    for (std::size_t i = 0; i < outcome.problems.size() && i < kMaxProblemLinesPerIteration; ++i) {
      log->warn("{}", outcome.problems[i]);
    }
    if (outcome.problems.size() > kMaxProblemLinesPerIteration) {
      log->warn("iteration {}: {} more problem(s) not shown", job->iteration(),
                outcome.problems.size() - kMaxProblemLinesPerIteration);
    }
    for (const auto& note : outcome.notes) log->debug("{}", note);
    health.count_rejected(outcome.rejected);
    summary.rejected += outcome.rejected;
    if (!writer.write(message)) {
      log->error("iteration {}: the plan could not be published", job->iteration());
      health.set(swarm::service::HealthLevel::Error, "cannot publish plans");
      continue;  // not marked planned: the next targets sample (or a restart) tries again
    }
    gate.mark_planned(job->header().run_id().to_string(), job->iteration());
    ++summary.plans;
    health.count_out();
    std::size_t moved = 0;
    for (const auto& p : message.plans())
      moved += p.decision() != swarm::msg::DECISION_DIRECT ? 1 : 0;
    log->info("iteration {}: plan for {} robot(s), {}, {} changed by the planner{}",
              job->iteration(), message.plans().size(),
              message.sequential() ? "sequential" : "simultaneous", moved,
              outcome.fallback ? " (fallback: every robot holds)" : "");
    health.set(
        outcome.fallback ? swarm::service::HealthLevel::Warn : swarm::service::HealthLevel::Ok,
        "planned iteration " + std::to_string(job->iteration()) +
            (outcome.fallback ? " (fallback: every robot holds)" : ""));
  }
  log->info("stopping: {} plan(s) published, {} input(s) rejected", summary.plans,
            summary.rejected);
  return summary;
}

}  // namespace swarm::planner
