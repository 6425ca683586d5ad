#pragma once
// The robots behind the gateway. A backend drives paths and reports where each robot is; the plan
// executor (plan_executor.hpp) decides what to drive and when (slots, safety, idempotence), the
// same for every backend. Backends are picked by name from the configuration:
//   "sim"   simulated unicycle robots (sim_backend.hpp): ground truth and the clock come from it;
//   "xbee"  real Shield-Bots over the XBee robot link (xbee_backend.hpp); world robots not on the
//           link are simulated beside them (mixed_backend.hpp).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarm/gateway/types.hpp"

namespace swarm::gateway {

struct GatewayConfig;

struct RobotReport {
  Pose2d pose;               ///< where the robot is now (sim: truth; real: latest pose)
  bool has_path = false;     ///< still following the path given by drive()
  double odometer_mm = 0.0;  ///< path length driven since start
  bool alive = true;         ///< false: the robot is gone silently (sim fault injection)
  bool fault = false;        ///< true: the robot fails (link gave up); reported as ROBOT_FAULT
  std::string fault_detail;
};

class RobotBackend {
 public:
  virtual ~RobotBackend() = default;
  virtual std::string name() const = 0;
  virtual std::vector<std::uint32_t> robot_ids() const = 0;

  /// The plan of `iteration` starts now (the sim backend applies fault injection here).
  virtual void begin_iteration(std::uint32_t iteration) { (void)iteration; }
  /// Starts following `path` (mm, in order, last point = goal), replacing any current path.
  virtual void drive(std::uint32_t robot_id, const std::vector<Eigen::Vector2d>& path) = 0;
  /// Drops the robot's path; it stops where it is.
  virtual void cancel(std::uint32_t robot_id) = 0;
  /// Safety: while halted no robot moves (paths are kept and resumed afterwards).
  virtual void set_halted(bool halted) = 0;
  /// Advances to `now_ns` by dt_s (sim: integrates motion; real: one control cycle).
  virtual void step(std::int64_t now_ns, double dt_s) = 0;
  virtual RobotReport report(std::uint32_t robot_id) const = 0;

  /// A pose from localization (real backends steer with it; the sim backend ignores it).
  virtual void on_pose(std::uint32_t robot_id, const Pose2d& pose, std::int64_t wall_ns) {
    (void)robot_id;
    (void)pose;
    (void)wall_ns;
  }
  /// True for a simulator: it publishes ground truth and is the clock master.
  virtual bool simulated() const { return false; }
  /// The backend that drives this robot, as recorded in its RobotStatus ("sim", "xbee").
  virtual std::string robot_backend(std::uint32_t robot_id) const {
    (void)robot_id;
    return name();
  }
  /// Simulated robots of a backend that is not itself a simulator (a mixed swarm): nothing tracks
  /// them, so the gateway publishes their poses on rt/swarm/poses.
  virtual std::vector<std::uint32_t> simulated_robot_ids() const { return {}; }
  /// Input the backend dropped so far (garbage bytes and bad frames on a serial line): the
  /// gateway adds it to its health's rejected count.
  virtual std::uint64_t rejected_input() const { return 0; }
  /// Times a simulated robot's body entered an obstacle of the floor map (the sim's own check).
  virtual std::uint64_t floor_violations() const { return 0; }
};

/// The backends this build knows (for errors and --help).
const std::vector<std::string>& known_backends();

/// Builds the backend named `config.backend`; an unknown name is an InputError.
std::unique_ptr<RobotBackend> make_backend(const GatewayConfig& config);

}  // namespace swarm::gateway
