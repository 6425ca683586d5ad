#include "swarm/planner/service.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <optional>
#include <set>
#include <variant>

#include "swarm/core/log_throttle.hpp"
#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/foxglove/map_grid.hpp"
#include "swarm/map/map_file.hpp"
#include "swarm/planner/iteration_planner.hpp"
#include "swarm/service/clock.hpp"
#include "swarm/service/health.hpp"
#include "swarm/service/inbox.hpp"
#include "swarm/service/service_context.hpp"
#include "swarm/service/stop_signal.hpp"

namespace swarm::planner {
namespace {

using SteadyClock = std::chrono::steady_clock;

/// Targets as they came off the bus, with the moment they did (the first-pose wait's clock).
struct ReceivedTargets {
  swarm::msg::IterationTargets targets;
  SteadyClock::time_point at;
};

/// What the DDS threads hand to the planning loop: targets wake it (they are planned at once);
/// poses wait for its next look.
using Input = std::variant<ReceivedTargets, swarm::msg::RobotPose>;

/// The loop's longest wait for targets (it then looks again: shutdown, the wait for first poses).
constexpr auto kIdleWait = std::chrono::milliseconds(20);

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

/// Which targets to plan next, and when: the latest targets not planned yet, and the poses.
class JobQueue {
 public:
  JobQueue(const PlannerConfig& config, swarm::service::HealthReporter& health,
           PlannerSummary& summary)
      : config_(config), health_(health), summary_(summary) {}

  /// Takes in what the inbox held: the latest targets win, each pose replaces its robot's.
  void absorb(std::deque<Input> inputs) {
    std::uint64_t bad = 0;
    for (auto& input : inputs) {
      if (auto* t = std::get_if<ReceivedTargets>(&input)) {
        targets_ = std::move(*t);
        continue;
      }
      const auto& p = std::get<swarm::msg::RobotPose>(input);
      if (!std::isfinite(p.x_mm()) || !std::isfinite(p.y_mm())) {
        ++bad;
      } else {
        poses_[p.robot_id()] = {p.x_mm(), p.y_mm()};
      }
    }
    if (bad == 0) return;
    health_.count_rejected(bad);
    summary_.rejected += bad;
    bad_poses_ += bad;
    if (auto quiet = problems_.admit("pose")) {
      spdlog::warn("{} pose(s) with non-finite positions dropped so far{}", bad_poses_,
                   swarm::LogThrottle::more(*quiet));
    }
  }

  /// The targets to plan now with the poses to plan them with, or nothing (no new targets,
  /// already planned, or a first pose still awaited).
  std::optional<std::pair<swarm::msg::IterationTargets, Positions>> next() {
    if (!targets_) return std::nullopt;
    const auto& t = targets_->targets;
    const auto verdict = gate_.check(t.header().run_id().to_string(), t.iteration());
    if (verdict != IterationGate::Verdict::kPlan) {
      spdlog::debug(
          "targets of iteration {} {}", t.iteration(),
          verdict == IterationGate::Verdict::kStale ? "are stale" : "are already planned");
      targets_.reset();
      return std::nullopt;
    }
    if (!first_poses_in(*targets_)) return std::nullopt;
    std::pair<swarm::msg::IterationTargets, Positions> job{std::move(targets_->targets), poses_};
    targets_.reset();
    return job;
  }

  void mark_planned(const swarm::msg::IterationTargets& t) {
    gate_.mark_planned(t.header().run_id().to_string(), t.iteration());
  }

 private:
  /// A robot planned from its pose is waited for (once per robot, up to pose_wait_ms after the
  /// targets came) until its first pose is in; after that it is planned from its world start.
  bool first_poses_in(const ReceivedTargets& received) {
    std::vector<std::uint32_t> missing;
    for (const auto id : planned_from_poses(config_.world, received.targets)) {
      if (!poses_.count(id) && !waited_out_.count(id)) missing.push_back(id);
    }
    if (missing.empty()) return true;
    const auto pose_wait = std::chrono::milliseconds(config_.pose_wait_ms);
    if (SteadyClock::now() - std::max(started_, received.at) < pose_wait) return false;
    for (const auto id : missing) {
      spdlog::warn("no pose of robot {} within {} ms: planning from its world start", id,
                   config_.pose_wait_ms);
      waited_out_.insert(id);
    }
    return true;
  }

