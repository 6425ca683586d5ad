#include "swarm/devices/vicon_tracker.hpp"

#include <gtest/gtest.h>

#include "swarm/core/config.hpp"
#include "swarm/core/error.hpp"

namespace swarm::devices {
namespace {

constexpr long long kMs = 1'000'000;
constexpr long long kT0 = 1'700'000'000'000'000'000LL;  // an epoch time in ns

ViconConfig two_robots() {
  ViconConfig c;
  c.robots = {{1, "robot1"}, {2, "robot2"}};
  c.repeat_frames = 3;
  c.missing_frames = 5;
  c.max_frame_gap = 2;
  c.max_age_s = 0.1;
  return c;
}

codecs::ViconObject obj(const std::string& name, double x, double y = 0.0, double heading = 0.0) {
  codecs::ViconObject o;
  o.name = name;
  o.translation_mm = {x, y, 0.0};
  o.rotation_rad = {0.0, 0.0, heading};
  return o;
}

ViconTracker::Output feed(ViconTracker& t, std::uint32_t frame,
                          std::vector<codecs::ViconObject> objs, long long at_ns) {
  const auto bytes = codecs::encode_vicon_datagram(frame, objs).value;
  return t.on_datagram(bytes.data(), bytes.size(), at_ns);
}

TEST(ViconTracker, MapsNamesToRobotIdsWithStamps) {
  ViconTracker t(two_robots());
  EXPECT_TRUE(t.is_stale(1));  // never seen
  const auto out =
      feed(t, 100, {obj("robot2", 10, 20, 0.5), obj("other", 1), obj("robot1", 30)}, kT0);
  ASSERT_EQ(out.poses.size(), 2u);
  EXPECT_EQ(out.poses[0].robot_id, 2);
  EXPECT_EQ(out.poses[0].x_mm, 10.0);
  EXPECT_EQ(out.poses[0].y_mm, 20.0);
  EXPECT_EQ(out.poses[0].heading_rad, 0.5);
  EXPECT_EQ(out.poses[0].frame_number, 100u);
  EXPECT_EQ(out.poses[0].receive_stamp_ns, kT0);
  EXPECT_EQ(out.poses[0].source_stamp_ns, kT0);  // first frame: zero jitter, zero latency set
  EXPECT_EQ(out.poses[1].robot_id, 1);
  EXPECT_EQ(t.stats().unknown_objects, 1u);
  ASSERT_EQ(out.changes.size(), 2u);
  EXPECT_FALSE(out.changes[0].stale);
  EXPECT_FALSE(t.is_stale(1));
  EXPECT_FALSE(t.is_stale(2));
}

TEST(ViconTracker, SourceStampFollowsFrameNumbersAndLatencyIsJitterPlusConfigured) {
  auto c = two_robots();
  c.tracker_latency_s = 0.004;
  ViconTracker t(c);
  feed(t, 1000, {obj("robot1", 1)}, kT0);
  // Frame 1001 arrives 3 ms late relative to the 10 ms period.
  const auto out = feed(t, 1001, {obj("robot1", 2)}, kT0 + 13 * kMs);
  ASSERT_EQ(out.poses.size(), 1u);
  // The offset relaxes by 1/1000 of the 3 ms toward the late arrival: 3 us.
  EXPECT_EQ(out.poses[0].source_stamp_ns, kT0 + 10 * kMs + 3000 - 4 * kMs);
  EXPECT_EQ(t.stats().latency_min_ns, 4 * kMs);
  EXPECT_EQ(t.stats().latency_max_ns, 7 * kMs - 3000);
  // An earlier-than-ever arrival lowers the offset: stamps never lie in the future.
  const auto early = feed(t, 1002, {obj("robot1", 3)}, kT0 + 19 * kMs);
  EXPECT_EQ(early.poses[0].source_stamp_ns, kT0 + 19 * kMs - 4 * kMs);
}

TEST(ViconTracker, ExactRepeatsMakeARobotStaleAndNewValuesFresh) {
  ViconTracker t(two_robots());
  feed(t, 1, {obj("robot1", 5), obj("robot2", 1)}, kT0);
  feed(t, 2, {obj("robot1", 5), obj("robot2", 2)}, kT0 + 10 * kMs);
  auto out = feed(t, 3, {obj("robot1", 5), obj("robot2", 3)}, kT0 + 20 * kMs);
  ASSERT_EQ(out.changes.size(), 1u);
  EXPECT_EQ(out.changes[0].robot_id, 1);
  EXPECT_TRUE(out.changes[0].stale);
  EXPECT_EQ(out.changes[0].reasons, kRepeated);
  EXPECT_TRUE(out.poses[0].stale);
  EXPECT_TRUE(out.poses[0].flags & kRepeated);
  EXPECT_FALSE(out.poses[1].stale);
  out = feed(t, 4, {obj("robot1", 5.001), obj("robot2", 4)}, kT0 + 30 * kMs);
  ASSERT_EQ(out.changes.size(), 1u);
  EXPECT_FALSE(out.changes[0].stale);
  EXPECT_FALSE(t.is_stale(1));
}

TEST(ViconTracker, MissingObjectGoesStaleAfterConfiguredFrames) {
  ViconTracker t(two_robots());
  feed(t, 10, {obj("robot1", 1), obj("robot2", 1)}, kT0);
  for (std::uint32_t f = 11; f < 15; ++f) {
    const auto out = feed(t, f, {obj("robot1", f)}, kT0 + (f - 10) * 10 * kMs);
    EXPECT_TRUE(out.changes.empty()) << f;
  }
  const auto out = feed(t, 15, {obj("robot1", 15)}, kT0 + 50 * kMs);
  ASSERT_EQ(out.changes.size(), 1u);
  EXPECT_EQ(out.changes[0].robot_id, 2);
  EXPECT_EQ(out.changes[0].reasons, kMissing);
  EXPECT_EQ(out.changes[0].frame_number, 15u);
}

TEST(ViconTracker, FrameGapIsFlaggedAndCountedAndLostDatagramsCountAsMissing) {
  ViconTracker t(two_robots());
  feed(t, 1, {obj("robot1", 1), obj("robot2", 1)}, kT0);
  const auto out = feed(t, 4, {obj("robot1", 2), obj("robot2", 2)}, kT0 + 30 * kMs);
  EXPECT_EQ(t.stats().frames_lost, 2u);
  ASSERT_EQ(out.poses.size(), 2u);
  EXPECT_TRUE(out.poses[0].flags & kFrameGap);  // 3 frames since the previous > max gap 2
  EXPECT_FALSE(out.poses[0].stale);
  const auto later = feed(t, 10, {obj("robot1", 3)}, kT0 + 90 * kMs);
  ASSERT_EQ(later.changes.size(), 1u);  // robot2: 6 frames (5 of them lost datagrams) >= 5
  EXPECT_EQ(later.changes[0].robot_id, 2);
}

TEST(ViconTracker, TooOldByInjectedClock) {
  ViconTracker t(two_robots());
  feed(t, 1, {obj("robot1", 1), obj("robot2", 1)}, kT0);
  EXPECT_TRUE(t.check(kT0 + 100 * kMs).empty());
  const auto changes = t.check(kT0 + 101 * kMs);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0].reasons, kTooOld);
  EXPECT_TRUE(t.is_stale(1));
  EXPECT_TRUE(t.check(kT0 + 200 * kMs).empty());  // reported once, on the transition
}

