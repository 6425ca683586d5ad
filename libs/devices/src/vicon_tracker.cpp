#include "swarm/devices/vicon_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "swarm/core/error.hpp"

namespace swarm::devices {
namespace {

// A frame number this far behind the last one is a Tracker restart, not a late datagram.
constexpr std::uint32_t kRestartFrames = 1000;
// How fast the source-stamp offset follows later arrivals (clock drift): 1/1000 per datagram.
constexpr long long kOffsetRelaxDivisor = 1000;
constexpr std::size_t kMaxUnknownNamesLogged = 64;

std::string fmt_hz(double v) {
  std::ostringstream o;
  o.precision(1);
  o << std::fixed << v;
  return o.str();
}

bool same_values(const codecs::ViconObject& a, const codecs::ViconObject& b) {
  return a.translation_mm == b.translation_mm && a.rotation_rad == b.rotation_rad;
}

}  // namespace

std::string describe_reasons(std::uint8_t reasons) {
  if (reasons == kFresh) return "fresh";
  std::string out;
  auto add = [&](std::uint8_t bit, const char* name) {
    if (!(reasons & bit)) return;
    if (!out.empty()) out += "+";
    out += name;
  };
  add(kFrameGap, "frame gap");
  add(kRepeated, "repeated values");
  add(kMissing, "missing");
  add(kTooOld, "too old");
  return out;
}

void validate(const ViconConfig& c, const std::string& where) {
  std::set<int> ids;
  std::set<std::string> names;
  for (std::size_t i = 0; i < c.robots.size(); ++i) {
    const auto& r = c.robots[i];
    const std::string field = "robots[" + std::to_string(i) + "]";
    if (r.object_name.empty() || r.object_name.size() > codecs::kViconNameBytes) {
      throw_input_error(where, field + ".object", "must be 1 to 24 characters", r.object_name);
    }
    if (!ids.insert(r.robot_id).second) {
      throw_input_error(where, field + ".id", "duplicate robot id", std::to_string(r.robot_id));
    }
    if (!names.insert(r.object_name).second) {
      throw_input_error(where, field + ".object", "duplicate object name", r.object_name);
    }
  }
  auto positive = [&](double v, const char* field) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw_input_error(where, field, "must be > 0", std::to_string(v));
  };
  positive(c.frame_rate_hz, "frame_rate_hz");
  positive(c.rate_window_s, "rate_window_s");
  positive(c.max_age_s, "stale.max_age_s");
  positive(c.check_period_s, "check_period_s");
  if (!(c.min_rate_hz >= 0.0) || !(c.max_rate_hz > c.min_rate_hz)) {
    throw_input_error(
        where, "rate_band_hz", "must be [min, max] with 0 <= min < max",
        "[" + std::to_string(c.min_rate_hz) + ", " + std::to_string(c.max_rate_hz) + "]");
  }
  if (c.tracker_latency_s < 0.0) {
    throw_input_error(where, "tracker_latency_s", "must be >= 0",
                      std::to_string(c.tracker_latency_s));
  }
  if (c.repeat_frames < 2)
    throw_input_error(where, "stale.repeat_frames", "must be >= 2",
                      std::to_string(c.repeat_frames));
  if (c.missing_frames < 1) throw_input_error(where, "stale.missing_frames", "must be >= 1", "0");
  if (c.max_frame_gap < 1) throw_input_error(where, "stale.max_frame_gap", "must be >= 1", "0");
}

ViconTracker::ViconTracker(ViconConfig config, LogFn log)
    : config_(std::move(config)), log_(std::move(log)) {
  validate(config_);
  period_ns_ = 1e9 / config_.frame_rate_hz;
  for (const auto& r : config_.robots) {
    by_name_[r.object_name] = tracks_.size();
    Track t;
    t.robot = r;
    tracks_.push_back(t);
  }
}

bool ViconTracker::is_stale(int robot_id) const {
  for (const auto& t : tracks_) {
    if (t.robot.robot_id == robot_id) return t.stale;
  }
  return true;
}

