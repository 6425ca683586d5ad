#pragma once
// Logging is injected: device libraries report through a callback the service connects to its
// spdlog logger (or a test collects). An empty LogFn discards messages.
#include <functional>
#include <string>

namespace swarm::devices {

enum class LogLevel { kDebug, kInfo, kWarn, kError };
using LogFn = std::function<void(LogLevel, const std::string&)>;

inline void log_to(const LogFn& log, LogLevel level, const std::string& message) {
  if (log) log(level, message);
}

/// Nanoseconds since the epoch; injected wherever time matters so tests need not sleep.
using ClockFn = std::function<long long()>;
/// std::chrono::system_clock now, in ns since the epoch.
long long system_now_ns();

}  // namespace swarm::devices
