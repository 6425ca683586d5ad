#include "swarm/gateway/mixed_backend.hpp"

#include <algorithm>

namespace swarm::gateway {

MixedBackend::MixedBackend(std::unique_ptr<RobotBackend> real,
                           std::unique_ptr<RobotBackend> simulated)
    : real_(std::move(real)), sim_(std::move(simulated)) {
  for (const auto id : real_->robot_ids()) real_ids_.insert(id);
}

std::vector<std::uint32_t> MixedBackend::robot_ids() const {
  auto ids = real_->robot_ids();
  for (const auto id : sim_->robot_ids()) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

RobotBackend& MixedBackend::owner(std::uint32_t id) const {
  return real_ids_.count(id) ? *real_ : *sim_;
}

std::string MixedBackend::robot_backend(std::uint32_t id) const { return owner(id).name(); }

void MixedBackend::begin_iteration(std::uint32_t iteration) {
  real_->begin_iteration(iteration);
  sim_->begin_iteration(iteration);
}

void MixedBackend::drive(std::uint32_t id, const std::vector<Eigen::Vector2d>& path) {
  owner(id).drive(id, path);
}

void MixedBackend::cancel(std::uint32_t id) { owner(id).cancel(id); }

void MixedBackend::set_halted(bool halted) {
  real_->set_halted(halted);
  sim_->set_halted(halted);
}

void MixedBackend::step(std::int64_t now_ns, double dt_s) {
  real_->step(now_ns, dt_s);
  sim_->step(now_ns, dt_s);
}

RobotReport MixedBackend::report(std::uint32_t id) const { return owner(id).report(id); }

void MixedBackend::on_pose(std::uint32_t id, const Pose2d& pose, std::int64_t wall_ns) {
  if (real_ids_.count(id)) real_->on_pose(id, pose, wall_ns);
}

}  // namespace swarm::gateway
