#pragma once
// swarm-device-emulator: the lab without hardware, read off a launch file so that the emulator
// and the services agree by construction (docs/devices.md, "Emulated lab").
//  - The robots on the gateway's XBee link (gateway config xbee.link.robots) are Shield-Bots in
//    software (the firmware's behaviour, deadman included) behind one emulated XBee on a pty, at
//    the world's starts; they move when commanded.
//  - A Vicon Tracker: their true poses as UDP object-stream datagrams to 127.0.0.1 and the port of
//    the localization's vicon section, object names from vicon.robots, at frame_rate_hz.
//  - RSSI radios: each robot carries its own sensing XBee (rssi config xbee.robots[].device; the
//    shared xbee.serial.device radio rides on the lowest-id robot on the link). Each radio hears
//    the source (xbee.rssi.source_address) every inject_period_s at the world's field value at its
//    robot's true position (rounded to whole dBm, as DB reports it).
// Each pty's slave is symlinked at the device path the launch file names, so the services open
// exactly what their configuration says.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "swarm/codecs/xbee_frame.hpp"
#include "swarm/world/world.hpp"

namespace swarm::device_emulator {

struct EmulatedRobot {
  std::uint32_t id = 0;
  std::uint64_t address64 = 0;
  std::string vicon_object;  ///< "" when localization is not vicon
};

struct RssiRadioPlan {
  std::string device;          ///< the path the rssi service opens
  std::uint32_t robot_id = 0;  ///< whose position it senses
};

struct EmulatorPlan {
  swarm::world::World world;
  codecs::ApiMode robot_api_mode = codecs::ApiMode::kEscaped;
  std::string robot_device;  ///< gateway xbee.serial.device ("" = no robot link)
  std::vector<EmulatedRobot> robots;
  std::uint16_t vicon_port = 0;  ///< 0 = no Vicon stream
  double vicon_rate_hz = 100.0;
  double vicon_noise_mm = 0.3;
  codecs::ApiMode rssi_api_mode = codecs::ApiMode::kEscaped;
  std::uint64_t source_address64 = 0;
  std::vector<RssiRadioPlan> rssi_radios;
  double rssi_inject_period_s = 0.02;
  std::uint64_t seed = 1;
};

/// Reads the launch file (swarm::launch format) and derives what to emulate; InputError naming
/// file and field when the launch file is not one the emulator can serve (no xbee gateway, ...).
EmulatorPlan plan_from_launch_file(const std::filesystem::path& launch_file);

struct EmulatorSummary {
  std::uint64_t vicon_frames = 0, robot_commands = 0, rssi_queries = 0;
};

/// Runs until SIGINT/SIGTERM or duration_s (<= 0: no limit). Prints "ready" lines naming each
/// device once everything listens, so a script can wait for them.
EmulatorSummary run(const EmulatorPlan& plan, double duration_s);

}  // namespace swarm::device_emulator
