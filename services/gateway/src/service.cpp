#include "swarm/gateway/service.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <map>
#include <thread>
#include <variant>

#include "swarm/core/log_throttle.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/devices/pose_stale_guard.hpp"
#include "swarm/gateway/backend.hpp"
#include "swarm/gateway/plan_executor.hpp"
#include "swarm/service/health.hpp"
#include "swarm/service/inbox.hpp"
#include "swarm/service/service_context.hpp"
#include "swarm/service/stop_signal.hpp"

namespace swarm::gateway {
namespace {

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// The measured walk a plan ends with, when it has one that holds together (a loop of two points
/// or more from loop_start, one arc per sample point); else nothing, and the robot just drives.
std::optional<planning::LoopWalk> walk_of(const swarm::msg::RobotPlan& p) {
  const auto& points = p.sample_points();
  const auto& path = p.waypoints();
  if (points.empty() || points.size() != p.sample_arcs_mm().size() ||
      p.loop_start() + 1 >= path.size()) {
    return std::nullopt;
  }
  planning::LoopWalk walk;
  for (std::size_t i = p.loop_start(); i < path.size(); ++i) {
    walk.loop.emplace_back(path[i].x_mm(), path[i].y_mm());
  }
  for (const auto& q : points) walk.sample_points.emplace_back(q.x_mm(), q.y_mm());
  walk.sample_arcs_mm = p.sample_arcs_mm();
  walk.length_mm = p.loop_length_mm();
  return walk;
}

PlanInput to_input(const swarm::msg::IterationPlan& msg) {
  PlanInput in;
  in.iteration = msg.iteration();
  for (const auto& p : msg.plans()) {
    RobotPlanInput r;
    r.robot_id = p.robot_id();
    r.goal = {p.goal().x_mm(), p.goal().y_mm()};
    r.move_slot = p.move_slot();
    for (const auto& w : p.waypoints()) r.waypoints.emplace_back(w.x_mm(), w.y_mm());
    r.walk = walk_of(p);
    r.loop_start = p.loop_start();
    in.plans.push_back(std::move(r));
  }
  return in;
}

swarm::msg::RobotState to_msg(RobotState s) {
  switch (s) {
    case RobotState::kIdle:
      return swarm::msg::ROBOT_IDLE;
    case RobotState::kWaiting:
      return swarm::msg::ROBOT_WAITING;
    case RobotState::kMoving:
      return swarm::msg::ROBOT_MOVING;
    case RobotState::kArrived:
      return swarm::msg::ROBOT_ARRIVED;
    case RobotState::kStopped:
      return swarm::msg::ROBOT_STOPPED;
    case RobotState::kFault:
      return swarm::msg::ROBOT_FAULT;
    case RobotState::kSampling:
      return swarm::msg::ROBOT_SAMPLING;
  }
  return swarm::msg::ROBOT_FAULT;
}

constexpr double kRestTruthHz = 5.0;  // ground truth per wall second while no robot moves
constexpr std::int64_t kRestTickNs = 50'000'000;  // wall-clock sim: loop period while none moves

/// A pose as it came off the bus, with the moment it did (the stale-pose guard's clock).
struct ReceivedPose {
  std::uint32_t robot_id = 0;
  Pose2d pose;
  std::int64_t steady_ns = 0;
};

/// What the DDS threads hand to the loop: a plan or a walk's reading wakes it (it is acted on at
/// once); poses wait for the loop's next pass.
using Input = std::variant<PlanInput, ReceivedPose, WalkReading>;

}  // namespace

class GatewayService::Impl {
 public:
  Impl(const GatewayConfig& config, const swarm::service::CommonOptions& options)
      : config_(config),
        backend_(make_backend(config)),
        // The clock master keeps no clock to follow (its ClockStepper makes the sim time).
        context_(options, config.domain, config.run_id, std::nullopt, "gateway", backend_->name()),
        executor_(*backend_, config.world.arena,
                  static_cast<std::int64_t>(config.walk_reading_timeout_s * 1e9)),
        safety_(backend_->robot_ids(), static_cast<std::int64_t>(config.stale_pose_ms * 1e6),
                config.require_poses),
        stepper_(backend_->simulated() ? config.world.clock : swarm::world::ClockSettings{},
                 config.timing,
                 backend_->simulated() && config.world.clock.mode != swarm::world::ClockMode::kWall
                     ? 0
                     : swarm::service::wall_ns()),
        status_writer_(context_.participant, swarm::dds::topics::kRobotStatus) {
    if (backend_->simulated()) {
      truth_writer_ = std::make_unique<swarm::dds::Writer<swarm::msg::RobotPose>>(
          context_.participant, swarm::dds::topics::kGroundTruth);
      if (stepper_.publishes_ticks()) {
        clock_writer_ = std::make_unique<swarm::dds::Writer<swarm::msg::ClockTick>>(
            context_.participant, swarm::dds::topics::kClock);
      }
    }
    if (!backend_->simulated() && !backend_->simulated_robot_ids().empty()) {
      sim_pose_writer_ = std::make_unique<swarm::dds::Writer<swarm::msg::RobotPose>>(
          context_.participant, swarm::dds::topics::kPoses);
    }
    plan_reader_ = std::make_unique<swarm::dds::Reader<swarm::msg::IterationPlan>>(
        context_.participant, swarm::dds::topics::kPlans,
        [this](const swarm::msg::IterationPlan& p, const eprosima::fastdds::dds::SampleInfo&) {
          context_.health.count_in();
          inbox_.push(to_input(p));
        });
    reading_reader_ = std::make_unique<swarm::dds::Reader<swarm::msg::RssiSample>>(
        context_.participant, swarm::dds::topics::kBoundaryRssi,
        [this](const swarm::msg::RssiSample& r, const eprosima::fastdds::dds::SampleInfo&) {
          context_.health.count_in();
          inbox_.push(WalkReading{r.robot_id(), r.iteration(), r.walk_point(), r.rssi_dbm()});
        });
    pose_reader_ = std::make_unique<swarm::dds::Reader<swarm::msg::RobotPose>>(
        context_.participant, swarm::dds::topics::kPoses,
        [this](const swarm::msg::RobotPose& p, const eprosima::fastdds::dds::SampleInfo&) {
          on_pose(p);
        });
    spdlog::info(
        "gateway: {} robot(s), {} backend, clock {}{}, domain {}, stale_pose_ms {}, "
        "require_poses {}",
        backend_->robot_ids().size(), backend_->name(),
        swarm::world::to_string(config.world.clock.mode),
        config.world.clock.mode == swarm::world::ClockMode::kScaled
            ? fmt::format(" x{:g}", config.world.clock.scale)
            : std::string(),
        context_.participant.domain_id(), config.stale_pose_ms, config.require_poses);
  }

