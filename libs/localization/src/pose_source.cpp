// The backend factory: a name from the configuration -> a PoseSource.
#include "swarm/localization/pose_source.hpp"

#include <spdlog/spdlog.h>

#include "backends.hpp"
#include "swarm/core/error.hpp"
#include "swarm/devices/spdlog_sink.hpp"
#include "swarm/localization/vicon_pose_source.hpp"

namespace swarm::localization {

using swarm::devices::spdlog_sink;

std::unique_ptr<PoseSource> make_pose_source(const LocalizationConfig& config,
                                             swarm::dds::Participant& participant) {
  if (config.backend == "sim") return make_sim_pose_source(config.sim, participant);
  if (config.backend == "vicon") {
    if (!config.vicon.configured) {
      throw_input_error("backend", "vicon", "needs a \"vicon\" section (object -> robot id map)");
    }
    return std::make_unique<ViconPoseSource>(config.vicon.device, spdlog_sink());
  }
  std::string known;
  for (const auto& b : known_backends()) known += (known.empty() ? "" : ", ") + b;
  throw_input_error("backend", "", "unknown localization backend (known: " + known + ")",
                    config.backend);
}

}  // namespace swarm::localization
