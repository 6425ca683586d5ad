#pragma once
// One interface per kind of device: a pose source gives the poses to publish. Backends are picked
// by name from the configuration; the sim stand-in publishes the same topic, with the same type, as
// the real motion-capture backend.
//
// Two cadences: a Periodic source (sim) makes one pose per robot each 1/rate_hz tick when polled;
// an EventDriven source (vicon) is woken by its input (wait_for_input), and poll() returns what
// arrived since the previous poll, so each mocap frame goes out as soon as it is received.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarm/dds/participant.hpp"
#include "swarm/localization/config.hpp"
#include "swarm/msg/types.hpp"
#include "swarm/service/health.hpp"

namespace swarm::localization {

enum class Cadence { kPeriodic, kEventDriven };

/// What the source thinks of its device, re-evaluated every 1/rate_hz.
struct SourceStatus {
  swarm::service::HealthLevel level = swarm::service::HealthLevel::kOk;
  std::string message = "publishing";
};

class PoseSource {
 public:
  virtual ~PoseSource() = default;
  /// Periodic: the poses of this tick. EventDriven: the poses that arrived since the last poll
  /// (source stamp, frame, position, heading, quality filled in; header.stamp_ns may be preset,
  /// by vicon to the receive time, by sim to the run's clock; else the service stamps it).
  virtual std::vector<swarm::msg::RobotPose> poll(std::int64_t now_ns) = 0;
  virtual std::string name() const = 0;
  virtual Cadence cadence() const { return Cadence::kPeriodic; }
  /// EventDriven only: blocks until input may be ready or `max_wait` passes. Never throws.
  virtual void wait_for_input(std::chrono::nanoseconds max_wait) { (void)max_wait; }
  /// Health of the source at `now_ns` (never throws).
  virtual SourceStatus status(std::int64_t now_ns) {
    (void)now_ns;
    return {};
  }
  /// One line for the start-up log: what is published, from where.
  virtual std::string describe() const = 0;
  /// Count of inputs rejected as invalid since start (bad ground truth, bad datagrams).
  virtual std::uint64_t rejected() const { return 0; }
  /// Count of inputs accepted since start (datagrams), for health.messages_in.
  virtual std::uint64_t received() const { return 0; }
};

/// Builds the backend named in `config.backend`; an unknown name is an InputError. Device errors
/// (a UDP port that cannot be bound) are std::runtime_error naming the address.
std::unique_ptr<PoseSource> make_pose_source(const LocalizationConfig& config,
                                             swarm::dds::Participant& participant);

}  // namespace swarm::localization
