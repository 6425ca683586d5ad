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
  }
  return "?";
}

PlanExecutor::PlanExecutor(RobotBackend& backend, field::Bounds arena)
    : backend_(backend), arena_(arena) {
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
    robot.phase = Phase::kArrived;
    robot.executed = report.pose.position();
    emit(id);
  }
  release_slots_started();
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
