#pragma once
// Which arrivals to sample, without DDS: RobotStatus in, a MeasureRequest out for each
// ROBOT_ARRIVED (robot, iteration) not sampled yet (docs/protocol.md step 4), and for each
// ROBOT_SAMPLING stop (robot, iteration, walk point) of a Strategy 2 walk. Idempotent: a status
// repeated by the transient-local history, or an arrival the service already published before a
// restart (seen on rt/swarm/rssi), is not sampled again. A robot's requests come in order (its
// walk's stops, then its arrival), so the newest one taken per robot is all it remembers.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "swarm/msg/types.hpp"
#include "swarm/rssi/rssi_source.hpp"
#include "swarm/world/world.hpp"

namespace swarm::rssi {

class ArrivalTracker {
 public:
  enum class Verdict {
    kSample,      ///< a new arrival: measure it
    kNotArrival,  ///< another state (moving, waiting, ...): nothing to do
    kDone,        ///< this robot's arrival of this or a later iteration was sampled already
    kRejected,    ///< bad input: unknown robot or non-finite position (count it)
  };
  struct Result {
    Verdict verdict = Verdict::kNotArrival;
    MeasureRequest request;  ///< valid for kSample
    std::string problem;     ///< for kRejected
  };

  explicit ArrivalTracker(const world::World& world) : world_(world) {}

  /// Looks at one status; a kSample marks the (robot, iteration) as taken.
  Result on_status(const swarm::msg::RobotStatus& status);
  /// A sample already on rt/swarm/rssi (ours before a restart): do not sample it again.
  void mark_published(std::uint32_t robot_id, std::uint32_t iteration);
  /// Forget a taken request whose measurement failed, so a repeated status can try again.
  void release(const MeasureRequest& request);

 private:
  /// Where a request falls in a robot's run: (iteration, walk point), the arrival after every stop.
  using Step = std::pair<std::uint32_t, std::uint32_t>;
  static Step step_of(std::uint32_t iteration, std::uint16_t walk_point);

  const world::World& world_;
  std::map<std::uint32_t, Step> sampled_;  // robot -> latest step sampled
};

}  // namespace swarm::rssi