void ViconTracker::set_stale(Track& t, bool stale, std::uint8_t reasons, std::uint32_t frame,
                             long long now, std::vector<StalenessChange>& out) {
  if (t.stale == stale) {
    if (stale) t.reasons |= reasons;
    return;
  }
  t.stale = stale;
  t.reasons = stale ? reasons : static_cast<std::uint8_t>(kFresh);
  out.push_back({t.robot.robot_id, stale, t.reasons, frame, now});
  log_to(log_, stale ? LogLevel::kWarn : LogLevel::kInfo,
         "vicon: robot " + std::to_string(t.robot.robot_id) + " (" + t.robot.object_name + ") " +
             (stale ? "stale: " + describe_reasons(reasons) : std::string("fresh again")) +
             " at frame " + std::to_string(frame));
}

long long ViconTracker::source_stamp(std::uint32_t frame, long long receive_ns) {
  // Integer ns throughout: epoch stamps (~1.7e18) have a 256 ns resolution in a double.
  const long long frame_ns = std::llround(static_cast<double>(frame) * period_ns_);
  const long long candidate = receive_ns - frame_ns;
  if (!have_offset_ || candidate < offset_ns_) {
    offset_ns_ = candidate;
    have_offset_ = true;
  } else {
    offset_ns_ += (candidate - offset_ns_) / kOffsetRelaxDivisor;
  }
  return frame_ns + offset_ns_ - std::llround(config_.tracker_latency_s * 1e9);
}

void ViconTracker::update_rate(long long now_ns) {
  const long long window = static_cast<long long>(config_.rate_window_s * 1e9);
  while (!arrivals_.empty() && arrivals_.front() <= now_ns - window) arrivals_.pop_front();
  stats_.rate_hz = static_cast<double>(arrivals_.size()) / config_.rate_window_s;
  // Judge the rate only once a whole window has been observed since the first datagram.
  if (first_receive_ns_ == 0 || now_ns - first_receive_ns_ < window) return;
  const bool in_band =
      stats_.rate_hz >= config_.min_rate_hz && stats_.rate_hz <= config_.max_rate_hz;
  if (in_band == stats_.rate_in_band) return;
  stats_.rate_in_band = in_band;
  if (!in_band) {
    ++stats_.rate_warnings;
    log_to(log_, LogLevel::kWarn,
           "vicon: datagram rate " + fmt_hz(stats_.rate_hz) + " Hz outside [" +
               fmt_hz(config_.min_rate_hz) + ", " + fmt_hz(config_.max_rate_hz) + "] Hz");
  } else {
    log_to(log_, LogLevel::kInfo,
           "vicon: datagram rate back in band: " + fmt_hz(stats_.rate_hz) + " Hz");
  }
}

bool ViconTracker::accept_frame(std::uint32_t frame, long long receive_ns) {
  if (have_frame_ && frame <= last_frame_) {
    if (last_frame_ - frame < kRestartFrames) {
      ++stats_.out_of_order;
      return false;
    }
    ++stats_.restarts;
    have_offset_ = false;
    for (auto& t : tracks_) t.last_frame = frame;
    log_to(log_, LogLevel::kWarn,
           "vicon: frame number went back from " + std::to_string(last_frame_) + " to " +
               std::to_string(frame) + ": Tracker restarted");
  } else if (have_frame_) {
    stats_.frames_lost += frame - last_frame_ - 1;
  } else {
    for (auto& t : tracks_) t.last_frame = frame;  // "missing" counts from the first frame seen
  }
  if (have_frame_) {
    stats_.max_interarrival_ns =
        std::max(stats_.max_interarrival_ns, receive_ns - last_receive_ns_);
  } else {
    first_receive_ns_ = receive_ns;
  }
  have_frame_ = true;
  last_frame_ = frame;
  last_receive_ns_ = receive_ns;
  return true;
}

void ViconTracker::note_latency(long long source_ns, long long receive_ns) {
  const long long latency = receive_ns - source_ns;
  stats_.latency_last_ns = latency;
  stats_.latency_min_ns = latency_count_ == 0 ? latency : std::min(stats_.latency_min_ns, latency);
  stats_.latency_max_ns = latency_count_ == 0 ? latency : std::max(stats_.latency_max_ns, latency);
  latency_sum_ns_ += static_cast<double>(latency);
  ++latency_count_;
  stats_.latency_mean_ns = latency_sum_ns_ / static_cast<double>(latency_count_);
}