  const PlannerConfig& config_;
  swarm::service::HealthReporter& health_;
  PlannerSummary& summary_;
  const SteadyClock::time_point started_ = SteadyClock::now();
  Positions poses_;
  std::optional<ReceivedTargets> targets_;  // the latest, not yet planned
  IterationGate gate_;
  std::set<std::uint32_t> waited_out_;  // robots whose first pose never came
  std::uint64_t bad_poses_ = 0;
  swarm::LogThrottle problems_;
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
  std::uint32_t slots = 0;
  for (const auto& p : message.plans()) {
    moved += p.decision() != swarm::msg::DECISION_DIRECT ? 1 : 0;
    slots = std::max(slots, p.move_slot());
  }
  const std::string held = fallback ? " (fallback: every robot holds)" : "";
  spdlog::default_logger()->info(
      "iteration {}: plan for {} robot(s), {}, {} changed by the "
      "planner{}",
      message.iteration(), message.plans().size(),
      message.sequential() ? fmt::format("sequential in {} slot(s)", slots)
                           : std::string("simultaneous"),
      moved, held);
  health.count_out();
  health.set(fallback ? swarm::service::HealthLevel::kWarn : swarm::service::HealthLevel::kOk,
             "planned iteration " + std::to_string(message.iteration()) + held);
}

}  // namespace

class PlannerService::Impl {
 public:
  Impl(const PlannerConfig& config, const swarm::service::CommonOptions& options)
      : config_(config),
        planner_(config_),  // before DDS: a bad map or option fails fast
        context_(options, config.domain, config.run_id, config.world.clock, "planner", ""),
        writer_(context_.participant, swarm::dds::topics::kPlans),
        map_writer_(context_.participant, swarm::dds::topics::kMap),
        queue_(config_, context_.health, summary_),
        poses_(context_.participant, swarm::dds::topics::kPoses,
               [this](const swarm::msg::RobotPose& p, const eprosima::fastdds::dds::SampleInfo&) {
                 context_.health.count_in();
                 inbox_.push_quietly(p);
               }),
        targets_(context_.participant, swarm::dds::topics::kTargets,
                 [this](const swarm::msg::IterationTargets& t,
                        const eprosima::fastdds::dds::SampleInfo&) {
                   context_.health.count_in();
                   inbox_.push(ReceivedTargets{t, SteadyClock::now()});
                 }) {}

  PlannerSummary run() {
    spdlog::info(
        "planning with {} for {} robot(s) among {} obstacle(s) (collision avoidance {}{}) on "
        "domain {}",
        planning::to_string(config_.options.strategy), config_.world.robots.size(),
        config_.world.obstacles->obstacles().size(),
        config_.options.collision_avoidance ? "on" : "off",
        planner_.pass_through() ? ": targets pass through unchanged" : "",
        context_.participant_options.domain_id);
    publish_map();
    context_.health.set(swarm::service::HealthLevel::kOk, "waiting for targets");
    while (!context_.stop.requested()) {
      queue_.absorb(inbox_.take(kIdleWait));
      if (const auto job = queue_.next()) plan(job->first, job->second);
    }
    spdlog::info("stopping: {} plan(s) published, {} input(s) rejected", summary_.plans,
                 summary_.rejected);
    return summary_;
  }

  void stop() {
    context_.stop.request();
    inbox_.wake();
  }

 private:
  /// A floor map goes out once, as Foxglove's Grid inflated by the clearance this planner keeps
  /// (the writer is transient local: viewers that join later get it too).
  void publish_map() {
    const auto& file = config_.world.obstacles->floor();
    if (!file) return;
    const auto& o = config_.options;
    const map::InflatedGrid floor(
        file->grid, {o.collision_avoidance ? o.robot_radius_mm : o.point_clearance_mm, -1.0,
                     file->unknown_is_free});
    if (!map_writer_.write(swarm::foxglove::map_grid(floor, context_.clock->now_ns()))) {
      spdlog::warn("the floor map could not be published on {}", swarm::dds::topics::kMap.name);
    }
  }

  void plan(const swarm::msg::IterationTargets& targets, const Positions& positions) {
    const PlanOutcome outcome = planner_.plan(targets, positions);
    auto message = outcome.message;
    message.header().stamp_ns(context_.clock->now_ns());
    message.header().run_id(context_.run_id.empty() ? targets.header().run_id().to_string()
                                                    : context_.run_id);
    log_outcome(outcome, targets.iteration());
    context_.health.count_rejected(outcome.rejected);
    summary_.rejected += outcome.rejected;
    if (!writer_.write(message)) {
      spdlog::error("iteration {}: the plan could not be published", targets.iteration());
      context_.health.set(swarm::service::HealthLevel::kError, "cannot publish plans");
      return;  // not marked planned: the next targets sample (or a restart) tries again
    }
    queue_.mark_planned(targets);
    ++summary_.plans;
    report_published(message, outcome.fallback, context_.health);
  }

  const PlannerConfig config_;
  const IterationPlanner planner_;
  swarm::service::ServiceContext context_;  // participant, run id, clock, health, stop
  swarm::dds::Writer<swarm::msg::IterationPlan> writer_;
  swarm::dds::Writer<::foxglove::Grid> map_writer_;  // the floor map, for Foxglove
  PlannerSummary summary_;
  JobQueue queue_;
  swarm::service::Inbox<Input> inbox_;
  swarm::dds::Reader<swarm::msg::RobotPose> poses_;
  swarm::dds::Reader<swarm::msg::IterationTargets> targets_;
};

PlannerService::PlannerService(const PlannerConfig& config,
                               const swarm::service::CommonOptions& options)
    : impl_(std::make_unique<Impl>(config, options)) {}
PlannerService::~PlannerService() = default;
PlannerSummary PlannerService::run() { return impl_->run(); }
void PlannerService::stop() { impl_->stop(); }

}  // namespace swarm::planner
