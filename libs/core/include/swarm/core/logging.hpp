#pragma once
// Named spdlog loggers for services and tools; everything goes to stderr so stdout stays for data
// (swarm-monitor echo, JSON results).
#include <spdlog/logger.h>

#include <memory>
#include <string>

namespace swarm {

/// A logger named `name` writing to stderr at `level` ("trace", "debug", "info", "warn", "error",
/// "off"); an unknown level is an InputError naming it. Also made the spdlog default logger.
std::shared_ptr<spdlog::logger> make_logger(const std::string& name,
                                            const std::string& level = "info");

}  // namespace swarm
