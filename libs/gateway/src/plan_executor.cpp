#include "swarm/gateway/plan_executor.hpp"

#include <cmath>
#include <set>

namespace swarm::gateway {

const char* to_string(RobotState s) {
  switch (s) {
    case RobotState::kIdle:
      return "IDLE";
    case RobotState::kWaiting:
      return "WAITING";
    case RobotState::kMoving:
      return "MOVING";
    case RobotState::kArrived:
      return "ARRIVED";
    case RobotState::kStopped:
      return "STOPPED";
    case RobotState::kFault:
      return "FAULT";
    case RobotState::kSampling:
      return "SAMPLING";
  }
  return "?";
}

PlanExecutor::PlanExecutor(RobotBackend& backend, field::Bounds arena,
                           std::int64_t reading_timeout_ns)
    : backend_(backend), arena_(arena), reading_timeout_ns_(reading_timeout_ns) {
  for (const auto id : backend_.robot_ids()) {
    robots_[id];
    emit(id);
  }
}

std::optional<std::string> PlanExecutor::invalid_reason(const RobotPlanInput& plan) const {
  const auto bad = [&](const Eigen::Vector2d& p) -> std::optional<std::string> {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return std::string("not finite");
    if (!arena_.contains(p)) return std::string("outside the arena");
    return std::nullopt;
  };
  if (auto why = bad(plan.goal)) {
    return "goal (" + std::to_string(plan.goal.x()) + ", " + std::to_string(plan.goal.y()) + ") " +
           *why;
  }
  for (std::size_t k = 0; k < plan.waypoints.size(); ++k) {
    const auto& w = plan.waypoints[k];
    if (auto why = bad(w)) {
      return "waypoint " + std::to_string(k) + " (" + std::to_string(w.x()) + ", " +
             std::to_string(w.y()) + ") " + *why;
    }
  }
  if (plan.walk) {
    if (plan.loop_start >= plan.waypoints.size()) {
      return "loop_start " + std::to_string(plan.loop_start) + " is past the waypoints";
    }
    for (std::size_t k = 0; k < plan.walk->sample_points.size(); ++k) {
      if (auto why = bad(plan.walk->sample_points[k])) {
        return "sample point " + std::to_string(k) + " " + *why;
      }
    }
  }
  return std::nullopt;
}

AcceptOutcome PlanExecutor::accept(const PlanInput& plan) {
  AcceptOutcome outcome;
  if (newest_ && plan.iteration <= *newest_) return outcome;
  outcome.started = true;
  newest_ = plan.iteration;
  backend_.begin_iteration(plan.iteration);
  watch_health();
  for (auto& [id, robot] : robots_) robot.in_plan = false;

  std::set<std::uint32_t> seen;
  for (const auto& p : plan.plans) {
    auto it = robots_.find(p.robot_id);
    if (it == robots_.end()) {
      outcome.rejected.push_back({p.robot_id, "unknown robot"});
      continue;
    }
    if (!seen.insert(p.robot_id).second) {
      outcome.rejected.push_back({p.robot_id, "second plan for the same robot"});
      continue;
    }
    Robot& robot = it->second;
    if (robot.phase == Phase::kDead || robot.phase == Phase::kFault) continue;
    const RobotReport report = backend_.report(p.robot_id);
    backend_.cancel(p.robot_id);  // whatever it still drove belongs to an older iteration
    robot.iteration = plan.iteration;
    robot.slot = p.move_slot;
    robot.in_plan = true;
    robot.odometer_at_start = report.odometer_mm;
    robot.detail.clear();
    if (auto why = invalid_reason(p)) {
      // Stays where it is and reports that as its executed position: the search goes on.
      outcome.rejected.push_back({p.robot_id, *why});
      robot.phase = Phase::kArrived;
      robot.executed = report.pose.position();
      robot.detail = "plan rejected: " + *why;
      robot.path.clear();
      emit(p.robot_id);
      continue;
    }
    robot.path = p.waypoints;
    // The goal ends the path, bit for bit (ideal robots stop exactly there).
    if (robot.path.empty() || robot.path.back() != p.goal) robot.path.push_back(p.goal);
    robot.walk.reset();
    if (p.walk) {
      Walk walk;
      walk.loop = *p.walk;
      walk.legs = planning::loop_legs(walk.loop);
      walk.legs[0].assign(robot.path.begin(),
                          robot.path.begin() + static_cast<std::ptrdiff_t>(p.loop_start) + 1);
      walk.readings.assign(walk.loop.sample_points.size(), std::nullopt);
      robot.path = walk.legs[0];  // what release_slots_started drives first
      robot.walk = std::move(walk);
    }
    robot.phase = Phase::kWaiting;
  }
  const auto started = release_slots_started();
  for (const auto& [id, robot] : robots_) {
    if (robot.in_plan && robot.phase == Phase::kWaiting && started.count(id) == 0) emit(id);
  }
  return outcome;
}

void PlanExecutor::set_halted(bool halted, const std::string& reason) {
  halt_reason_ = reason;
  if (halted == halted_) return;
  halted_ = halted;
  backend_.set_halted(halted);
  std::set<std::uint32_t> started;
  if (!halted_) started = release_slots_started();
  for (const auto& [id, robot] : robots_) {
    if ((robot.phase == Phase::kWaiting || robot.phase == Phase::kMoving) &&
        started.count(id) == 0) {
      emit(id);
    }
  }
}

void PlanExecutor::update() {
  watch_health();
  for (auto& [id, robot] : robots_) {
    if (robot.phase != Phase::kMoving) continue;
    const RobotReport report = backend_.report(id);
    if (report.has_path) continue;
    if (robot.walk && !robot.walk->leaving) {
      end_leg(id, robot);
      continue;
    }
    robot.phase = Phase::kArrived;
    robot.executed = report.pose.position();
    emit(id);
  }
  release_slots_started();
}

void PlanExecutor::end_leg(std::uint32_t id, Robot& robot) {
  Walk& walk = *robot.walk;
  const std::size_t points = walk.loop.sample_points.size();
  if (walk.leg < points) {  // at sample point walk.leg: stand for its reading
    robot.phase = Phase::kSampling;
    walk.sampling_since_ns = -1;
    robot.detail = "sample point " + std::to_string(walk.leg + 1) + " of " + std::to_string(points);
    emit(id);
    return;
  }
  // Once round: leave at the strongest reading.
  const planning::LeaveChoice leave = planning::leave_at_strongest(walk.loop, walk.readings);
  walk.leaving = true;
  std::size_t measured = 0;
  for (const auto& r : walk.readings) measured += r ? 1 : 0;
  robot.detail = leave.measured
                     ? "leaves the obstacle at sample point " + std::to_string(leave.sample + 1) +
                           " of " + std::to_string(points) + " (" + std::to_string(measured) +
                           " reading(s))"
                     : "no reading on the walk: leaves where it met the obstacle";
  backend_.drive(id, leave.path);
  emit(id);
}

void PlanExecutor::next_leg(std::uint32_t id, Robot& robot, std::optional<double> reading) {
  Walk& walk = *robot.walk;
  walk.readings[walk.leg] = reading;
  ++walk.leg;
  robot.phase = Phase::kMoving;
  robot.detail.clear();
  backend_.drive(id, walk.legs[walk.leg]);  // a halted backend holds it until released
  emit(id);
}

bool PlanExecutor::on_reading(const WalkReading& reading) {
  const auto it = robots_.find(reading.robot_id);
  if (it == robots_.end()) return false;
  Robot& robot = it->second;
  if (robot.phase != Phase::kSampling || !robot.walk || robot.iteration != reading.iteration ||
      reading.walk_point != robot.walk->leg + 1 || !std::isfinite(reading.rssi_dbm)) {
    return false;
  }
  next_leg(reading.robot_id, robot, reading.rssi_dbm);
  return true;
}

std::vector<std::uint32_t> PlanExecutor::expire_readings(std::int64_t now_ns) {
  std::vector<std::uint32_t> expired;
  for (auto& [id, robot] : robots_) {
    if (robot.phase != Phase::kSampling) continue;
    Walk& walk = *robot.walk;
    if (walk.sampling_since_ns < 0) {
      walk.sampling_since_ns = now_ns;
    } else if (now_ns - walk.sampling_since_ns >= reading_timeout_ns_) {
      expired.push_back(id);
      next_leg(id, robot, std::nullopt);
    }
  }
  return expired;
}

void PlanExecutor::watch_health() {
  for (auto& [id, robot] : robots_) {
    if (robot.phase == Phase::kDead) continue;
    const RobotReport report = backend_.report(id);
    if (!report.alive) {
      robot.phase = Phase::kDead;  // silent from now on, as a dead robot is
      continue;
    }
    if (report.fault && robot.phase != Phase::kFault) {
      robot.phase = Phase::kFault;
      robot.detail = report.fault_detail.empty() ? std::string("robot fault") : report.fault_detail;
      backend_.cancel(id);
      emit(id);
    }
  }
}

std::set<std::uint32_t> PlanExecutor::release_slots_started() {
  std::set<std::uint32_t> started;
  if (halted_) return started;
  // The lowest slot of the plan that still has robots not done holds back every higher slot.
  std::optional<std::uint32_t> open_slot;
  for (const auto& [id, robot] : robots_) {
    if (!robot.in_plan) continue;
    const bool done = robot.phase == Phase::kArrived || robot.phase == Phase::kFault ||
                      robot.phase == Phase::kDead;
    if (!done && (!open_slot || robot.slot < *open_slot)) open_slot = robot.slot;
  }
  if (!open_slot) return started;
  for (auto& [id, robot] : robots_) {
    if (robot.in_plan && robot.phase == Phase::kWaiting && robot.slot == *open_slot) {
      robot.phase = Phase::kMoving;
      backend_.drive(id, robot.path);
      started.insert(id);
      emit(id);
    }
  }
  return started;
}

StatusUpdate PlanExecutor::status_of(std::uint32_t id, const Robot& robot) const {
  const RobotReport report = backend_.report(id);
  StatusUpdate s;
  s.robot_id = id;
  s.iteration = robot.iteration;
  const bool held = halted_ && (robot.phase == Phase::kWaiting || robot.phase == Phase::kMoving);
  switch (robot.phase) {
    case Phase::kIdle:
      s.state = RobotState::kIdle;
      break;
    case Phase::kWaiting:
      s.state = RobotState::kWaiting;
      break;
    case Phase::kMoving:
      s.state = RobotState::kMoving;
      break;
    case Phase::kSampling:
      s.state = RobotState::kSampling;
      s.walk_point = static_cast<std::uint16_t>(robot.walk->leg + 1);
      break;
    case Phase::kArrived:
      s.state = RobotState::kArrived;
      break;
    case Phase::kFault:
    case Phase::kDead:
      s.state = RobotState::kFault;
      break;
  }
  if (held) s.state = RobotState::kStopped;
  s.position = robot.phase == Phase::kArrived ? robot.executed : report.pose.position();
  s.heading_rad = report.pose.heading_rad;
  s.total_distance_mm = report.odometer_mm;
  s.distance_mm = robot.phase == Phase::kIdle ? 0.0 : report.odometer_mm - robot.odometer_at_start;
  s.detail = held ? halt_reason_ : robot.detail;
  return s;
}

void PlanExecutor::emit(std::uint32_t id) { updates_.push_back(status_of(id, robots_.at(id))); }

std::vector<StatusUpdate> PlanExecutor::take_updates() {
  std::vector<StatusUpdate> out;
  out.swap(updates_);
  return out;
}

std::vector<StatusUpdate> PlanExecutor::snapshot(bool moving_only) const {
  std::vector<StatusUpdate> out;
  for (const auto& [id, robot] : robots_) {
    if (robot.phase == Phase::kDead) continue;
    if (moving_only && (halted_ || robot.phase != Phase::kMoving)) continue;
    out.push_back(status_of(id, robot));
  }
  return out;
}

bool PlanExecutor::any_moving() const {
  if (halted_) return false;
  for (const auto& [id, robot] : robots_) {
    if (robot.phase == Phase::kMoving) return true;
  }
  return false;
}

std::vector<std::uint32_t> PlanExecutor::lost_robots() const {
  std::vector<std::uint32_t> out;
  for (const auto& [id, robot] : robots_) {
    if (robot.phase == Phase::kDead || robot.phase == Phase::kFault) out.push_back(id);
  }
  return out;
}

}  // namespace swarm::gateway
