#include "swarm/devices/spdlog_sink.hpp"

#include <spdlog/spdlog.h>

namespace swarm::devices {

LogFn spdlog_sink() {
  auto log = spdlog::default_logger();
  return [log](LogLevel level, const std::string& message) {
    switch (level) {
      case LogLevel::kDebug:
        log->debug("{}", message);
        break;
      case LogLevel::kInfo:
        log->info("{}", message);
        break;
      case LogLevel::kWarn:
        log->warn("{}", message);
        break;
      case LogLevel::kError:
        log->error("{}", message);
        break;
    }
  };
}

}  // namespace swarm::devices
