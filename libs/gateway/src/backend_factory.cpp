// Backends by name. "xbee" drives the robots on its link; world robots not on it are simulated in
// the same gateway (MixedBackend).
#include "swarm/core/error.hpp"
#include "swarm/devices/spdlog_sink.hpp"
#include "swarm/gateway/backend.hpp"
#include "swarm/gateway/config.hpp"
#include "swarm/gateway/mixed_backend.hpp"
#include "swarm/gateway/sim_backend.hpp"
#include "swarm/gateway/xbee_backend.hpp"

namespace swarm::gateway {

const std::vector<std::string>& known_backends() {
  static const std::vector<std::string> names{"sim", "xbee"};
  return names;
}

namespace {

std::unique_ptr<RobotBackend> make_xbee(const GatewayConfig& config) {
  std::vector<XbeeRobotStart> real;
  std::vector<SimRobotStart> simulated;
  for (const auto& r : config.world.robots) {
    const Pose2d start{r.start_mm.x(), r.start_mm.y(), r.heading_rad};
    bool on_link = false;
    for (const auto& a : config.xbee.link.robots)
      on_link = on_link || a.robot_id == static_cast<int>(r.id);
    if (on_link) {
      real.push_back({r.id, start});
    } else {
      simulated.push_back({r.id, start});
    }
  }
  std::unique_ptr<RobotBackend> xbee;
  try {
    xbee = std::make_unique<XbeeBackend>(config.xbee, real, config.world.arena,
                                         devices::spdlog_sink());
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    // The configured port is not there (unplugged, wrong name): the configuration is wrong.
    throw_input_error("gateway xbee backend", "xbee.serial.device", e.what(),
                      config.xbee.serial.device);
  }
  if (simulated.empty()) return xbee;
  auto sim = std::make_unique<SimBackend>(simulated, config.sim.limits, config.sim.faults);
  if (config.world.obstacles->floor()) {
    sim->watch_floor(config.world.obstacles->floor(), config.world.robot_radius_mm);
  }
  return std::make_unique<MixedBackend>(std::move(xbee), std::move(sim));
}

}  // namespace

std::unique_ptr<RobotBackend> make_backend(const GatewayConfig& config) {
  if (config.backend == "sim") {
    std::vector<SimRobotStart> starts;
    for (const auto& r : config.world.robots) {
      starts.push_back({r.id, Pose2d{r.start_mm.x(), r.start_mm.y(), r.heading_rad}});
    }
    auto sim = std::make_unique<SimBackend>(starts, config.sim.limits, config.sim.faults);
    if (config.world.obstacles->floor()) {
      sim->watch_floor(config.world.obstacles->floor(), config.world.robot_radius_mm);
    }
    return sim;
  }
  if (config.backend == "xbee") return make_xbee(config);
  throw_input_error("backend", "", "unknown gateway backend (known: sim, xbee)", config.backend);
}

}  // namespace swarm::gateway
