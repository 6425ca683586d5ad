#pragma once
// The Vicon receiver's logic without a socket: datagrams and times in, robot poses, staleness
// changes and statistics out. ViconReceiver (vicon_receiver.hpp) feeds it from UDP.
//
// Staleness (per configured robot; a robot is stale until its first pose):
//  - missing:  its object was absent from the last `missing_frames` frame numbers (a lost
//              datagram counts as a frame the object missed);
//  - repeated: Tracker sent exactly the same six values for `repeat_frames` frames in a row (it
//              repeats the last value of an object it has lost);
//  - too old:  check(now) finds no fresh pose for `max_age_s`.
//  A fresh (not repeated) pose makes it fresh again. A pose that arrives more than
//  `max_frame_gap` frames after the object's previous one carries kFrameGap: it is fresh, but the
//  robot moved unobserved in between (a controller should not differentiate across it).
//
// Source stamps: the datagram carries no time, only the frame number. The source stamp is the
// frame's capture time estimated as frame * period + offset - tracker_latency, where offset is
// tracked as the lowest (receive - frame * period) seen, relaxing slowly to follow clock drift.
// The latency statistics are therefore "tracker_latency + arrival jitter above the best case".
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "swarm/codecs/vicon_datagram.hpp"
#include "swarm/devices/log.hpp"

namespace swarm {
class ConfigNode;
}

namespace swarm::devices {

struct ViconRobot {
  int robot_id = 0;
  std::string object_name;
};

struct ViconConfig {
  std::string bind_address = "0.0.0.0";
  std::uint16_t port = 51001;  // 0: any free port (tests)
  std::vector<ViconRobot> robots;
  double frame_rate_hz = 100.0;    // Tracker's frame rate: converts frame numbers to time
  double tracker_latency_s = 0.0;  // fixed capture-to-send latency, subtracted from stamps
  double min_rate_hz = 50.0;       // warn when the datagram rate leaves [min, max]
  double max_rate_hz = 150.0;
  double rate_window_s = 1.0;  // the rate is measured over this window
  std::uint32_t max_frame_gap = 5;
  std::uint32_t repeat_frames = 10;
  std::uint32_t missing_frames = 10;
  double max_age_s = 0.2;
  double check_period_s = 0.05;  // how often the receiver runs check()
};

/// Reads the "vicon" backend section, e.g.
/// { "port": 51001, "frame_rate_hz": 100, "rate_band_hz": [50, 150],
///   "robots": [ { "id": 1, "object": "robot1" } ],
///   "stale": { "max_frame_gap": 5, "repeat_frames": 10, "missing_frames": 10, "max_age_s": 0.2 } }
/// Throws InputError naming file, JSON path and value.
ViconConfig parse_vicon_config(const ConfigNode& node);
/// Checks cross-field rules (unique ids and names, min < max rate); throws InputError.
void validate(const ViconConfig& config, const std::string& where = "vicon config");

/// Bits of TrackedPose::flags and StalenessChange::reasons.
enum StaleReason : std::uint8_t {
  kFresh = 0,
  kFrameGap = 1,  // (pose flag) previous sample of this object more than max_frame_gap frames ago
  kRepeated = 2,  // values repeated exactly for repeat_frames frames
  kMissing = 4,   // object absent from missing_frames frames (or never seen)
  kTooOld = 8,    // no fresh pose for max_age_s
};

std::string describe_reasons(std::uint8_t reasons);

/// One robot as the Vicon tracker reports it in a frame (devices layer; the bus carries
/// swarm::msg::RobotPose).
struct TrackedPose {
  int robot_id = 0;
  std::string object_name;
  std::uint32_t frame_number = 0;
  double x_mm = 0, y_mm = 0, z_mm = 0;
  double rot_x_rad = 0, rot_y_rad = 0, rot_z_rad = 0;  // Euler XYZ
  double heading_rad = 0;                              // = rot_z_rad
  long long source_stamp_ns = 0;                       // estimated capture time
  long long receive_stamp_ns = 0;
  std::uint8_t flags = kFresh;  // StaleReason bits of this sample
  bool stale = false;           // true if this sample is a repeated (stale) value
};

struct StalenessChange {
  int robot_id = 0;
  bool stale = false;
  std::uint8_t reasons = kFresh;  // why it became stale (0 when it became fresh)
  std::uint32_t frame_number = 0;
  long long stamp_ns = 0;
};

struct ViconStats {
  std::uint64_t datagrams = 0;  // accepted
  std::uint64_t rejected = 0;   // failed to decode
  std::map<codecs::DecodeError, std::uint64_t> rejected_by_reason;
  std::uint64_t out_of_order = 0;  // frame number not newer than the last one: dropped
  std::uint64_t frames_lost = 0;   // frame numbers skipped between datagrams
  std::uint64_t restarts = 0;      // frame number jumped far back (Tracker restarted)
  std::uint64_t poses = 0;
  std::uint64_t unknown_objects = 0;  // object samples whose name maps to no robot
  std::uint64_t non_finite = 0;
  std::uint64_t rate_warnings = 0;
  double rate_hz = 0.0;  // over the last rate_window_s
  bool rate_in_band = true;
  long long latency_min_ns = 0, latency_max_ns = 0, latency_last_ns = 0;
  double latency_mean_ns = 0.0;
  long long max_interarrival_ns = 0;
};

class ViconTracker {
 public:
  /// Throws InputError for an invalid configuration.
  ViconTracker(ViconConfig config, LogFn log = {});