  void stop() {
    context_.stop.request();
    inbox_.wake();
  }

  GatewaySummary run() {
    publish_updates();  // the first IDLE of every robot
    publish_ground_truth();
    std::int64_t last = steady_ns();
    while (!context_.stop.requested()) {
      const std::int64_t now = steady_ns();
      const ClockAdvance advance = pass(now - last, now);
      last = now;
      if (advance.sleep_ns > 0) {
        // Sleep until the next tick or a plan arrives (whichever is first); ticks are short, so a
        // shutdown is noticed within one. Simulated robots at rest on the wall clock need no
        // ticks at all (no ClockTick, nothing to integrate): a longer sleep keeps idle CPU low.
        std::int64_t sleep_ns = advance.sleep_ns;
        if (backend_->simulated() && !stepper_.publishes_ticks() && !executor_.any_moving()) {
          sleep_ns = std::max(sleep_ns, kRestTickNs);
        }
        inbox_.wait(context_.stop.remaining(std::chrono::nanoseconds(sleep_ns)));
      } else {
        std::this_thread::yield();
      }
    }
    halt_on_the_way_out();
    summary_.sim_time_ns = stepper_.now_ns();
    spdlog::info(
        "gateway: stopping at sim time {:.3f} s: {} plan(s) executed, {} ignored, {} robot "
        "plan(s) rejected, {} status(es), {} clock tick(s)",
        static_cast<double>(summary_.sim_time_ns - start_ns()) * 1e-9, summary_.plans_started,
        summary_.plans_ignored, summary_.robot_plans_rejected, summary_.statuses,
        summary_.clock_ticks);
    return summary_;
  }

 private:
  std::int64_t start_ns() const { return stepper_.publishes_ticks() ? 0 : start_wall_ns_; }

