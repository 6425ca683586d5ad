#pragma once
// When a service's loop ends: SIGINT/SIGTERM (swarm::Shutdown), the --duration deadline, or a
// stop() from another thread (a test running the service in process, a launcher-side owner).
#include <atomic>
#include <chrono>
#include <optional>

#include "swarm/core/shutdown.hpp"

namespace swarm::service {

class StopSignal {
 public:
  explicit StopSignal(std::optional<double> duration_s) : deadline_(duration_s) {}

  void request() { stop_.store(true); }
  bool requested() const {
    return stop_.load() || swarm::Shutdown::requested() || deadline_.expired();
  }
  /// Time to the --duration deadline, capped at `cap` (a loop's longest sleep).
  std::chrono::nanoseconds remaining(std::chrono::nanoseconds cap) const {
    return deadline_.remaining(cap);
  }

 private:
  swarm::Deadline deadline_;
  std::atomic<bool> stop_{false};
};

}  // namespace swarm::service
