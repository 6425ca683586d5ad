#pragma once
// The sim backend: one swarm::devices::UnicycleRobot (the project's robot model) per robot of the
// world, starting at the world's starts, and fault injection: a robot listed in `faults` with
// die_at_iteration i stops moving and reporting (alive = false) when the plan of iteration i
// begins, as if its battery died.
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "swarm/devices/unicycle_robot.hpp"
#include "swarm/gateway/backend.hpp"
#include "swarm/map/map_file.hpp"

namespace swarm::gateway {

struct InjectedFault {
  std::uint32_t robot_id = 0;
  std::uint32_t die_at_iteration = 0;
};

struct SimRobotStart {
  std::uint32_t id = 0;
  Pose2d pose;
};

class SimBackend final : public RobotBackend {
 public:
  /// Throws InputError for bad limits, duplicate ids or a fault naming an unknown robot.
  SimBackend(const std::vector<SimRobotStart>& robots, swarm::devices::KinematicLimits limits,
             std::vector<InjectedFault> faults = {});

  /// The simulation's truth about walls: on a floor map, a robot whose body (radius_mm) comes
  /// into an obstacle cell is a fault, logged once each time it happens and counted (the robots
  /// are not stopped: the plan that sent them there is the bug to find).
  void watch_floor(std::shared_ptr<const swarm::map::MapFile> floor, double radius_mm);
  std::uint64_t floor_violations() const override { return floor_violations_; }

  std::string name() const override { return "sim"; }
  std::vector<std::uint32_t> robot_ids() const override;
  void begin_iteration(std::uint32_t iteration) override;
  void drive(std::uint32_t robot_id, const std::vector<Eigen::Vector2d>& path) override;
  void cancel(std::uint32_t robot_id) override;
  void set_halted(bool halted) override { halted_ = halted; }
  void step(std::int64_t now_ns, double dt_s) override;
  RobotReport report(std::uint32_t robot_id) const override;
  bool simulated() const override { return true; }

 private:
  struct Robot {
    swarm::devices::UnicycleRobot body;
    bool alive = true;
    bool in_obstacle = false;  ///< inside an obstacle of the floor map now (logged on entry)
  };
  void check_floor(std::uint32_t id, Robot& robot);
  std::map<std::uint32_t, Robot> robots_;
  std::vector<InjectedFault> faults_;
  bool halted_ = false;
  std::shared_ptr<const swarm::map::MapFile> floor_;
  double radius_mm_ = 0.0;
  std::uint64_t floor_violations_ = 0;
};

}  // namespace swarm::gateway