  void on_pose(const swarm::msg::RobotPose& p) {
    context_.health.count_in();
    if (p.quality() == swarm::msg::POSE_LOST) return;  // the tracker does not see it: not fresh
    if (!std::isfinite(p.x_mm()) || !std::isfinite(p.y_mm()) || !std::isfinite(p.heading_rad())) {
      context_.health.count_rejected();
      return;
    }
    inbox_.push_quietly(
        ReceivedPose{p.robot_id(), Pose2d{p.x_mm(), p.y_mm(), p.heading_rad()}, steady_ns()});
  }

  // No robot drives on without a gateway (its launcher killed, say): every robot halted before
  // this one goes, and the moving or waiting ones report STOPPED once more, so the recording's
  // last word on them is that they stand (an xbee backend also sends each a stop).
  void halt_on_the_way_out() {
    int driving = 0;
    for (const auto& s : executor_.snapshot(false)) {
      driving += s.state == RobotState::kMoving || s.state == RobotState::kWaiting ? 1 : 0;
    }
    executor_.set_halted(true, "the gateway is stopping");
    publish_updates();
    publish_ground_truth();
    spdlog::info("gateway: every robot halted ({} were driving or waiting to)", driving);
  }

  ClockAdvance pass(std::int64_t wall_elapsed_ns, std::int64_t now_steady) {
    take_inputs();
    for (const auto id : executor_.expire_readings(now_steady)) {
      ++summary_.readings_missed;
      spdlog::warn("robot {}: no reading at its walk's sample point within {:g} s: goes on", id,
                   config_.walk_reading_timeout_s);
    }
    watch_safety(now_steady);
    const ClockAdvance advance = stepper_.next(wall_elapsed_ns, executor_.any_moving());
    const std::int64_t substep = stepper_.timing().substep_ns;
    for (std::int64_t done = 0; done < advance.advance_ns;) {
      const std::int64_t step = std::min(substep, advance.advance_ns - done);
      done += step;
      sim_now_ = advance.from_ns + done;
      backend_->step(sim_now_, static_cast<double>(step) * 1e-9);
      executor_.update();
      if (publish_updates()) publish_ground_truth();  // an arrival: the new pose at once
    }
    publish_updates();  // plans started, safety stops and releases of this pass
    sim_now_ = stepper_.now_ns();
    ++passes_;
    if (advance.publish_tick && clock_writer_) publish_tick();
    // Robots at rest do not change their ground truth: then a keep-alive at kRestTruthHz is enough
    // (an arrival publishes at once), and an idle simulation costs its readers almost nothing.
    const double truth_hz = executor_.any_moving()
                                ? config_.ground_truth_rate_hz
                                : std::min(config_.ground_truth_rate_hz, kRestTruthHz);
    if (truth_writer_ && now_steady - last_truth_ns_ >= static_cast<std::int64_t>(1e9 / truth_hz)) {
      publish_ground_truth();
      last_truth_ns_ = now_steady;
    }
    if (sim_pose_writer_ && now_steady - last_sim_pose_ns_ >=
                                static_cast<std::int64_t>(1e9 / config_.sim_pose_rate_hz)) {
      publish_sim_poses();
      last_sim_pose_ns_ = now_steady;
    }
    if (now_steady - last_progress_ns_ >= static_cast<std::int64_t>(1e9 / config_.status_rate_hz)) {
      for (const auto& s : executor_.snapshot(true)) publish_status(s);
      last_progress_ns_ = now_steady;
    }
    update_health();
    return advance;
  }

