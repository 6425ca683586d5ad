// swarm-localization --config <vicon> and swarm-vicon-replay as real processes on 127.0.0.1, an
// in-test DDS reader of poses and health on a domain of this test's own. Every wait is bounded
// and waits for an event (a sample, a count), never a fixed sleep.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <random>

#include "support/process.hpp"
#include "swarm/codecs/vicon_datagram.hpp"
#include "swarm/dds/endpoints.hpp"

namespace {
namespace asio = boost::asio;
using namespace std::chrono_literals;
using swarm::test::bin;
using swarm::test::ChildProcess;

// A UDP port that was free a moment ago (bound to port 0, then released).
std::uint16_t free_udp_port() {
  asio::io_context io;
  asio::ip::udp::socket s(io, asio::ip::udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  return s.local_endpoint().port();
}

struct ViconProcess : ::testing::Test {
  swarm::test::TempDir dir;
  const int domain = swarm::test::test_domain();
  const std::uint16_t port = free_udp_port();
  swarm::dds::Participant participant{[this] {
    swarm::dds::ParticipantOptions o;
    o.domain_id = domain;
    o.name = "vicon-process-test";
    return o;
  }()};
  std::mutex mutex;
  std::map<std::uint32_t, std::vector<swarm::msg::RobotPose>> poses;  // by robot, in arrival order
  std::vector<swarm::msg::ServiceHealth> health;
  swarm::dds::Reader<swarm::msg::RobotPose> pose_reader{
      participant, swarm::dds::topics::kPoses,
      [this](const swarm::msg::RobotPose& p, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex);
        poses[p.robot_id()].push_back(p);
      }};
  swarm::dds::Reader<swarm::msg::ServiceHealth> health_reader{
      participant, swarm::dds::topics::kHealth,
      [this](const swarm::msg::ServiceHealth& h, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex);
        if (h.service() == "localization") health.push_back(h);
      }};
  std::unique_ptr<ChildProcess> localization, replay;

  std::string env() const { return "SWARM_DOMAIN=" + std::to_string(domain); }

  // Starts swarm-localization and waits for its first health sample: the port is bound by then
  // (the backend is built before the health reporter).
  void start_localization() {
    const auto config = dir.write("vicon.json", R"({"backend": "vicon", "rate_hz": 20, "vicon": {
        "bind_address": "127.0.0.1", "port": )" + std::to_string(port) +
                                                    R"(,
        "robots": [{"id": 1, "object": "robot1"}, {"id": 2, "object": "robot2"},
                   {"id": 3, "object": "robot3"}]}})");
    localization = std::make_unique<ChildProcess>(
        std::vector<std::string>{bin("swarm-localization"), "--config", config, "--duration", "40",
                                 "--run-id", "vicon-test"},
        std::vector<std::string>{env()}, dir.file("localization"));
    ASSERT_TRUE(wait_for([&] { return !health.empty(); }, 15s)) << localization->err();
    EXPECT_EQ(health.back().backend(), "vicon");
  }
  void start_replay(const std::string& seconds) {
    replay = std::make_unique<ChildProcess>(
        std::vector<std::string>{bin("swarm-vicon-replay"), "--synthetic", "3", "--rate", "100",
                                 "--host", "127.0.0.1", "--port", std::to_string(port), "--seconds",
                                 seconds},
        std::vector<std::string>{}, dir.file("replay"));
  }
  // Waits (bounded) until `done()` holds; `done` runs under the samples' mutex.
  bool wait_for(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
    return swarm::dds::wait_until(
        [&] {
          std::lock_guard<std::mutex> lock(mutex);
          return done();
        },
        timeout);
  }
  std::size_t count_of(std::uint32_t robot, swarm::msg::PoseQuality quality) {
    std::size_t n = 0;
    for (const auto& p : poses[robot]) n += p.quality() == quality;
    return n;
  }
  bool each_robot_has(std::size_t n, swarm::msg::PoseQuality quality) {
    for (std::uint32_t id = 1; id <= 3; ++id) {
      if (count_of(id, quality) < n) return false;
    }
    return true;
  }
  bool latest_health_is(swarm::msg::HealthLevel level, const std::string& message_part) {
    return !health.empty() && health.back().level() == level &&
           health.back().message().to_string().find(message_part) != std::string::npos;
  }
  void stop_localization() {
    localization->signal(SIGTERM);
    EXPECT_EQ(localization->wait(10s), 0) << localization->err();
  }
};

