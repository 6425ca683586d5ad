// swarm-localization: publishes robot poses (sim mocap or Vicon Tracker) on rt/swarm/poses.
#include "swarm/localization/service.hpp"
#include "swarm/service/service_main.hpp"

int main(int argc, char** argv) {
  using namespace swarm::localization;
  return swarm::service::service_main<LocalizationConfig, LocalizationService>(
      argc, argv,
      {"swarm-localization", "localization",
       "swarm-localization: publishes robot poses (mm, rad) on rt/swarm/poses.\n"
       "Backends (\"backend\" in --config): sim (simulated mocap: follows the sim gateway's ground "
       "truth, with optional noise and dropouts, rate_hz poses per robot per second); vicon (Vicon "
       "Tracker's UDP object stream: each frame's poses are published as it arrives, rate_hz is "
       "only the health cadence; untracked_robots: simulated robots of a mixed swarm). See "
       "localization.example.json and localization.vicon.example.json.",
       default_config, parse_config});
}
