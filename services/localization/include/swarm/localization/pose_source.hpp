#pragma once
// One interface per kind of device: a pose source gives the poses of this tick. Backends are picked
// by name from the configuration; the sim stand-in publishes the same topic, with the same type, as
// the real motion-capture backend.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarm/dds/participant.hpp"
#include "swarm/localization/config.hpp"
#include "swarm/msg/types.hpp"

namespace swarm::localization {

class PoseSource {
 public:
  virtual ~PoseSource() = default;
  /// The poses to publish now (source stamp, frame, position, heading, quality filled in).
  virtual std::vector<swarm::msg::RobotPose> poll(std::int64_t now_ns) = 0;
  virtual std::string name() const = 0;
  /// Count of inputs rejected as invalid since start (bad ground truth, bad datagrams).
  virtual std::uint64_t rejected() const { return 0; }
};

/// Builds the backend named in `config.backend`; an unknown name is an InputError.
std::unique_ptr<PoseSource> make_pose_source(const LocalizationConfig& config,
                                             swarm::dds::Participant& participant);

}  // namespace swarm::localization