void ViconTracker::track_object(const codecs::ViconObject& obj, std::uint32_t frame,
                                long long source_ns, long long receive_ns,
                                std::vector<bool>& present, Output& out) {
  const auto it = by_name_.find(obj.name);
  if (it == by_name_.end()) {
    ++stats_.unknown_objects;
    if (unknown_names_.size() < kMaxUnknownNamesLogged && unknown_names_.insert(obj.name).second) {
      log_to(log_, LogLevel::kInfo, "vicon: object '" + obj.name + "' maps to no robot; ignored");
    }
    return;
  }
  Track& t = tracks_[it->second];
  if (present[it->second]) return;  // the same name twice in one frame: keep the first
  present[it->second] = true;
  TrackedPose p;
  p.robot_id = t.robot.robot_id;
  p.object_name = obj.name;
  p.frame_number = frame;
  p.x_mm = obj.translation_mm[0];
  p.y_mm = obj.translation_mm[1];
  p.z_mm = obj.translation_mm[2];
  p.rot_x_rad = obj.rotation_rad[0];
  p.rot_y_rad = obj.rotation_rad[1];
  p.rot_z_rad = obj.rotation_rad[2];
  p.heading_rad = obj.rotation_rad[2];
  p.source_stamp_ns = source_ns;
  p.receive_stamp_ns = receive_ns;
  if (t.seen && frame - t.last_frame > config_.max_frame_gap) p.flags |= kFrameGap;
  t.repeats = (t.seen && same_values(obj, t.last)) ? t.repeats + 1 : 1;
  t.seen = true;
  t.last = obj;
  t.last_frame = frame;
  if (t.repeats >= config_.repeat_frames) {
    p.flags |= kRepeated;
    p.stale = true;
    set_stale(t, true, kRepeated, frame, receive_ns, out.changes);
  } else if (t.repeats == 1) {
    t.last_fresh_ns = receive_ns;
    set_stale(t, false, kFresh, frame, receive_ns, out.changes);
  }
  // (a value repeated fewer than repeat_frames times is passed on but does not refresh age)
  ++stats_.poses;
  out.poses.push_back(std::move(p));
}

ViconTracker::Output ViconTracker::on_datagram(const std::uint8_t* data, std::size_t size,
                                               long long receive_ns) {
  Output out;
  const auto decoded = codecs::decode_vicon_datagram(data, size);
  if (!decoded.ok()) {
    ++stats_.rejected;
    ++stats_.rejected_by_reason[decoded.error];
    return out;
  }
  const auto& dg = decoded.value;
  const std::uint32_t frame = dg.frame_number;
  if (!accept_frame(frame, receive_ns)) return out;
  ++stats_.datagrams;
  stats_.non_finite += dg.non_finite_objects;
  arrivals_.push_back(receive_ns);
  const long long source_ns = source_stamp(frame, receive_ns);
  note_latency(source_ns, receive_ns);
  std::vector<bool> present(tracks_.size(), false);
  for (const auto& obj : dg.objects) track_object(obj, frame, source_ns, receive_ns, present, out);
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    Track& t = tracks_[i];
    if (!present[i] && frame - t.last_frame >= config_.missing_frames) {
      set_stale(t, true, kMissing, frame, receive_ns, out.changes);
    }
  }
  update_rate(receive_ns);
  return out;
}

std::vector<StalenessChange> ViconTracker::check(long long now_ns) {
  std::vector<StalenessChange> changes;
  const long long max_age = static_cast<long long>(config_.max_age_s * 1e9);
  for (auto& t : tracks_) {
    if (t.seen && now_ns - t.last_fresh_ns > max_age) {
      set_stale(t, true, kTooOld, last_frame_, now_ns, changes);
    }
  }
  update_rate(now_ns);
  return changes;
}

}  // namespace swarm::devices