  void take_inputs() {
    std::vector<PlanInput> plans;
    std::map<std::uint32_t, Pose2d> poses;  // the newest of each robot, for backends that steer
    for (auto& input : inbox_.take()) {
      if (auto* r = std::get_if<ReceivedPose>(&input)) {
        // A robot this gateway does not drive is not the guard's nor the backend's business.
        if (safety_.on_pose(r->robot_id, r->steady_ns)) poses[r->robot_id] = r->pose;
      } else if (auto* reading = std::get_if<WalkReading>(&input)) {
        // A repeat, a late one after a timeout, or another robot's: nothing to act on.
        if (!executor_.on_reading(*reading)) {
          spdlog::debug("reading of robot {} iteration {} point {} not awaited", reading->robot_id,
                        reading->iteration, reading->walk_point);
        }
      } else {
        plans.push_back(std::move(std::get<PlanInput>(input)));
      }
    }
    const std::int64_t wall = swarm::service::wall_ns();
    for (const auto& [id, pose] : poses) backend_->on_pose(id, pose, wall);
    for (const auto& plan : plans) {
      const AcceptOutcome outcome = executor_.accept(plan);
      if (!outcome.started) {
        ++summary_.plans_ignored;
        spdlog::debug("plan of iteration {} ignored: iteration {} already started", plan.iteration,
                      executor_.newest_iteration().value_or(0));
        continue;
      }
      ++summary_.plans_started;
      spdlog::info("iteration {}: executing the plan of {} robot(s)", plan.iteration,
                   plan.plans.size());
      for (const auto& r : outcome.rejected) {
        ++summary_.robot_plans_rejected;
        context_.health.count_rejected();
        if (auto quiet = plan_rejects_.admit("robot plan")) {
          spdlog::warn("iteration {}: plan of robot {} rejected: {} ({} so far){}", plan.iteration,
                       r.robot_id, r.reason, summary_.robot_plans_rejected,
                       swarm::LogThrottle::more(*quiet));
        }
      }
    }
  }

  void watch_safety(std::int64_t now_steady) {
    for (const auto id : executor_.lost_robots()) safety_.ignore(id);
    const swarm::devices::StaleVerdict verdict = safety_.check(now_steady);
    const bool was_halted = executor_.halted();
    executor_.set_halted(!verdict.safe, verdict.reason);
    if (!verdict.safe && (!was_halted || verdict.waiting_for_first_poses != halt_waiting_)) {
      halt_waiting_ = verdict.waiting_for_first_poses;
      halt_message_ = verdict.reason;
      if (!halt_waiting_) {
        ++summary_.safety_stops;
        spdlog::warn("every robot stopped: {}", verdict.reason);
      } else {
        spdlog::info("robots held: {}", verdict.reason);
      }
    } else if (verdict.safe && was_halted) {
      spdlog::info(halt_waiting_ ? "poses of every robot seen: robots may move"
                                 : "poses fresh again: robots released");
    }
  }

  void update_health() {
    using swarm::service::HealthLevel;
    if (const auto dropped = backend_->rejected_input(); dropped > rejected_input_counted_) {
      context_.health.count_rejected(dropped - rejected_input_counted_);
      rejected_input_counted_ = dropped;
    }
    if (const auto walls = backend_->floor_violations(); walls > 0) {
      context_.health.set(HealthLevel::kError,
                          "simulated robots entered the floor map's obstacles " +
                              std::to_string(walls) + " time(s) (see the log)");
      return;
    }
    if (executor_.halted()) {
      context_.health.set(halt_waiting_ ? HealthLevel::kWarn : HealthLevel::kError,
                          (halt_waiting_ ? "robots held: " : "robots stopped: ") + halt_message_);
      return;
    }
    const auto it = executor_.newest_iteration();
    if (!it) {
      context_.health.set(HealthLevel::kOk, "ready, no plan yet");
    } else {
      context_.health.set(HealthLevel::kOk,
                          "iteration " + std::to_string(*it) +
                              (executor_.any_moving() ? ": moving" : ": robots at rest"));
    }
  }

  /// Publishes queued status changes, the newest per robot (robot_status keeps the last state of
  /// each robot; a robot that started and arrived within one pass is seen arriving, not moving);
  /// true if one of them is an arrival.
  bool publish_updates() {
    bool arrival = false;
    auto updates = executor_.take_updates();
    std::map<std::uint32_t, std::size_t> newest;  // robot -> index of its last update
    for (std::size_t i = 0; i < updates.size(); ++i) newest[updates[i].robot_id] = i;
    for (std::size_t i = 0; i < updates.size(); ++i) {
      const auto& s = updates[i];
      if (newest[s.robot_id] != i) continue;
      arrival = arrival || s.state == RobotState::kArrived;
      spdlog::debug("robot {} iteration {}: {} at ({:.1f}, {:.1f}) {}", s.robot_id, s.iteration,
                    to_string(s.state), s.position.x(), s.position.y(), s.detail);
      publish_status(s);
    }
    return arrival;
  }

