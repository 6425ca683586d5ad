// What to emulate, derived from a launch file through the services' own configuration parsers:
// a launch file the services accept is one the emulator reads the same way.
#include <algorithm>

#include "swarm/core/error.hpp"
#include "swarm/device_emulator/emulator.hpp"
#include "swarm/gateway/config.hpp"
#include "swarm/launch/launch_file.hpp"
#include "swarm/localization/config.hpp"
#include "swarm/rssi/config.hpp"

namespace swarm::device_emulator {

EmulatorPlan plan_from_launch_file(const std::filesystem::path& file) {
  const auto launch = swarm::launch::load_launch_file(file, {});
  const std::string where = file.string();
  auto config_of = [&](const swarm::launch::ServiceEntry& s) {
    return swarm::ConfigNode::from_json(swarm::launch::service_config(launch, s, "emulator", 0),
                                        where + " (" + s.role + " config)");
  };
  EmulatorPlan plan;
  plan.world = launch.world;
  plan.seed = launch.world.seed;

  const auto* gateway = launch.find("gateway");
  if (!gateway || gateway->backend != "xbee") {
    throw_input_error(where, "services[gateway].backend",
                      "the emulator serves a gateway on the xbee backend",
                      gateway ? gateway->backend : "none");
  }
  const auto gw = swarm::gateway::parse_config(config_of(*gateway));
  plan.robot_device = gw.xbee.serial.device;
  plan.robot_api_mode = gw.xbee.serial.api_mode;
  for (const auto& a : gw.xbee.link.robots) {
    plan.robots.push_back({static_cast<std::uint32_t>(a.robot_id), a.address64, ""});
  }
  std::sort(plan.robots.begin(), plan.robots.end(),
            [](const auto& a, const auto& b) { return a.id < b.id; });

  if (const auto* loc = launch.find("localization"); loc && loc->backend == "vicon") {
    const auto lc = swarm::localization::parse_config(config_of(*loc));
    plan.vicon_port = lc.vicon.device.port;
    plan.vicon_rate_hz = lc.vicon.device.frame_rate_hz;
    if (plan.vicon_port == 0)
      throw_input_error(where, "localization.vicon.port", "must be a fixed port for the emulator",
                        "0");
    for (auto& r : plan.robots) {
      for (const auto& v : lc.vicon.device.robots) {
        if (v.robot_id == static_cast<int>(r.id)) r.vicon_object = v.object_name;
      }
    }
  }

  if (const auto* rs = launch.find("rssi"); rs && rs->backend == "xbee") {
    const auto rc = swarm::rssi::parse_config(config_of(*rs));
    plan.rssi_api_mode = rc.xbee.serial.api_mode;
    plan.source_address64 = rc.xbee.rssi.source_address64;
    if (plan.robots.empty())
      throw_input_error(where, "gateway.xbee.link.robots", "no robot to carry the radio", "[]");
    // The shared radio rides on the lowest-id link robot that has no radio of its own.
    std::uint32_t carrier = plan.robots.front().id;
    for (const auto& r : plan.robots) {
      if (!rc.xbee.robot_devices.count(r.id)) {
        carrier = r.id;
        break;
      }
    }
    plan.rssi_radios.push_back({rc.xbee.serial.device, carrier});
    for (const auto& [id, device] : rc.xbee.robot_devices) {
      const bool on_link = std::any_of(plan.robots.begin(), plan.robots.end(),
                                       [&](const auto& r) { return r.id == id; });
      if (!on_link) {
        throw_input_error(where, "rssi.xbee.robots",
                          "the emulator senses only robots on the gateway's xbee link",
                          std::to_string(id));
      }
      plan.rssi_radios.push_back({device, id});
    }
  }
  return plan;
}

}  // namespace swarm::device_emulator
