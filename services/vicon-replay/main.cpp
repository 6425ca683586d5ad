// swarm-vicon-replay: stands in for Vicon Tracker's UDP object stream. Sends a recording (CSV or
// JSONL) or synthetic robots moving on a circle to host:port at a fixed rate.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>

#include "swarm/core/error.hpp"
#include "swarm/devices/vicon_emulator.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  swarm::devices::ReplayOptions opt;
  std::string file;
  bool quiet = false;
  CLI::App app{
      "swarm-vicon-replay: sends Vicon Tracker UDP object-stream datagrams (recorded or "
      "synthetic) to host:port"};
  app.add_option("--host", opt.emulator.host, "destination IP address")->capture_default_str();
  app.add_option("--port", opt.emulator.port, "destination UDP port")->capture_default_str();
  app.add_option("--file", file,
                 "recording to replay: .csv (frame,object,x_mm,y_mm,z_mm,rx_rad,"
                 "ry_rad,rz_rad) or .jsonl; without it, synthetic robots");
  app.add_option("--synthetic", opt.synthetic.count, "number of synthetic robots (robot1..robotN)")
      ->capture_default_str();
  app.add_option("--radius", opt.synthetic.radius_mm, "synthetic circle radius (mm)")
      ->capture_default_str();
  app.add_option("--center-x", opt.synthetic.center_x_mm, "synthetic circle centre x (mm)")
      ->capture_default_str();
  app.add_option("--center-y", opt.synthetic.center_y_mm, "synthetic circle centre y (mm)")
      ->capture_default_str();
  app.add_option("--period", opt.synthetic.period_s, "synthetic time per lap (s)")
      ->capture_default_str();
  app.add_option("--rate", opt.rate_hz, "datagrams per second")->capture_default_str();
  app.add_option("--noise-mm", opt.emulator.noise_mm, "Gaussian noise on every value (mm)")
      ->capture_default_str();
  app.add_option("--seed", opt.emulator.seed, "noise seed")->capture_default_str();
  app.add_option("--frames", opt.max_frames, "stop after this many datagrams (0: no limit)")
      ->capture_default_str();
  app.add_option("--seconds", opt.max_seconds, "stop after this many seconds (0: no limit)")
      ->capture_default_str();
  app.add_flag("--loop", opt.loop,
               "replay the recording again and again (frame numbers keep rising)");
  app.add_flag("--quiet", quiet, "no summary line at the end");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : swarm::kExitBadInput;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    if (!file.empty()) opt.recording = swarm::devices::load_vicon_recording(file);
    const auto stats =
        swarm::devices::run_replay(opt, g_stop, [](swarm::devices::LogLevel, const std::string& m) {
          std::cerr << "swarm-vicon-replay: " << m << "\n";
        });
    if (!quiet) {
      std::cout << "swarm-vicon-replay: sent " << stats.sent << " datagrams (" << stats.failed
                << " failed) in " << stats.seconds << " s to " << opt.emulator.host << ":"
                << opt.emulator.port << "\n";
    }
    return stats.failed == 0 ? 0 : swarm::kExitRuntime;
  } catch (const swarm::InputError& e) {
    std::cerr << "swarm-vicon-replay: error: " << e.what() << "\n";
    return swarm::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "swarm-vicon-replay: error: " << e.what() << "\n";
    return swarm::kExitRuntime;
  }
}
