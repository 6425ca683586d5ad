#pragma once
// The DDS names of the topics given on a command line (short names work): an InputError names
// an unknown one. Shared by export and replay.
#include <string>
#include <vector>

namespace swarm::recorder {

std::vector<std::string> full_topic_names(const std::vector<std::string>& names);

}  // namespace swarm::recorder
