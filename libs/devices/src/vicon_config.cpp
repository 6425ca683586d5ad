#include <string>

#include "swarm/core/config.hpp"
#include "swarm/devices/vicon_tracker.hpp"

namespace swarm::devices {

ViconConfig parse_vicon_config(const ConfigNode& node) {
  node.reject_unknown_keys({"bind_address", "port", "frame_rate_hz", "tracker_latency_s",
                            "rate_band_hz", "rate_window_s", "robots", "stale", "check_period_s"});
  ViconConfig c;
  c.bind_address = node.string("bind_address", c.bind_address);
  c.port = static_cast<std::uint16_t>(node.integer("port", c.port, 0, 65535));
  c.frame_rate_hz = node.number("frame_rate_hz", c.frame_rate_hz, 1.0, 2000.0);
  c.tracker_latency_s = node.number("tracker_latency_s", c.tracker_latency_s, 0.0, 1.0);
  c.rate_window_s = node.number("rate_window_s", c.rate_window_s, 0.1, 60.0);
  c.check_period_s = node.number("check_period_s", c.check_period_s, 0.001, 10.0);
  if (node.has("rate_band_hz")) {
    const auto band = node.numbers("rate_band_hz", 0.0, 10000.0);
    if (band.size() != 2 || !(band[0] < band[1])) {
      node.fail("rate_band_hz", "must be [min_hz, max_hz] with min < max");
    }
    c.min_rate_hz = band[0];
    c.max_rate_hz = band[1];
  }
  if (node.has("stale")) {
    const ConfigNode s = node.child("stale");
    s.reject_unknown_keys({"max_frame_gap", "repeat_frames", "missing_frames", "max_age_s"});
    c.max_frame_gap =
        static_cast<std::uint32_t>(s.integer("max_frame_gap", c.max_frame_gap, 1, 100000));
    c.repeat_frames =
        static_cast<std::uint32_t>(s.integer("repeat_frames", c.repeat_frames, 2, 100000));
    c.missing_frames =
        static_cast<std::uint32_t>(s.integer("missing_frames", c.missing_frames, 1, 100000));
    c.max_age_s = s.number("max_age_s", c.max_age_s, 0.001, 60.0);
  }
  for (const ConfigNode& r : node.elements("robots")) {
    r.reject_unknown_keys({"id", "object"});
    ViconRobot robot;
    robot.robot_id = static_cast<int>(r.integer("id", std::nullopt, 0, 1000000));
    robot.object_name = r.string("object", std::nullopt);
    if (robot.object_name.empty() || robot.object_name.size() > 24) {
      r.fail("object", "must be 1 to 24 characters (a Vicon object name)");
    }
    c.robots.push_back(robot);
  }
  validate(c, node.source() + (node.path().empty() ? "" : ": " + node.path()));
  return c;
}

}  // namespace swarm::devices
