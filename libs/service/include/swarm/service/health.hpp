#pragma once
// Service health, published on rt/swarm/health (reliable, transient local, keyed by service name)
// once a second and whenever the level changes, so the launcher and monitors see every service.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "swarm/dds/endpoints.hpp"

namespace swarm::service {

enum class HealthLevel { kOk, kWarn, kError, kStopping };

class HealthReporter {
 public:
  HealthReporter(swarm::dds::Participant& participant, std::string service, std::string backend,
                 std::string run_id);
  ~HealthReporter();  ///< publishes HEALTH_STOPPING, then stops its thread
  HealthReporter(const HealthReporter&) = delete;
  HealthReporter& operator=(const HealthReporter&) = delete;

  void set(HealthLevel level, const std::string& message);
  void count_in(std::uint64_t n = 1) { in_ += n; }
  void count_out(std::uint64_t n = 1) { out_ += n; }
  void count_rejected(std::uint64_t n = 1) { rejected_ += n; }
  std::uint64_t rejected() const { return rejected_.load(); }
  std::uint64_t messages_out() const { return out_.load(); }
  std::uint64_t messages_in() const { return in_.load(); }

 private:
  void publish();
  void loop();

  swarm::dds::Writer<swarm::msg::ServiceHealth> writer_;
  std::string service_, backend_, run_id_, host_;
  std::mutex mutex_;
  HealthLevel level_ = HealthLevel::kOk;
  std::string message_ = "starting";
  std::atomic<std::uint64_t> in_{0}, out_{0}, rejected_{0};
  std::uint64_t last_out_ = 0;
  std::int64_t last_publish_ns_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/// Wall-clock ns since the epoch.
std::int64_t wall_ns();

}  // namespace swarm::service
