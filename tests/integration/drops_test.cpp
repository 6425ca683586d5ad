// A reader that falls behind on purpose: three observers (swarm-recorder, swarm-monitor drops and
// swarm-dashboard) join with a profile whose UDP receive buffer is a few packets, and this test
// writes a burst of poses far faster than they can take them. Every one of them must count what it
// never got, per writer: what it received plus what it lost is exactly what was written.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "dashboard/dashboard_client.hpp"
#include "support/process.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/recording/recording.hpp"

namespace {

using namespace std::chrono_literals;
using swarm::test::bin;
using swarm::test::ChildProcess;

/// deploy/dds/loopback.xml with a receive buffer of `bytes`: the reader falls behind a burst.
std::string small_buffer_profile(swarm::test::TempDir& dir, int bytes) {
  std::ifstream in(std::string(SWARM_SOURCE_DIR) + "/deploy/dds/loopback.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Fast DDS refuses a transport whose largest message would not fit its receive buffer.
  const auto size = std::to_string(bytes);
  xml = std::regex_replace(xml, std::regex("<receiveBufferSize>[0-9]+</receiveBufferSize>"),
                           "<receiveBufferSize>" + size + "</receiveBufferSize><maxMessageSize>" +
                               size + "</maxMessageSize>");
  return dir.write("small-buffer.xml", xml);
}

TEST(Drops, ReadersThatFallBehindCountEverySampleTheyNeverGot) {
  swarm::test::TempDir dir;
  const int domain = swarm::test::test_domain();
  const auto profile = small_buffer_profile(dir, 8192);
  const auto db = dir.file("run.sqlite");
  const std::vector<std::string> common{"--domain", std::to_string(domain), "--dds-profiles",
                                        profile};
  auto args = [&](std::vector<std::string> a) {
    a.insert(a.end(), common.begin(), common.end());
    return a;
  };
  const auto recorder_config = dir.write("recorder.json", R"({"topics": ["rt/swarm/poses"]})");
  ChildProcess recorder(args({bin("swarm-recorder"), "--config", recorder_config, "--output", db,
                              "--run-id", "drops-test", "--duration", "60"}),
                        {}, dir.file("recorder"));
  ChildProcess monitor(
      args({bin("swarm-monitor"), "drops", "poses", "--window", "0.5", "--duration", "60"}), {},
      dir.file("monitor"));
  const int port = swarm::test::free_port();
  ChildProcess dashboard(
      args({bin("swarm-dashboard"), "--port", std::to_string(port), "--duration", "60"}), {},
      dir.file("dashboard"));

  swarm::dds::ParticipantOptions po;
  po.domain_id = domain;
  po.name = "burst";
  swarm::dds::Participant participant(po);
  swarm::dds::Writer<swarm::msg::RobotPose> poses(participant, swarm::dds::topics::kPoses);
  ASSERT_TRUE(poses.wait_for_readers(3, 30s)) << recorder.err() << monitor.err() << dashboard.err();
  std::this_thread::sleep_for(500ms);  // every reader's endpoints settled
  std::uint64_t written = 0;
  auto write = [&] {
    swarm::msg::RobotPose p;
    p.header().run_id("drops-test");
    p.header().stamp_ns(static_cast<std::int64_t>(written));
    p.robot_id(static_cast<std::uint32_t>(written % 12 + 1));
    p.x_mm(static_cast<double>(written));
    if (poses.write(p)) ++written;
  };
  for (int i = 0; i < 40000; ++i) write();  // the burst
  std::this_thread::sleep_for(1s);
  for (int i = 0; i < 20; ++i) {  // then slowly, so that the last one arrives
    write();
    std::this_thread::sleep_for(20ms);
  }
  // The dashboard's counters (/stats, its poses reader), once they have caught up with the last
  // sample: the dashboard takes them once a second, later on a loaded machine.
  auto accounted = [&](const nlohmann::json& st) {
    for (const auto& t : st["topics"]) {
      if (t["topic"] == "rt/swarm/poses") {
        return t["received"].get<std::uint64_t>() + t["lost"].get<std::uint64_t>();
      }
    }
    return std::uint64_t{0};
  };
  auto stats = swarm::test::stats(port);
  for (int i = 0; i < 100 && accounted(stats) < written; ++i) {
    std::this_thread::sleep_for(100ms);
    stats = swarm::test::stats(port);
  }
  std::this_thread::sleep_for(1200ms);  // and a monitor window later
  bool dashboard_saw = false;
  for (const auto& t : stats["topics"]) {
    if (t["topic"] != "rt/swarm/poses") continue;
    dashboard_saw = true;
    EXPECT_GT(t["lost"].get<std::uint64_t>(), 0u) << t.dump();
    EXPECT_EQ(t["received"].get<std::uint64_t>() + t["lost"].get<std::uint64_t>(), written)
        << t.dump();
    EXPECT_EQ(t["writers"].size(), 1u) << t.dump();
  }
  EXPECT_TRUE(dashboard_saw) << stats.dump();
  // The badge's total is every topic's (a best-effort health sample may be lost here too).
  std::uint64_t all_lost = 0;
  for (const auto& t : stats["topics"]) all_lost += t["lost"].get<std::uint64_t>();
  EXPECT_EQ(stats["bus_lost"].get<std::uint64_t>(), all_lost) << stats.dump();
  dashboard.signal(SIGINT);
  EXPECT_EQ(dashboard.wait(15s), 0) << dashboard.err();

  // The monitor's last line.
  monitor.signal(SIGINT);
  ASSERT_EQ(monitor.wait(15s), 0) << monitor.err();
  std::istringstream lines(monitor.out());
  std::string line, last;
  while (std::getline(lines, line)) {
    if (!line.empty()) last = line;
  }
  ASSERT_FALSE(last.empty()) << monitor.err();
  const auto m = nlohmann::json::parse(last);
  EXPECT_EQ(m["topic"], "rt/swarm/poses");
  EXPECT_GT(m["lost"].get<std::uint64_t>(), 0u) << last;
  EXPECT_EQ(m["received"].get<std::uint64_t>() + m["lost"].get<std::uint64_t>(), written) << last;

  // The recording: its drops table, its messages and the recorder's own words.
  recorder.signal(SIGINT);
  ASSERT_EQ(recorder.wait(15s), 0) << recorder.err();
  swarm::recording::Recording rec(db, swarm::recording::Recording::Mode::kReadOnly);
  const auto drops = rec.drops("drops-test");
  ASSERT_EQ(drops.size(), 1u);
  EXPECT_EQ(drops[0].topic, "rt/swarm/poses");
  EXPECT_GT(drops[0].lost, 0u);
  EXPECT_EQ(drops[0].received + drops[0].lost, written);
  EXPECT_EQ(static_cast<std::uint64_t>(rec.counts_by_topic("drops-test").at("rt/swarm/poses")),
            drops[0].received);
  EXPECT_NE(recorder.out().find("lost\t" + std::to_string(drops[0].lost) + "\n"), std::string::npos)
      << recorder.out();
  std::printf("%llu poses written; lost: dashboard %llu, monitor %llu, recorder %llu\n",
              static_cast<unsigned long long>(written),
              static_cast<unsigned long long>(stats["topics"][0]["lost"].get<std::uint64_t>()),
              static_cast<unsigned long long>(m["lost"].get<std::uint64_t>()),
              static_cast<unsigned long long>(drops[0].lost));
}

}  // namespace
