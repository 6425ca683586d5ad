#include "swarm/rssi/arrival_tracker.hpp"

#include <cmath>

namespace swarm::rssi {

ArrivalTracker::Result ArrivalTracker::on_status(const swarm::msg::RobotStatus& status) {
  Result r;
  const auto id = status.robot_id();
  if (status.state() != swarm::msg::ROBOT_ARRIVED) return r;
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
  const auto it = sampled_.find(id);
  if (it != sampled_.end() && status.iteration() <= it->second) {
    r.verdict = Verdict::kDone;
    return r;
  }
  sampled_[id] = status.iteration();
  r.verdict = Verdict::kSample;
  r.request = {id, status.iteration(), {x, y}};
  return r;
}

void ArrivalTracker::mark_published(std::uint32_t robot_id, std::uint32_t iteration) {
  auto [it, inserted] = sampled_.emplace(robot_id, iteration);
  if (!inserted && iteration > it->second) it->second = iteration;
}

void ArrivalTracker::release(std::uint32_t robot_id, std::uint32_t iteration) {
  const auto it = sampled_.find(robot_id);
  if (it == sampled_.end() || it->second != iteration) return;
  if (iteration == 0) {
    sampled_.erase(it);
  } else {
    it->second = iteration - 1;
  }
}

}  // namespace swarm::rssi
