#include "swarm/planner/arrivals.hpp"

namespace swarm::planner {

void ArrivalBook::on_arrival(const std::string& run_id, std::uint32_t robot_id,
                             std::uint32_t iteration, const Eigen::Vector2d& position) {
  if (!position.allFinite()) return;
  if (run_id != run_id_) {
    run_id_ = run_id;
    arrivals_.clear();
  }
  const auto it = arrivals_.find(robot_id);
  if (it != arrivals_.end() && it->second.iteration > iteration) return;
  arrivals_[robot_id] = {iteration, position};
}

std::vector<std::uint32_t> ArrivalBook::missing(const std::string& run_id, std::uint32_t iteration,
                                                const std::vector<std::uint32_t>& robots) const {
  std::vector<std::uint32_t> out;
  if (iteration == 0) return out;
  for (const auto id : robots) {
    const auto it = arrivals_.find(id);
    if (run_id != run_id_ || it == arrivals_.end() || it->second.iteration + 1 < iteration) {
      out.push_back(id);
    }
  }
  return out;
}

int ArrivalBook::apply(const std::string& run_id, std::uint32_t iteration,
                       Positions& positions) const {
  if (run_id != run_id_) return 0;
  int replaced = 0;
  for (const auto& [id, a] : arrivals_) {
    if (a.iteration + 1 < iteration) continue;
    positions[id] = a.position;
    ++replaced;
  }
  return replaced;
}

}  // namespace swarm::planner
