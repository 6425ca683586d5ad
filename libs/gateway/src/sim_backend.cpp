#include "swarm/gateway/sim_backend.hpp"

#include <spdlog/spdlog.h>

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

void SimBackend::watch_floor(std::shared_ptr<const swarm::map::MapFile> floor, double radius_mm) {
  floor_ = std::move(floor);
  radius_mm_ = radius_mm;
}

void SimBackend::check_floor(std::uint32_t id, Robot& robot) {
  const auto& pose = robot.body.pose();
  const Eigen::Vector2d p(pose.x_mm, pose.y_mm);
  // A tenth of a millimetre of tolerance: a path that keeps exactly R is not a collision.
  const double clearance =
      swarm::map::clearance_mm(floor_->grid, p, radius_mm_, floor_->unknown_is_free);
  const bool inside = clearance < radius_mm_ - 0.1;
  if (inside && !robot.in_obstacle) {
    ++floor_violations_;
    spdlog::error(
        "sim robot {} entered an obstacle of the floor map {} at ({:.0f}, {:.0f}) mm: its body "
        "(radius {:g} mm) is {:.1f} mm from an occupied cell",
        id, floor_->yaml_path.filename().string(), p.x(), p.y(), radius_mm_, clearance);
  }
  robot.in_obstacle = inside;
}

void SimBackend::step(std::int64_t now_ns, double dt_s) {
  (void)now_ns;
  if (halted_) return;
  for (auto& [id, robot] : robots_) {
    if (!robot.alive) continue;
    robot.body.step(dt_s);
    if (floor_) check_floor(id, robot);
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
