#pragma once
// The vicon backend: Vicon Tracker's UDP object stream (swarm::devices::ViconReceiver) turned into
// RobotPose messages. Event driven: every datagram's poses are published as they arrive; the
// io_context runs on the service loop's thread (wait_for_input / poll), so there are no locks.
//
// Quality: a received pose is POSE_OK, or POSE_STALE when its values are Tracker's exact repeats
// or it follows a frame gap. When a robot's object goes missing or no fresh pose came for
// stale.max_age_s, a POSE_LOST pose with the last known position, frame and source stamp is
// published at once and then once a second while it stays lost.
#include <boost/asio/io_context.hpp>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "swarm/devices/vicon_receiver.hpp"
#include "swarm/localization/pose_source.hpp"

namespace swarm::localization {

/// What the backend knows about one configured robot.
struct ViconRobotState {
  int robot_id = 0;
  std::string object_name;
  bool seen = false;                                ///< a pose has arrived since start
  bool stale = true;                                ///< stale until its first pose
  std::uint8_t reasons = swarm::devices::kMissing;  ///< StaleReason bits while stale
  bool lost = false;               ///< seen, then missing or no fresh pose for stale.max_age_s
  std::int64_t last_fresh_ns = 0;  ///< receive stamp of the last fresh (not repeated) pose
};

/// POSE_STALE for repeated values or a frame gap, else POSE_OK.
swarm::msg::PoseQuality quality_of(const swarm::devices::TrackedPose& pose);
/// The message of one received pose: header.stamp_ns = receive stamp, heading in [-pi, pi],
/// source "vicon" (run_id is the service's to fill).
swarm::msg::RobotPose to_pose_message(const swarm::devices::TrackedPose& pose);
/// WARN (with every reason, joined by "; ") when no datagram arrived yet, the rate is out of its
/// band, or a robot is not seen/stale/lost; else OK "tracking N robot(s)".
SourceStatus assess_vicon(const swarm::devices::ViconStats& stats,
                          const std::vector<ViconRobotState>& robots,
                          const swarm::devices::ViconConfig& config);

class ViconPoseSource : public PoseSource {
 public:
  /// Binds the UDP port at once: InputError for a bad address, std::runtime_error naming
  /// address:port when it cannot be bound.
  ViconPoseSource(const swarm::devices::ViconConfig& config, swarm::devices::LogFn log,
                  swarm::devices::ClockFn clock = swarm::devices::system_now_ns);
  ~ViconPoseSource() override;

  std::vector<swarm::msg::RobotPose> poll(std::int64_t now_ns) override;
  std::string name() const override { return "vicon"; }
  Cadence cadence() const override { return Cadence::kEventDriven; }
  void wait_for_input(std::chrono::nanoseconds max_wait) override;
  SourceStatus status(std::int64_t now_ns) override;
  std::string describe() const override;
  /// Datagrams that failed to decode plus objects dropped for non-finite values.
  std::uint64_t rejected() const override;
  std::uint64_t received() const override;

  std::uint16_t local_port() const { return receiver_->local_port(); }
  const swarm::devices::ViconStats& stats() const { return receiver_->tracker().stats(); }
  const std::vector<ViconRobotState>& robots() const { return robots_; }

 private:
  void on_pose(const swarm::devices::TrackedPose& pose);
  void on_stale(const swarm::devices::StalenessChange& change);
  ViconRobotState* robot(int id);
  void queue_lost(int robot_id, std::int64_t now_ns);
  void update_lost(std::int64_t now_ns);
  void log_rejected(std::int64_t now_ns);

  swarm::devices::ViconConfig config_;
  swarm::devices::LogFn log_;
  swarm::devices::ClockFn clock_;
  boost::asio::io_context io_;
  std::unique_ptr<swarm::devices::ViconReceiver> receiver_;
  std::vector<ViconRobotState> robots_;
  std::map<int, swarm::msg::RobotPose> last_;  ///< last published measurement per robot
  std::vector<swarm::msg::RobotPose> pending_;
  std::int64_t last_lost_repeat_ns_ = 0;
  std::int64_t last_reject_log_ns_ = 0;
  std::uint64_t rejected_logged_ = 0;
};

}  // namespace swarm::localization