TEST(ViconTracker, OutOfOrderDroppedRestartAccepted) {
  ViconTracker t(two_robots());
  feed(t, 5000, {obj("robot1", 1)}, kT0);
  EXPECT_TRUE(feed(t, 4999, {obj("robot1", 2)}, kT0 + kMs).poses.empty());
  EXPECT_TRUE(feed(t, 5000, {obj("robot1", 2)}, kT0 + kMs).poses.empty());
  EXPECT_EQ(t.stats().out_of_order, 2u);
  EXPECT_EQ(feed(t, 3, {obj("robot1", 3)}, kT0 + 2 * kMs).poses.size(), 1u);
  EXPECT_EQ(t.stats().restarts, 1u);
}

TEST(ViconTracker, GarbageCountedByReason) {
  ViconTracker t(two_robots());
  const std::uint8_t junk[] = {1, 2, 3};
  EXPECT_TRUE(t.on_datagram(junk, sizeof(junk), kT0).poses.empty());
  auto b = codecs::encode_vicon_datagram(1, {obj("robot1", 1)}).value;
  b.push_back(0);
  t.on_datagram(b.data(), b.size(), kT0);
  EXPECT_EQ(t.stats().rejected, 2u);
  EXPECT_EQ(t.stats().rejected_by_reason.at(codecs::DecodeError::kTruncated), 1u);
  EXPECT_EQ(t.stats().rejected_by_reason.at(codecs::DecodeError::kTrailingBytes), 1u);
  EXPECT_EQ(t.stats().datagrams, 0u);
}

