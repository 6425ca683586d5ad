#include "swarm/localization/vicon_pose_source.hpp"

#include <boost/system/system_error.hpp>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace swarm::localization {
namespace dev = swarm::devices;

namespace {

constexpr std::int64_t kSecondNs = 1'000'000'000;
// A lost robot's last pose is repeated this often, so late joiners and best-effort readers learn
// it.
constexpr std::int64_t kLostRepeatNs = kSecondNs;
// The health message is at most 255 characters: name this many robots per list, then "+N more".
constexpr std::size_t kRobotsNamed = 6;

std::string fixed1(double v) {
  std::ostringstream o;
  o.precision(1);
  o << std::fixed << v;
  return o.str();
}

std::string robot_list(const std::vector<const ViconRobotState*>& robots, bool with_reasons) {
  std::string out;
  for (std::size_t i = 0; i < robots.size() && i < kRobotsNamed; ++i) {
    const auto& r = *robots[i];
    out += (i ? ", " : "") + std::to_string(r.robot_id) + " (" + r.object_name;
    if (with_reasons) out += ": " + dev::describe_reasons(r.reasons);
    out += ")";
  }
  if (robots.size() > kRobotsNamed)
    out += " +" + std::to_string(robots.size() - kRobotsNamed) + " more";
  return out;
}

}  // namespace

swarm::msg::PoseQuality quality_of(const dev::TrackedPose& pose) {
  const bool old = pose.stale || (pose.flags & (dev::kRepeated | dev::kFrameGap)) != 0;
  return old ? swarm::msg::POSE_STALE : swarm::msg::POSE_OK;
}

swarm::msg::RobotPose to_pose_message(const dev::TrackedPose& pose) {
  swarm::msg::RobotPose m;
  m.header().stamp_ns(pose.receive_stamp_ns);
  m.robot_id(static_cast<std::uint32_t>(pose.robot_id));
  m.source_stamp_ns(pose.source_stamp_ns);
  m.frame_number(pose.frame_number);
  m.x_mm(pose.x_mm);
  m.y_mm(pose.y_mm);
  double heading = std::remainder(pose.heading_rad, 2 * M_PI);
  if (heading <= -M_PI) heading = M_PI;  // the IDL's range is (-pi, pi]
  m.heading_rad(heading);
  m.quality(quality_of(pose));
  m.source("vicon");
  return m;
}

SourceStatus assess_vicon(const dev::ViconStats& stats, const std::vector<ViconRobotState>& robots,
                          const dev::ViconConfig& config) {
  std::vector<std::string> problems;
  if (stats.datagrams == 0) {
    problems.push_back("no Vicon datagrams received yet");
  } else {
    if (!stats.rate_in_band) {
      problems.push_back("datagram rate " + fixed1(stats.rate_hz) + " Hz outside [" +
                         fixed1(config.min_rate_hz) + ", " + fixed1(config.max_rate_hz) + "] Hz");
    }
    std::vector<const ViconRobotState*> unseen, lost, stale;
    for (const auto& r : robots) {
      if (!r.seen) {
        unseen.push_back(&r);
      } else if (r.lost) {
        lost.push_back(&r);
      } else if (r.stale) {
        stale.push_back(&r);
      }
    }
    if (!lost.empty()) problems.push_back("lost: " + robot_list(lost, true));
    if (!stale.empty()) problems.push_back("stale: " + robot_list(stale, true));
    if (!unseen.empty()) problems.push_back("not seen yet: " + robot_list(unseen, false));
  }
  if (problems.empty()) {
    // No rate in it: the message is re-published whenever it changes (health.rate_hz has it).
    return {swarm::service::HealthLevel::kOk,
            "tracking " + std::to_string(robots.size()) + " robot(s)"};
  }
  std::string message;
  for (const auto& p : problems) message += (message.empty() ? "" : "; ") + p;
  return {swarm::service::HealthLevel::kWarn, message};
}

ViconPoseSource::ViconPoseSource(const dev::ViconConfig& config, dev::LogFn log, dev::ClockFn clock)
    : config_(config), log_(std::move(log)), clock_(std::move(clock)) {
  try {
    receiver_ = std::make_unique<dev::ViconReceiver>(io_, config_, log_, clock_);
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error("cannot bind Vicon UDP " + config_.bind_address + ":" +
                             std::to_string(config_.port) + ": " + e.code().message());
  }
  for (const auto& r : config_.robots) robots_.push_back({r.robot_id, r.object_name});
  receiver_->start([this](const dev::TrackedPose& p) { on_pose(p); },
                   [this](const dev::StalenessChange& c) { on_stale(c); });
}

ViconPoseSource::~ViconPoseSource() { receiver_->stop(); }

