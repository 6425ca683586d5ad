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
  std::uint64_t targets_received = 0;  // counts arrivals, so the loop never sleeps on unseen ones
  std::uint64_t bad_poses = 0;
};

constexpr std::size_t kMaxProblemLinesPerIteration = 10;  // the log stays readable on bad input

/// The world's robots the targets name without a finite start (a producer that does not know
/// where they stand): they are planned from their poses, which may still have to come.
std::vector<std::uint32_t> planned_from_poses(const world::World& world,
                                              const swarm::msg::IterationTargets& targets) {
  std::vector<std::uint32_t> out;
  for (const auto& t : targets.targets()) {
    const bool finite = std::isfinite(t.start().x_mm()) && std::isfinite(t.start().y_mm());
    if (world.index_of(t.robot_id()) >= 0 && !(t.has_start() && finite)) {
      out.push_back(t.robot_id());
    }
  }
  return out;
}

/// The planning loop's side of the inbox: which targets to plan next, and when.
class JobQueue {
 public:
  JobQueue(const PlannerConfig& config, Inbox& inbox, swarm::service::HealthReporter& health,
           RunSummary& summary)
      : config_(config), inbox_(inbox), health_(health), summary_(summary) {}

  /// Waits up to 20 ms for new targets; returns the targets to plan now with the poses to plan
  /// them with, or nothing (no new targets, already planned, or a first pose still awaited).
  std::optional<std::pair<swarm::msg::IterationTargets, Positions>> next() {
    auto log = spdlog::default_logger();
    std::unique_lock<std::mutex> lock(inbox_.mutex);
    // New targets (also when they came while it was planning) wake the loop at once; otherwise it
    // looks every 20 ms (shutdown, the wait for first poses).
    inbox_.wake.wait_for(lock, std::chrono::milliseconds(20),
                         [&] { return inbox_.targets_received != targets_seen_; });
    targets_seen_ = inbox_.targets_received;
    count_bad_poses();
    if (!inbox_.targets) return std::nullopt;
    const auto& t = *inbox_.targets;
    const auto verdict = gate_.check(t.header().run_id().to_string(), t.iteration());
    if (verdict != IterationGate::Verdict::kPlan) {
      log->debug("targets of iteration {} {}", t.iteration(),
                 verdict == IterationGate::Verdict::kStale ? "are stale" : "are already planned");
      inbox_.targets.reset();
      return std::nullopt;
    }
    if (!first_poses_in(t)) return std::nullopt;
    std::pair<swarm::msg::IterationTargets, Positions> job{std::move(*inbox_.targets),
                                                           inbox_.poses};
    inbox_.targets.reset();
    return job;
  }

  void mark_planned(const swarm::msg::IterationTargets& t) {
    gate_.mark_planned(t.header().run_id().to_string(), t.iteration());
  }

 private:
  void count_bad_poses() {
    if (inbox_.bad_poses <= bad_poses_counted_) return;
    health_.count_rejected(inbox_.bad_poses - bad_poses_counted_);
    summary_.rejected += inbox_.bad_poses - bad_poses_counted_;
    spdlog::default_logger()->warn("{} pose(s) with non-finite positions dropped so far",
                                   inbox_.bad_poses);
    bad_poses_counted_ = inbox_.bad_poses;
  }

  /// A robot planned from its pose is waited for (once per robot, up to pose_wait_ms after the
  /// targets came) until its first pose is in; after that it is planned from its world start.
  bool first_poses_in(const swarm::msg::IterationTargets& t) {
    std::vector<std::uint32_t> missing;
    for (const auto id : planned_from_poses(config_.world, t)) {
      if (!inbox_.poses.count(id) && !waited_out_.count(id)) missing.push_back(id);
    }
    if (missing.empty()) return true;
    const auto pose_wait = std::chrono::milliseconds(config_.pose_wait_ms);
    if (SteadyClock::now() - std::max(started_, inbox_.targets_at) < pose_wait) return false;
    for (const auto id : missing) {
      spdlog::default_logger()->warn(
          "no pose of robot {} within {} ms: planning from its world "
          "start",
          id, config_.pose_wait_ms);
      waited_out_.insert(id);
    }
    return true;
  }

  const PlannerConfig& config_;
  Inbox& inbox_;
  swarm::service::HealthReporter& health_;
  RunSummary& summary_;
  const SteadyClock::time_point started_ = SteadyClock::now();
  IterationGate gate_;
  std::set<std::uint32_t> waited_out_;  // robots whose first pose never came
  std::uint64_t targets_seen_ = 0;
  std::uint64_t bad_poses_counted_ = 0;
};

/// The planner's problems (capped per iteration) and notes, into the log.
void log_outcome(const PlanOutcome& outcome, std::uint32_t iteration) {
  auto log = spdlog::default_logger();
  for (std::size_t i = 0; i < outcome.problems.size() && i < kMaxProblemLinesPerIteration; ++i) {
    log->warn("{}", outcome.problems[i]);
  }
  if (outcome.problems.size() > kMaxProblemLinesPerIteration) {
    log->warn("iteration {}: {} more problem(s) not shown", iteration,
              outcome.problems.size() - kMaxProblemLinesPerIteration);
  }
  for (const auto& note : outcome.notes) log->debug("{}", note);
}

/// One published plan in the log and in health.
void report_published(const swarm::msg::IterationPlan& message, bool fallback,
                      swarm::service::HealthReporter& health) {
  std::size_t moved = 0;
  for (const auto& p : message.plans()) {
    moved += p.decision() != swarm::msg::DECISION_DIRECT ? 1 : 0;
  }
  const std::string held = fallback ? " (fallback: every robot holds)" : "";
  spdlog::default_logger()->info(
      "iteration {}: plan for {} robot(s), {}, {} changed by the "
      "planner{}",
      message.iteration(), message.plans().size(),
      message.sequential() ? "sequential" : "simultaneous", moved, held);
  health.count_out();
  health.set(fallback ? swarm::service::HealthLevel::Warn : swarm::service::HealthLevel::Ok,
             "planned iteration " + std::to_string(message.iteration()) + held);
}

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

  RunSummary summary;
  JobQueue queue(config, inbox, health, summary);
  swarm::Deadline deadline(options.duration_s);
  while (!swarm::Shutdown::requested() && !deadline.expired()) {
    const auto job = queue.next();
    if (!job) continue;
    const auto& [job_targets, positions] = *job;
    const PlanOutcome outcome = planner.plan(job_targets, positions);
    auto message = outcome.message;
    message.header().stamp_ns(clock->now_ns());
    message.header().run_id(run_id.empty() ? job_targets.header().run_id().to_string() : run_id);
    log_outcome(outcome, job_targets.iteration());
    health.count_rejected(outcome.rejected);
    summary.rejected += outcome.rejected;
    if (!writer.write(message)) {
      log->error("iteration {}: the plan could not be published", job_targets.iteration());
      health.set(swarm::service::HealthLevel::Error, "cannot publish plans");
      continue;  // not marked planned: the next targets sample (or a restart) tries again
    }
    queue.mark_planned(job_targets);
    ++summary.plans;
    report_published(message, outcome.fallback, health);
  }
  log->info("stopping: {} plan(s) published, {} input(s) rejected", summary.plans,
            summary.rejected);
  return summary;
}

}  // namespace swarm::planner