TEST(ViconTracker, WarnsWhenRateLeavesBandAndWhenItReturns) {
  auto c = two_robots();
  c.min_rate_hz = 50;
  c.max_rate_hz = 150;
  std::vector<std::string> warnings, infos;
  ViconTracker t(c, [&](LogLevel l, const std::string& m) {
    if (m.find("rate") == std::string::npos) return;
    (l == LogLevel::kWarn ? warnings : infos).push_back(m);
  });
  long long now = kT0;
  std::uint32_t frame = 1;
  for (int i = 0; i < 150; ++i, now += 10 * kMs) feed(t, frame++, {obj("robot1", i)}, now);
  EXPECT_TRUE(warnings.empty());
  EXPECT_NEAR(t.stats().rate_hz, 100.0, 1.0);
  for (int i = 0; i < 40; ++i, now += 50 * kMs)
    feed(t, frame++, {obj("robot1", -i)}, now);  // 20 Hz
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("outside [50.0, 150.0] Hz"), std::string::npos) << warnings[0];
  EXPECT_EQ(t.stats().rate_warnings, 1u);
  for (int i = 0; i < 150; ++i, now += 10 * kMs) feed(t, frame++, {obj("robot1", 1000 + i)}, now);
  EXPECT_EQ(infos.size(), 1u);
  EXPECT_TRUE(t.stats().rate_in_band);
  // Silence is a rate of 0: check() notices without any datagram.
  t.check(now + 2000 * kMs);
  EXPECT_EQ(warnings.size(), 2u);
}

TEST(ViconConfigParse, ReadsAllFieldsAndRejectsBadOnes) {
  const auto node = ConfigNode::parse(R"({
    "port": 51002, "frame_rate_hz": 200, "rate_band_hz": [100, 250],
    "robots": [ {"id": 3, "object": "bot3"}, {"id": 4, "object": "bot4"} ],
    "stale": {"max_frame_gap": 4, "repeat_frames": 6, "missing_frames": 7, "max_age_s": 0.3} })",
                                      "vicon.json");
  const ViconConfig c = parse_vicon_config(node);
  EXPECT_EQ(c.port, 51002);
  EXPECT_EQ(c.frame_rate_hz, 200.0);
  EXPECT_EQ(c.min_rate_hz, 100.0);
  EXPECT_EQ(c.max_rate_hz, 250.0);
  ASSERT_EQ(c.robots.size(), 2u);
  EXPECT_EQ(c.robots[1].object_name, "bot4");
  EXPECT_EQ(c.repeat_frames, 6u);
  EXPECT_EQ(c.max_age_s, 0.3);

  auto fails = [](const char* text, const char* expected) {
    try {
      parse_vicon_config(ConfigNode::parse(text, "v.json"));
      ADD_FAILURE() << "accepted " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  fails(R"({"robots": [{"id": 1, "object": "a"}, {"id": 1, "object": "b"}]})",
        "duplicate robot id");
  fails(R"({"robots": [], "prot": 5})", "prot");
  fails(R"({"robots": [], "rate_band_hz": [100, 50]})", "rate_band_hz");
  fails(R"({"robots": [{"id": 1, "object": "aaaaaaaaaaaaaaaaaaaaaaaaa"}]})", "24");
}

}  // namespace
}  // namespace swarm::devices
