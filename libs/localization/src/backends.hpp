#pragma once
// Constructors of the backends, for the factory (pose_source.cpp); not part of the public API.
#include <memory>

#include "swarm/localization/pose_source.hpp"

namespace swarm::localization {

std::unique_ptr<PoseSource> make_sim_pose_source(const SimBackendConfig& config,
                                                 swarm::dds::Participant& participant);

}  // namespace swarm::localization
