#include "swarm/rssi/arrival_tracker.hpp"

#include <cmath>

namespace swarm::rssi {

namespace {
constexpr std::uint32_t kArrivalStep = 0x10000;  // after every walk point (uint16)
}  // namespace

ArrivalTracker::Step ArrivalTracker::step_of(std::uint32_t iteration, std::uint16_t walk_point) {
  return {iteration, walk_point == 0 ? kArrivalStep : walk_point};
}

ArrivalTracker::Result ArrivalTracker::on_status(const swarm::msg::RobotStatus& status) {
  Result r;
  const auto id = status.robot_id();
  const bool sampling = status.state() == swarm::msg::ROBOT_SAMPLING;
  if (status.state() != swarm::msg::ROBOT_ARRIVED && !sampling) return r;
  if (sampling && status.walk_point() == 0) {
    r.verdict = Verdict::kRejected;
    r.problem = "robot " + std::to_string(id) + " sampling in iteration " +
                std::to_string(status.iteration()) + " without a walk point";
    return r;
  }
  const std::uint16_t point = sampling ? status.walk_point() : 0;
  if (world_.index_of(id) < 0) {
    r.verdict = Verdict::kRejected;
    r.problem = "arrival of robot " + std::to_string(id) + ", which is not in the world";
    return r;
  }
  const double x = status.position().x_mm(), y = status.position().y_mm();
  if (!std::isfinite(x) || !std::isfinite(y)) {
    r.verdict = Verdict::kRejected;
    r.problem = "arrival of robot " + std::to_string(id) + " in iteration " +
                std::to_string(status.iteration()) + " at a non-finite position";
    return r;
  }
  const Step step = step_of(status.iteration(), point);
  const auto it = sampled_.find(id);
  if (it != sampled_.end() && step <= it->second) {
    r.verdict = Verdict::kDone;
    return r;
  }
  sampled_[id] = step;
  r.verdict = Verdict::kSample;
  r.request = {id, status.iteration(), {x, y}, point};
  return r;
}

void ArrivalTracker::mark_published(std::uint32_t robot_id, std::uint32_t iteration) {
  const Step step = step_of(iteration, 0);
  auto [it, inserted] = sampled_.emplace(robot_id, step);
  if (!inserted && step > it->second) it->second = step;
}

void ArrivalTracker::release(const MeasureRequest& request) {
  const auto it = sampled_.find(request.robot_id);
  if (it == sampled_.end() || it->second != step_of(request.iteration, request.walk_point)) return;
  // One step back (every real step is at least (iteration, 1)): the same status, repeated, is
  // taken again.
  it->second.second -= 1;
}

}  // namespace swarm::rssi