  void publish_status(const StatusUpdate& s) {
    swarm::msg::RobotStatus msg;
    msg.header().stamp_ns(sim_now_);
    msg.header().run_id(context_.run_id);
    msg.robot_id(s.robot_id);
    msg.iteration(s.iteration);
    msg.state(to_msg(s.state));
    msg.position().x_mm(s.position.x());
    msg.position().y_mm(s.position.y());
    msg.heading_rad(s.heading_rad);
    msg.distance_mm(s.distance_mm);
    msg.total_distance_mm(s.total_distance_mm);
    msg.backend(backend_->robot_backend(s.robot_id));
    msg.detail(s.detail.substr(0, 255));
    msg.walk_point(s.walk_point);
    if (status_writer_.write(msg)) {
      ++summary_.statuses;
      context_.health.count_out();
    }
  }

  swarm::msg::RobotPose pose_message(std::uint32_t id, const RobotReport& r,
                                     const std::string& source) const {
    swarm::msg::RobotPose p;
    p.header().stamp_ns(sim_now_);
    p.header().run_id(context_.run_id);
    p.robot_id(id);
    p.source_stamp_ns(sim_now_);
    p.frame_number(static_cast<std::uint32_t>(passes_));
    p.x_mm(r.pose.x_mm);
    p.y_mm(r.pose.y_mm);
    p.heading_rad(r.pose.heading_rad);
    p.quality(swarm::msg::POSE_OK);
    p.source(source);
    return p;
  }

  void publish_ground_truth() {
    if (!truth_writer_) return;
    for (const auto id : backend_->robot_ids()) {
      if (truth_writer_->write(pose_message(id, backend_->report(id), backend_->name())))
        ++summary_.ground_truth;
    }
  }

  /// Mixed swarm: the simulated robots' poses, exact, on rt/swarm/poses (nothing else tracks them).
  void publish_sim_poses() {
    for (const auto id : backend_->simulated_robot_ids()) {
      const RobotReport r = backend_->report(id);
      if (r.alive) sim_pose_writer_->write(pose_message(id, r, "sim"));
    }
  }

  void publish_tick() {
    swarm::msg::ClockTick tick;
    tick.header().stamp_ns(swarm::service::wall_ns());  // ClockTick's header is wall time (Run.idl)
    tick.header().run_id(context_.run_id);
    tick.sim_time_ns(stepper_.now_ns());
    tick.time_scale(stepper_.time_scale());
    if (clock_writer_->write(tick)) ++summary_.clock_ticks;
  }

  std::uint64_t rejected_input_counted_ = 0;  // of backend_->rejected_input(), in health already
  const GatewayConfig config_;
  std::unique_ptr<RobotBackend> backend_;   // no DDS: it may outlive the participant
  swarm::service::ServiceContext context_;  // participant, run id, health, stop
  PlanExecutor executor_;
  swarm::devices::PoseStaleGuard safety_;  // fed by take_inputs with each pose's arrival time
  ClockStepper stepper_;
  std::int64_t start_wall_ns_ = stepper_.now_ns();
  std::int64_t sim_now_ = stepper_.now_ns();
  swarm::dds::Writer<swarm::msg::RobotStatus> status_writer_;
  std::unique_ptr<swarm::dds::Writer<swarm::msg::RobotPose>> truth_writer_;
  std::unique_ptr<swarm::dds::Writer<swarm::msg::ClockTick>> clock_writer_;
  std::unique_ptr<swarm::dds::Writer<swarm::msg::RobotPose>> sim_pose_writer_;
  swarm::service::Inbox<Input> inbox_;
  std::unique_ptr<swarm::dds::Reader<swarm::msg::IterationPlan>> plan_reader_;
  std::unique_ptr<swarm::dds::Reader<swarm::msg::RobotPose>> pose_reader_;
  std::unique_ptr<swarm::dds::Reader<swarm::msg::RssiSample>> reading_reader_;
  GatewaySummary summary_;
  std::uint64_t passes_ = 0;
  std::int64_t last_truth_ns_ = 0;
  std::int64_t last_progress_ns_ = 0;
  std::int64_t last_sim_pose_ns_ = 0;
  bool halt_waiting_ = false;
  std::string halt_message_;
  swarm::LogThrottle plan_rejects_;
};

GatewayService::GatewayService(const GatewayConfig& config,
                               const swarm::service::CommonOptions& options)
    : impl_(std::make_unique<Impl>(config, options)) {}
GatewayService::~GatewayService() = default;
GatewaySummary GatewayService::run() { return impl_->run(); }
void GatewayService::stop() { impl_->stop(); }

}  // namespace swarm::gateway