TEST_F(ViconProcess, ReplayedRobotsArriveAsViconPosesWithIncreasingFrames) {
  start_localization();
  start_replay("20");
  ASSERT_TRUE(wait_for([&] { return each_robot_has(100, swarm::msg::POSE_OK); }, 15s))
      << localization->err();
  ASSERT_TRUE(
      wait_for([&] { return latest_health_is(swarm::msg::HEALTH_OK, "tracking 3 robot(s)"); }, 5s));
  replay->signal(SIGTERM);
  EXPECT_EQ(replay->wait(10s), 0) << replay->err();
  stop_localization();

  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(poses.size(), 3u);
  for (const auto& [id, list] : poses) {
    std::uint32_t last_ok_frame = 0;
    for (const auto& p : list) {
      EXPECT_EQ(p.source(), "vicon");
      EXPECT_EQ(p.header().run_id(), "vicon-test");
      EXPECT_LE(p.source_stamp_ns(), p.header().stamp_ns()) << "capture after receipt";
      if (p.quality() != swarm::msg::POSE_OK) continue;  // a LOST pose repeats its last frame
      EXPECT_GT(p.frame_number(), last_ok_frame) << "robot " << id;
      last_ok_frame = p.frame_number();
      // swarm-vicon-replay's synthetic robots run on a 1000 mm circle around (2500, 2500).
      EXPECT_NEAR(std::hypot(p.x_mm() - 2500, p.y_mm() - 2500), 1000.0, 1e-6) << "robot " << id;
      EXPECT_LE(std::abs(p.heading_rad()), M_PI);
    }
  }
  // Health: WARN before the first datagram, OK once all three were tracked, counting datagrams
  // in and poses out.
  const auto warn = std::find_if(health.begin(), health.end(), [](const auto& h) {
    return h.level() == swarm::msg::HEALTH_WARN;
  });
  ASSERT_NE(warn, health.end());
  EXPECT_EQ(warn->message(), "no Vicon datagrams received yet");
  EXPECT_EQ(health.back().level(), swarm::msg::HEALTH_STOPPING);
  // Each robot had >= 100 OK poses, each from a datagram of its own.
  EXPECT_GE(health.back().messages_in(), 100u);
  EXPECT_GE(health.back().messages_out(), 300u);
  EXPECT_EQ(health.back().rejected(), 0u);
}

TEST_F(ViconProcess, GarbageDatagramsAreCountedAndDroppedAndTheServiceKeepsRunning) {
  start_localization();
  start_replay("30");
  ASSERT_TRUE(wait_for([&] { return each_robot_has(20, swarm::msg::POSE_OK); }, 15s))
      << localization->err();

  // Random datagrams of random lengths, keeping only those the codec rejects (a random 5-byte
  // "frame with no objects" would be a valid datagram and move the frame number).
  asio::io_context io;
  asio::ip::udp::socket raw(io, asio::ip::udp::endpoint(asio::ip::udp::v4(), 0));
  const asio::ip::udp::endpoint target(asio::ip::make_address("127.0.0.1"), port);
  std::mt19937_64 rng(42);
  int sent = 0;
  while (sent < 60) {
    std::vector<std::uint8_t> bytes(1 + rng() % 400);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    if (swarm::codecs::decode_vicon_datagram(bytes.data(), bytes.size()).ok()) continue;
    raw.send_to(asio::buffer(bytes), target);
    ++sent;
  }
  const std::uint8_t empty = 0;
  raw.send_to(asio::buffer(&empty, 0), target);  // zero bytes: kEmpty
  ++sent;

  // health.rejected is published at the reporter's 1 s cadence.
  ASSERT_TRUE(wait_for([&] { return !health.empty() && health.back().rejected() >= 61u; }, 10s))
      << (health.empty() ? 0 : health.back().rejected());
  EXPECT_EQ(health.back().rejected(), static_cast<std::uint64_t>(sent));
  std::size_t before;
  {
    std::lock_guard<std::mutex> lock(mutex);
    before = count_of(1, swarm::msg::POSE_OK);
  }
  EXPECT_TRUE(wait_for([&] { return count_of(1, swarm::msg::POSE_OK) >= before + 20; }, 5s))
      << "poses stopped after the garbage";
  EXPECT_EQ(localization->wait(0ms), ChildProcess::kTimedOut) << "the service exited";
  EXPECT_NE(localization->err().find("malformed input(s) dropped"), std::string::npos)
      << localization->err();
  replay->signal(SIGTERM);
  EXPECT_EQ(replay->wait(10s), 0);
  stop_localization();
}

