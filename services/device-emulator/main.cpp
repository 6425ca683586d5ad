// swarm-device-emulator: Shield-Bots, a Vicon Tracker and RSSI radios in software, for a launch
// file whose services use the real backends (gateway xbee, localization vicon, rssi xbee).
#include <CLI/CLI.hpp>

#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/device_emulator/emulator.hpp"
#include "swarm/service/cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-device-emulator: emulates the devices a launch file's real backends talk to. The "
      "robots on the gateway's xbee link become simulated Shield-Bots (firmware behaviour, "
      "deadman) behind an XBee on a pseudo-terminal; with localization vicon their true poses "
      "stream as Vicon UDP datagrams to 127.0.0.1:<vicon.port>; with rssi xbee each RSSI radio "
      "hears the source at the world's field value at its robot. Every pty is symlinked at the "
      "device path the launch file names. Start it before swarm-launch on the same launch file."};
  std::string launch_file, log_level = "info";
  double duration_s = 0;
  app.add_option("launch_file", launch_file, "launch file, e.g. deploy/launch/emulated.json")
      ->required();
  app.add_option("--duration", duration_s,
                 "stop after this many seconds (0: run until SIGINT/SIGTERM)")
      ->capture_default_str();
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")
      ->capture_default_str();
  return swarm::service::guarded_main("swarm-device-emulator", app, [&] {
    app.parse(argc, argv);
    const auto plan = swarm::device_emulator::plan_from_launch_file(launch_file);
    auto log = swarm::make_logger("device-emulator", log_level);
    swarm::Shutdown::install_signal_handlers();
    const auto s = swarm::device_emulator::run(plan, duration_s);
    log->info(
        "stopping: {} Vicon frame(s), {} robot command(s) delivered, {} RSSI DB queries answered",
        s.vicon_frames, s.robot_commands, s.rssi_queries);
    return 0;
  });
}
