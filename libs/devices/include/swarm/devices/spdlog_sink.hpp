#pragma once
// The services' bridge from the device layer's LogFn to spdlog (the service's default logger).
#include "swarm/devices/log.hpp"

namespace swarm::devices {

/// A LogFn writing to spdlog's default logger as it is when this is called.
LogFn spdlog_sink();

}  // namespace swarm::devices
