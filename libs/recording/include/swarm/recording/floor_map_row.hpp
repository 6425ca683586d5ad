#pragma once
// The floor map a run's configuration names (RunConfig.config_json: resolved_world.obstacles.map),
// read from its files for the recording's maps table.
#include <optional>
#include <string>

#include "swarm/recording/recording.hpp"

namespace swarm::recording {

/// The map's files when the run names one; nullopt when it names none, or (with `why` saying so)
/// when the files cannot be read here or are no longer the ones the run named (another digest).
std::optional<MapRow> floor_map_of_run(const std::string& config_json, std::string& why);

}  // namespace swarm::recording
