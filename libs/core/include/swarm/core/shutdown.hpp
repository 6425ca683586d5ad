#pragma once
// Signal-clean, bounded runs: SIGINT/SIGTERM and a --duration deadline both end the main loop.
#include <chrono>
#include <optional>

namespace swarm {

class Shutdown {
 public:
  /// Installs SIGINT/SIGTERM handlers (once per process).
  static void install_signal_handlers();
  /// True once a signal arrived or request() was called.
  static bool requested();
  static void request();
  /// Sleeps until shutdown is requested or `timeout` passes; returns requested().
  static bool wait_for(std::chrono::nanoseconds timeout);
  /// Signal number that caused the shutdown, 0 if none.
  static int signal_number();
};

/// A deadline from an optional duration in seconds (nullopt or <= 0: none).
class Deadline {
 public:
  explicit Deadline(std::optional<double> seconds);
  bool expired() const;
  /// Time left, capped at `cap`.
  std::chrono::nanoseconds remaining(std::chrono::nanoseconds cap) const;

 private:
  std::optional<std::chrono::steady_clock::time_point> at_;
};

}  // namespace swarm