ViconRobotState* ViconPoseSource::robot(int id) {
  for (auto& r : robots_) {
    if (r.robot_id == id) return &r;
  }
  return nullptr;
}

void ViconPoseSource::on_pose(const dev::TrackedPose& pose) {
  ViconRobotState* r = robot(pose.robot_id);
  if (!r) return;  // the tracker only reports configured robots
  auto msg = to_pose_message(pose);
  r->seen = true;
  if (!pose.stale) {  // fresh values (a frame-gap pose too: it is a new measurement)
    r->lost = false;
    r->last_fresh_ns = pose.receive_stamp_ns;
  } else if (r->lost) {
    msg.quality(swarm::msg::POSE_LOST);  // Tracker repeating the last value of an object it lost
  }
  last_[pose.robot_id] = msg;
  pending_.push_back(std::move(msg));
}

void ViconPoseSource::on_stale(const dev::StalenessChange& change) {
  ViconRobotState* r = robot(change.robot_id);
  if (!r) return;
  r->stale = change.stale;
  r->reasons = change.reasons;
  if (change.stale && (change.reasons & (dev::kMissing | dev::kTooOld)) && r->seen && !r->lost) {
    r->lost = true;
    queue_lost(change.robot_id, change.stamp_ns);
  }
}

void ViconPoseSource::queue_lost(int robot_id, std::int64_t now_ns) {
  const auto it = last_.find(robot_id);
  if (it == last_.end()) return;
  auto msg = it->second;  // last known position, frame and measurement time
  msg.header().stamp_ns(now_ns);
  msg.quality(swarm::msg::POSE_LOST);
  pending_.push_back(std::move(msg));
}

void ViconPoseSource::update_lost(std::int64_t now_ns) {
  // The tracker reports only the first reason a robot became stale; a robot already stale for
  // repeated values that then disappears must still be called lost.
  const auto max_age = static_cast<std::int64_t>(config_.max_age_s * 1e9);
  for (auto& r : robots_) {
    if (r.seen && !r.lost && r.stale && now_ns - r.last_fresh_ns > max_age) {
      r.lost = true;
      r.reasons |= dev::kTooOld;
      queue_lost(r.robot_id, now_ns);
    }
  }
  if (now_ns - last_lost_repeat_ns_ >= kLostRepeatNs) {
    last_lost_repeat_ns_ = now_ns;
    for (const auto& r : robots_) {
      if (r.lost) queue_lost(r.robot_id, now_ns);
    }
  }
}

void ViconPoseSource::wait_for_input(std::chrono::nanoseconds max_wait) {
  if (max_wait <= std::chrono::nanoseconds::zero()) return;
  if (io_.stopped()) io_.restart();
  io_.run_one_for(max_wait);
}

std::vector<swarm::msg::RobotPose> ViconPoseSource::poll(std::int64_t now_ns) {
  (void)now_ns;  // the receiver's clock stamps everything, so tests can inject one
  if (io_.stopped()) io_.restart();
  io_.poll();
  update_lost(clock_());
  std::vector<swarm::msg::RobotPose> out;
  out.swap(pending_);
  return out;
}

SourceStatus ViconPoseSource::status(std::int64_t now_ns) {
  (void)now_ns;
  log_rejected(clock_());
  return assess_vicon(stats(), robots_, config_);
}

void ViconPoseSource::log_rejected(std::int64_t now_ns) {
  const std::uint64_t total = rejected();
  if (total == rejected_logged_ || now_ns - last_reject_log_ns_ < kSecondNs) return;
  std::string reasons;
  for (const auto& [error, count] : stats().rejected_by_reason) {
    reasons += (reasons.empty() ? "" : ", ") +
               std::string(swarm::codecs::decode_error_name(error)) + ": " + std::to_string(count);
  }
  if (stats().non_finite > 0) {
    reasons += (reasons.empty() ? "" : ", ") + std::string("non-finite objects: ") +
               std::to_string(stats().non_finite);
  }
  dev::log_to(log_, dev::LogLevel::kWarn,
              "vicon: " + std::to_string(total - rejected_logged_) +
                  " malformed input(s) dropped since the last report (since start: " + reasons +
                  ")");
  rejected_logged_ = total;
  last_reject_log_ns_ = now_ns;
}

std::string ViconPoseSource::describe() const {
  return std::to_string(robots_.size()) + " robot(s) from Vicon UDP " + config_.bind_address + ":" +
         std::to_string(local_port());
}

std::uint64_t ViconPoseSource::rejected() const { return stats().rejected + stats().non_finite; }

std::uint64_t ViconPoseSource::received() const { return stats().datagrams; }

}  // namespace swarm::localization
