#include "swarm/gateway/sim_backend.hpp"

#include "swarm/core/error.hpp"

namespace swarm::gateway {

SimBackend::SimBackend(const std::vector<SimRobotStart>& robots,
                       swarm::devices::KinematicLimits limits, std::vector<InjectedFault> faults)
    : faults_(std::move(faults)) {
  swarm::devices::validate(limits);
  for (const auto& r : robots) {
    if (!robots_
             .emplace(r.id, Robot{swarm::devices::UnicycleRobot(
                                      {r.pose.x_mm, r.pose.y_mm, r.pose.heading_rad}, limits),
                                  true})
             .second) {
      throw_input_error("sim backend", "robots", "robot id used twice", std::to_string(r.id));
    }
  }
  for (const auto& f : faults_) {
    if (robots_.count(f.robot_id) == 0) {
      throw_input_error("sim backend", "faults", "names an unknown robot",
                        std::to_string(f.robot_id));
    }
  }
}

std::vector<std::uint32_t> SimBackend::robot_ids() const {
  std::vector<std::uint32_t> ids;
  for (const auto& [id, robot] : robots_) ids.push_back(id);
  return ids;
}

void SimBackend::begin_iteration(std::uint32_t iteration) {
  for (const auto& f : faults_) {
    if (iteration < f.die_at_iteration) continue;
    auto& robot = robots_.at(f.robot_id);
    robot.alive = false;
    robot.body.cancel();
  }
}

void SimBackend::drive(std::uint32_t robot_id, const std::vector<Eigen::Vector2d>& path) {
  auto it = robots_.find(robot_id);
  if (it == robots_.end() || !it->second.alive) return;
  it->second.body.follow(path);
}

void SimBackend::cancel(std::uint32_t robot_id) {
  auto it = robots_.find(robot_id);
  if (it != robots_.end()) it->second.body.cancel();
}

void SimBackend::step(std::int64_t now_ns, double dt_s) {
  (void)now_ns;
  if (halted_) return;
  for (auto& [id, robot] : robots_) {
    if (robot.alive) robot.body.step(dt_s);
  }
}

RobotReport SimBackend::report(std::uint32_t robot_id) const {
  RobotReport r;
  auto it = robots_.find(robot_id);
  if (it == robots_.end()) {
    r.alive = false;
    return r;
  }
  const auto& pose = it->second.body.pose();
  r.pose = Pose2d{pose.x_mm, pose.y_mm, pose.heading_rad};
  r.has_path = it->second.body.has_path();
  r.odometer_mm = it->second.body.odometer_mm();
  r.alive = it->second.alive;
  return r;
}

}  // namespace swarm::gateway
