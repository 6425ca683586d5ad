#pragma once
// A mixed swarm: some robots on the XBee link, the others simulated, in one gateway. Calls go to
// the backend that owns the robot; robot_backend(id) says which ("xbee" or "sim"), and the
// gateway puts it in every RobotStatus, so the recording says which robot was which.
// The run's clock is wall time (real robots cannot run faster). Nothing else tracks the simulated
// robots, so the gateway publishes their poses on rt/swarm/poses itself (simulated_robot_ids()).
#include <memory>
#include <set>

#include "swarm/gateway/backend.hpp"

namespace swarm::gateway {

class MixedBackend final : public RobotBackend {
 public:
  MixedBackend(std::unique_ptr<RobotBackend> real, std::unique_ptr<RobotBackend> simulated);

  std::string name() const override { return "mixed"; }
  std::vector<std::uint32_t> robot_ids() const override;
  std::string robot_backend(std::uint32_t id) const override;
  std::vector<std::uint32_t> simulated_robot_ids() const override { return sim_->robot_ids(); }
  void begin_iteration(std::uint32_t iteration) override;
  void drive(std::uint32_t id, const std::vector<Eigen::Vector2d>& path) override;
  void cancel(std::uint32_t id) override;
  void set_halted(bool halted) override;
  void step(std::int64_t now_ns, double dt_s) override;
  RobotReport report(std::uint32_t id) const override;
  std::uint64_t floor_violations() const override { return sim_->floor_violations(); }
  std::uint64_t rejected_input() const override {
    return real_->rejected_input() + sim_->rejected_input();
  }
  void on_pose(std::uint32_t id, const Pose2d& pose, std::int64_t wall_ns) override;

 private:
  RobotBackend& owner(std::uint32_t id) const;
  std::unique_ptr<RobotBackend> real_, sim_;
  std::set<std::uint32_t> real_ids_;
};

}  // namespace swarm::gateway
