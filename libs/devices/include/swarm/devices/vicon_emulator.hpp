#pragma once
// A stand-in for Vicon Tracker: give it poses, it sends UDP object-stream datagrams (the format of
// codecs/vicon_datagram.hpp) to host:port. Used by tests, by swarm-vicon-replay and by labs
// without the Tracker. Also: recorded frames (CSV/JSONL) and synthetic robots on circles.
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "swarm/codecs/vicon_datagram.hpp"
#include "swarm/devices/log.hpp"

namespace swarm::devices {

struct ViconFrame {
  std::uint32_t frame_number = 0;
  std::vector<codecs::ViconObject> objects;
};

/// A ground robot's pose, the usual input of the emulator.
struct NamedPose {
  std::string name;
  double x_mm = 0, y_mm = 0, heading_rad = 0;
};

struct ViconEmulatorOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 51001;
  /// Gaussian noise (mm, and mm/1000 rad on heading) added to every value. Real Tracker data is
  /// never exactly repeated; a receiver flags exact repeats as stale, so static emulated robots
  /// need a little noise. 0 = exact values.
  double noise_mm = 0.0;
  std::uint64_t seed = 1;
};

class ViconEmulator {
 public:
  /// Throws InputError if host is not an IP address.
  ViconEmulator(boost::asio::io_context& io, ViconEmulatorOptions options);

  /// Sends one datagram; false (and nothing sent) if it cannot be encoded or sent.
  bool send(const ViconFrame& frame);
  /// Sends poses as the next frame (frame numbers count up from 1, or from set_next_frame()).
  bool send_poses(const std::vector<NamedPose>& poses);
  void set_next_frame(std::uint32_t frame) { next_frame_ = frame; }
  std::uint32_t next_frame() const { return next_frame_; }
  std::uint64_t sent() const { return sent_; }
  std::uint64_t failed() const { return failed_; }

 private:
  double noise();
  boost::asio::ip::udp::socket socket_;
  boost::asio::ip::udp::endpoint target_;
  ViconEmulatorOptions options_;
  std::mt19937_64 rng_;
  std::uint32_t next_frame_ = 1;
  std::uint64_t sent_ = 0;
  std::uint64_t failed_ = 0;
};

/// Reads recorded frames. CSV (".csv"): header `frame,object,x_mm,y_mm,z_mm,rx_rad,ry_rad,rz_rad`,
/// one row per object, rows of a frame consecutive. JSONL (".jsonl"): one frame per line,
/// {"frame": 12, "objects": [{"name": "robot1", "t": [x, y, z], "r": [rx, ry, rz]}]}.
/// Frame numbers must increase. Throws InputError naming file:line and field.
std::vector<ViconFrame> load_vicon_recording(const std::filesystem::path& file);

/// `count` robots named robot1..robotN on one circle, evenly spaced, all moving counter-clockwise
/// with the same period, heading along the tangent.
struct SyntheticCircles {
  int count = 3;
  double center_x_mm = 2500, center_y_mm = 2500, radius_mm = 1000;
  double period_s = 20.0;
  std::string name_prefix = "robot";
};
ViconFrame synthetic_frame(const SyntheticCircles& circles, std::uint32_t frame_number,
                           double frame_rate_hz);

struct ReplayOptions {
  ViconEmulatorOptions emulator;
  double rate_hz = 100.0;
  std::vector<ViconFrame> recording;  // empty: synthetic
  SyntheticCircles synthetic;
  std::uint64_t max_frames = 0;   // 0: no limit
  double max_seconds = 0.0;       // 0: no limit
  bool loop = false;              // replay the recording again and again
  std::uint32_t first_frame = 1;  // synthetic frames start here
};

struct ReplayStats {
  std::uint64_t sent = 0;
  std::uint64_t failed = 0;
  double seconds = 0.0;
};

/// Sends frames at rate_hz (a recording keeps its frame-number gaps as pauses) until the recording
/// ends (unless loop), max_frames, max_seconds or `stop` becomes true. Throws InputError for bad
/// options; never throws once sending.
ReplayStats run_replay(const ReplayOptions& options, const std::atomic<bool>& stop, LogFn log = {});

}  // namespace swarm::devices
