// Backends by name. A new backend (xbee) adds its name to known_backends() and a branch here.
#include "swarm/core/error.hpp"
#include "swarm/gateway/backend.hpp"
#include "swarm/gateway/config.hpp"
#include "swarm/gateway/sim_backend.hpp"

namespace swarm::gateway {

const std::vector<std::string>& known_backends() {
  static const std::vector<std::string> names{"sim"};
  return names;
}

std::unique_ptr<RobotBackend> make_backend(const GatewayConfig& config) {
  if (config.backend == "sim") {
    std::vector<SimRobotStart> starts;
    for (const auto& r : config.world.robots) {
      starts.push_back({r.id, Pose2d{r.start_mm.x(), r.start_mm.y(), r.heading_rad}});
    }
    return std::make_unique<SimBackend>(starts, config.sim.limits, config.sim.faults);
  }
  throw_input_error("backend", "", "unknown gateway backend (known: sim)", config.backend);
}

}  // namespace swarm::gateway