  struct Output {
    std::vector<TrackedPose> poses;
    std::vector<StalenessChange> changes;
  };

  /// One datagram received at receive_ns. Never throws; bad datagrams are counted and dropped.
  Output on_datagram(const std::uint8_t* data, std::size_t size, long long receive_ns);
  /// Time-based checks (max age, rate band); call periodically.
  std::vector<StalenessChange> check(long long now_ns);

  bool is_stale(int robot_id) const;
  const ViconStats& stats() const { return stats_; }
  const ViconConfig& config() const { return config_; }

 private:
  struct Track {
    ViconRobot robot;
    bool seen = false;
    std::uint32_t last_frame = 0;  // frame of the last sample (or first datagram if never seen)
    codecs::ViconObject last;
    std::uint32_t repeats = 0;
    long long last_fresh_ns = 0;
    bool stale = true;
    std::uint8_t reasons = kMissing;
  };

  void set_stale(Track& t, bool stale, std::uint8_t reasons, std::uint32_t frame, long long now,
                 std::vector<StalenessChange>& out);
  long long source_stamp(std::uint32_t frame, long long receive_ns);
  /// Frame order and arrival statistics; false for a frame out of order (dropped).
  bool accept_frame(std::uint32_t frame, long long receive_ns);
  void note_latency(long long source_ns, long long receive_ns);
  /// One object of the frame: its pose into `out` and its track's staleness.
  void track_object(const codecs::ViconObject& obj, std::uint32_t frame, long long source_ns,
                    long long receive_ns, std::vector<bool>& present, Output& out);
  void update_rate(long long now_ns);

  ViconConfig config_;
  LogFn log_;
  std::map<std::string, std::size_t> by_name_;
  std::vector<Track> tracks_;
  std::set<std::string> unknown_names_;
  bool have_frame_ = false;
  std::uint32_t last_frame_ = 0;
  long long last_receive_ns_ = 0;
  long long first_receive_ns_ = 0;
  bool have_offset_ = false;
  long long offset_ns_ = 0;
  double period_ns_ = 1e7;
  std::deque<long long> arrivals_;
  double latency_sum_ns_ = 0.0;
  std::uint64_t latency_count_ = 0;
  ViconStats stats_;
};

}  // namespace swarm::devices
