#pragma once
// Fast DDS's own log (discovery errors, XML problems, transport failures) forwarded into spdlog, so
// a service has one log stream with one format.
#include <spdlog/logger.h>

#include <memory>

namespace swarm::dds {

/// Replaces Fast DDS's stdout consumer by one that writes into `logger` (warnings and errors).
void forward_fastdds_log(std::shared_ptr<spdlog::logger> logger);

}  // namespace swarm::dds
