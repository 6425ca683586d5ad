#include "swarm/devices/vicon_emulator.hpp"

#include <boost/asio/ip/address.hpp>
#include <chrono>
#include <cmath>
#include <thread>

#include "swarm/core/error.hpp"
#include "swarm/core/random.hpp"

namespace swarm::devices {
namespace asio = boost::asio;
using asio::ip::udp;

ViconEmulator::ViconEmulator(asio::io_context& io, ViconEmulatorOptions options)
    : socket_(io), options_(std::move(options)), rng_(options_.seed) {
  boost::system::error_code ec;
  const auto address = asio::ip::make_address(options_.host, ec);
  if (ec) throw_input_error("vicon emulator", "host", "is not an IP address", options_.host);
  target_ = udp::endpoint(address, options_.port);
  socket_.open(target_.protocol());
}

double ViconEmulator::noise() {
  if (options_.noise_mm <= 0.0) return 0.0;
  // The project's own normal mapping, so a seed gives the same noise with every standard library.
  return options_.noise_mm * swarm::core::standard_normal(rng_);
}

bool ViconEmulator::send(const ViconFrame& frame) {
  const auto enc = codecs::encode_vicon_datagram(frame.frame_number, frame.objects);
  if (!enc.ok()) {
    ++failed_;
    return false;
  }
  boost::system::error_code ec;
  socket_.send_to(asio::buffer(enc.value), target_, 0, ec);
  if (ec) {
    ++failed_;
    return false;
  }
  ++sent_;
  return true;
}

bool ViconEmulator::send_poses(const std::vector<NamedPose>& poses) {
  ViconFrame frame;
  frame.frame_number = next_frame_++;
  for (const auto& p : poses) {
    codecs::ViconObject o;
    o.name = p.name;
    o.translation_mm = {p.x_mm + noise(), p.y_mm + noise(), 0.0};
    o.rotation_rad = {0.0, 0.0, p.heading_rad + noise() * 1e-3};
    frame.objects.push_back(std::move(o));
  }
  return send(frame);
}

ViconFrame synthetic_frame(const SyntheticCircles& c, std::uint32_t frame_number,
                           double frame_rate_hz) {
  constexpr double kTwoPi = 6.283185307179586;
  ViconFrame f;
  f.frame_number = frame_number;
  const double t = static_cast<double>(frame_number) / frame_rate_hz;
  for (int i = 0; i < c.count; ++i) {
    const double phase = kTwoPi * (t / c.period_s + static_cast<double>(i) / c.count);
    codecs::ViconObject o;
    o.name = c.name_prefix + std::to_string(i + 1);
    o.translation_mm = {c.center_x_mm + c.radius_mm * std::cos(phase),
                        c.center_y_mm + c.radius_mm * std::sin(phase), 0.0};
    o.rotation_rad = {0.0, 0.0, std::remainder(phase + kTwoPi / 4, kTwoPi)};
    f.objects.push_back(std::move(o));
  }
  return f;
}

ReplayStats run_replay(const ReplayOptions& opt, const std::atomic<bool>& stop, LogFn log) {
  if (!(opt.rate_hz > 0.0 && opt.rate_hz <= 10000.0)) {
    throw_input_error("replay", "rate_hz", "must be in (0, 10000]", std::to_string(opt.rate_hz));
  }
  if (opt.recording.empty() && (opt.synthetic.count < 1 || opt.synthetic.count > 255)) {
    throw_input_error("replay", "synthetic", "robot count must be in [1, 255]",
                      std::to_string(opt.synthetic.count));
  }
  if (opt.recording.empty() && !(opt.synthetic.period_s > 0.0)) {
    throw_input_error("replay", "period_s", "must be > 0", std::to_string(opt.synthetic.period_s));
  }
  asio::io_context io;
  ViconEmulator emulator(io, opt.emulator);
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration<double>(1.0 / opt.rate_hz);
  const auto start = clock::now();
  auto due = start;
  ReplayStats stats;
  std::uint64_t index = 0;
  std::uint32_t frame_offset = 0;  // added to recorded frame numbers on each loop pass
  std::uint32_t previous_frame = 0;
  bool first = true;
  while (!stop.load()) {
    if (opt.max_frames != 0 && stats.sent + stats.failed >= opt.max_frames) break;
    if (opt.max_seconds > 0.0 &&
        std::chrono::duration<double>(clock::now() - start).count() >= opt.max_seconds) {
      break;
    }
    ViconFrame frame;
    if (opt.recording.empty()) {
      frame = synthetic_frame(opt.synthetic, opt.first_frame + static_cast<std::uint32_t>(index),
                              opt.rate_hz);
    } else {
      const std::size_t i = index % opt.recording.size();
      if (i == 0 && index != 0) {
        if (!opt.loop) break;
        frame_offset = previous_frame + 1 - opt.recording.front().frame_number;
      }
      frame = opt.recording[i];
      frame.frame_number += frame_offset;
    }
    // Keep the recording's frame-number gaps as pauses (one period per frame number).
    const std::uint32_t step =
        first ? 1 : std::max<std::uint32_t>(1, frame.frame_number - previous_frame);
    if (!first) {
      due += std::chrono::duration_cast<clock::duration>(period * step);
    }
    first = false;
    std::this_thread::sleep_until(due);
    if (emulator.send(frame)) {
      ++stats.sent;
    } else {
      ++stats.failed;
      if (stats.failed == 1)
        log_to(log, LogLevel::kWarn, "vicon-replay: a datagram could not be sent");
    }
    previous_frame = frame.frame_number;
    ++index;
  }
  stats.seconds = std::chrono::duration<double>(clock::now() - start).count();
  return stats;
}

}  // namespace swarm::devices