TEST_F(ViconProcess, StoppingTheReplayMakesPosesLostAndHealthWarn) {
  start_localization();
  start_replay("30");
  ASSERT_TRUE(wait_for([&] { return each_robot_has(20, swarm::msg::POSE_OK); }, 15s))
      << localization->err();
  ASSERT_TRUE(
      wait_for([&] { return latest_health_is(swarm::msg::HEALTH_OK, "tracking 3 robot(s)"); }, 5s));
  replay->signal(SIGTERM);
  ASSERT_EQ(replay->wait(10s), 0);
  // stale.max_age_s is 0.2 s: every robot must go POSE_LOST, the health WARN, within seconds.
  ASSERT_TRUE(wait_for([&] { return each_robot_has(1, swarm::msg::POSE_LOST); }, 5s))
      << localization->err();
  ASSERT_TRUE(
      wait_for([&] { return latest_health_is(swarm::msg::HEALTH_WARN, "lost: 1 (robot1"); }, 5s))
      << (health.empty() ? std::string() : health.back().message().to_string());
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [id, list] : poses) {
      // Everything after the last OK pose is LOST (a hiccup of the loaded machine may have made
      // a robot lost for a moment earlier), starting with the last known position and frame.
      const auto last_ok = std::find_if(list.rbegin(), list.rend(), [](const auto& p) {
        return p.quality() == swarm::msg::POSE_OK;
      });
      ASSERT_NE(last_ok, list.rend()) << "robot " << id;
      const auto after = last_ok.base();  // the first pose after the last OK one
      ASSERT_NE(after, list.end()) << "robot " << id << ": nothing after the last OK pose";
      EXPECT_EQ(after->x_mm(), last_ok->x_mm()) << "robot " << id;
      EXPECT_EQ(after->frame_number(), last_ok->frame_number()) << "robot " << id;
      EXPECT_GT(after->header().stamp_ns(), last_ok->header().stamp_ns()) << "robot " << id;
      for (auto it = after; it != list.end(); ++it) {
        EXPECT_EQ(it->quality(), swarm::msg::POSE_LOST) << "robot " << id;
      }
    }
  }
  stop_localization();
}

TEST(ViconProcessBadInput, BadViconConfigurationExitsTwoNamingTheField) {
  swarm::test::TempDir dir;
  struct Case {
    std::string config, expected;
  };
  const std::vector<Case> cases{
      {R"({"backend": "gps"})", "backend: unknown backend (known: sim, vicon) (got \"gps\")"},
      {R"({"backend": "vicon"})", "vicon: is required with backend \"vicon\""},
      {R"({"backend": "vicon", "vicon": {"port": -1, "robots": [{"id": 1, "object": "r"}]}})",
       "vicon.port: must be in [0, 65535] (got -1)"},
      {R"({"backend": "vicon", "vicon": {"robots": [{"id": 1, "object": "r"}], "rate": 3}})",
       "vicon.rate: unknown field"},
  };
  for (const auto& c : cases) {
    const auto file = dir.write("bad.json", c.config);
    ChildProcess p({bin("swarm-localization"), "--config", file, "--duration", "5"},
                   {"SWARM_DOMAIN=" + std::to_string(swarm::test::test_domain())}, dir.file("p"));
    ASSERT_EQ(p.wait(10s), 2) << c.config << "\n" << p.err();
    const std::string err = p.err();
    EXPECT_EQ(err.rfind("swarm-localization: error: " + file + ": ", 0), 0u) << err;
    EXPECT_NE(err.find(c.expected), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one line: " << err;
  }
}

}  // namespace
