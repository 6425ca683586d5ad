// swarm-dashboard's server, as the real program over real sockets on 127.0.0.1: unknown paths,
// foreign origins, garbage from clients, a stalled client beside a healthy one, bad options.
#include <gtest/gtest.h>

#include <atomic>

#include "dashboard/dashboard_client.hpp"
#include "swarm/dds/endpoints.hpp"

using namespace std::chrono_literals;
using swarm::test::DashboardProcess;
using swarm::test::WsClient;

namespace {

int domain() { return swarm::test::test_domain(); }

std::string origin_of(const DashboardProcess& d) {
  return "http://127.0.0.1:" + std::to_string(d.port());
}

}  // namespace

TEST(DashboardServer, ServesThePageAndAnswers404ElsewhereWithoutCrashing) {
  swarm::test::TempDir dir;
  DashboardProcess d(domain(), dir.file("d"));
  const auto page = swarm::test::http_get(d.port(), "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.body.find("<canvas id=\"arena\""), std::string::npos);
  EXPECT_EQ(swarm::test::http_get(d.port(), "/dashboard.js").status, 200);
  EXPECT_EQ(swarm::test::http_get(d.port(), "/dashboard.css").status, 200);
  EXPECT_EQ(swarm::test::http_get(d.port(), "/etc/passwd").status, 404);
  EXPECT_EQ(swarm::test::http_get(d.port(), "/../index.html").status, 404);
  EXPECT_EQ(swarm::test::upgrade_status(d.port(), "/elsewhere", ""), 404);
  EXPECT_EQ(swarm::test::stats(d.port())["not_found"], 3);
  EXPECT_TRUE(d.process().running());
}

TEST(DashboardServer, RefusesWebSocketsFromAnotherOrigin) {
  swarm::test::TempDir dir;
  DashboardProcess d(domain(), dir.file("d"));
  EXPECT_EQ(swarm::test::upgrade_status(d.port(), "/ws", "http://evil.example"), 403);
  EXPECT_EQ(swarm::test::upgrade_status(d.port(), "/ws", "http://127.0.0.1:1"), 403);
  EXPECT_EQ(
      swarm::test::upgrade_status(d.port(), "/", "http://evil.example", "foxglove.websocket.v1"),
      403);
  EXPECT_EQ(swarm::test::upgrade_status(d.port(), "/ws", origin_of(d)), 101);
  EXPECT_EQ(swarm::test::stats(d.port())["refused_origin"], 3);
  WsClient own(d.port(), "/ws", origin_of(d));
  ASSERT_EQ(own.handshake_status, 101);
  const auto world = own.read();
  ASSERT_TRUE(world);
  EXPECT_EQ(nlohmann::json::parse(*world)["t"], "world");
  EXPECT_EQ(nlohmann::json::parse(*own.read())["t"], "snapshot");
  EXPECT_EQ(nlohmann::json::parse(*own.read())["t"], "frame");
}

TEST(DashboardServer, GarbageFramesCloseThatConnectionAndAreCounted) {
  swarm::test::TempDir dir;
  DashboardProcess d(domain(), dir.file("d"));
  WsClient bystander(d.port(), "/ws", origin_of(d));
  ASSERT_EQ(bystander.handshake_status, 101);

  WsClient not_json(d.port(), "/ws", origin_of(d));
  ASSERT_TRUE(not_json.write_text("{not json"));
  EXPECT_TRUE(not_json.closed_by_server());
  WsClient oversized(d.port(), "/ws", origin_of(d));
  oversized.write_text(std::string(64 * 1024, 'x'));
  EXPECT_TRUE(oversized.closed_by_server());
  WsClient binary(d.port(), "/ws", origin_of(d));
  ASSERT_TRUE(binary.write_binary(std::string("\x00\xff\x10", 3)));
  EXPECT_TRUE(binary.closed_by_server());
  WsClient unknown(d.port(), "/ws", origin_of(d));
  ASSERT_TRUE(unknown.write_text(R"({"t":"publish","topic":"rt/swarm/targets"})"));
  EXPECT_TRUE(unknown.closed_by_server());
  WsClient polite(d.port(), "/ws", origin_of(d));
  ASSERT_TRUE(polite.write_text(R"({"t":"ping"})"));
  bool pong = false;
  for (int i = 0; i < 10 && !pong; ++i) {
    const auto m = polite.read();
    pong = m && nlohmann::json::parse(*m)["t"] == "pong";
  }
  EXPECT_TRUE(pong);

  EXPECT_EQ(swarm::test::stats(d.port())["rejected_frames"], 4);
  EXPECT_TRUE(bystander.read());  // the others go on
  EXPECT_TRUE(d.process().running());
}

// Poses of 60 robots at 100 Hz make frames of ~15 kB at 15 Hz: a client that never reads fills
// its socket buffers within a second, then its queue overflows.
TEST(DashboardServer, AStalledClientDoesNotSlowAnother) {
  swarm::test::TempDir dir;
  const auto config = dir.write("d.json", R"({"client_queue": 8})");
  DashboardProcess d(domain(), dir.file("d"), {"--config", config});
  std::atomic<bool> stop{false};
  std::thread publisher([&] {
    swarm::dds::ParticipantOptions po;
    po.domain_id = domain();
    swarm::dds::Participant participant(po);
    swarm::dds::Writer<swarm::msg::RobotPose> writer(participant, swarm::dds::topics::kPoses);
    for (std::uint32_t tick = 0; !stop; ++tick) {
      for (std::uint32_t id = 1; id <= 60; ++id) {
        swarm::msg::RobotPose p;
        p.header().run_id("stall-test");
        p.robot_id(id);
        p.x_mm(id * 50.0 + tick % 100);
        p.y_mm(tick % 1000 * 5.0);
        writer.write(p);
      }
      std::this_thread::sleep_for(10ms);
    }
  });
  WsClient stalled(d.port(), "/ws", origin_of(d), 4096);
  ASSERT_EQ(stalled.handshake_status, 101);
  WsClient healthy(d.port(), "/ws", origin_of(d));
  ASSERT_EQ(healthy.handshake_status, 101);
  int frames = 0, with_robots = 0;
  auto longest_gap = 0ms;
  auto last = std::chrono::steady_clock::now();
  const auto end = last + 6s;
  while (std::chrono::steady_clock::now() < end) {
    const auto m = healthy.read();
    ASSERT_TRUE(m) << "the healthy client lost its connection";
    const auto now = std::chrono::steady_clock::now();
    longest_gap =
        std::max(longest_gap, std::chrono::duration_cast<std::chrono::milliseconds>(now - last));
    last = now;
    const auto j = nlohmann::json::parse(*m);
    if (j["t"] != "frame") continue;
    ++frames;
    with_robots += j["robots"].size() >= 50 ? 1 : 0;
  }
  const auto s = swarm::test::stats(d.port());
  std::printf(
      "healthy client: %d frames in 6 s (%d with >= 50 robots), longest gap %lld ms; "
      "messages dropped for the stalled one: %llu\n",
      frames, with_robots, static_cast<long long>(longest_gap.count()),
      static_cast<unsigned long long>(s["dropped_messages"].get<std::uint64_t>()));
  EXPECT_GE(frames, 6 * 10);  // 15 Hz by default; the page needs at least 10
  EXPECT_GE(with_robots, frames / 2);
  EXPECT_LT(longest_gap, 1000ms);
  EXPECT_GT(s["dropped_messages"].get<std::uint64_t>(), 0u) << "the stalled client never stalled";

  // The stalled client, reading again, is resynchronised and told how much it missed.
  bool told = false;
  for (int i = 0; i < 400 && !told; ++i) {
    const auto m = stalled.read();
    if (!m) break;
    const auto j = nlohmann::json::parse(*m);
    told = j["t"] == "drops" && j["dropped"].get<int>() > 0;
  }
  EXPECT_TRUE(told);
  stop = true;
  publisher.join();
}

// The same port speaks Foxglove's protocol to a client that offers it (any path, no Origin).
TEST(DashboardServer, AFoxgloveClientGetsServerInfoAndEveryTopicAdvertised) {
  swarm::test::TempDir dir;
  DashboardProcess d(domain(), dir.file("d"));
  WsClient fox(d.port(), "/", "", std::nullopt, "foxglove.sdk.v1, foxglove.websocket.v1");
  ASSERT_EQ(fox.handshake_status, 101);
  const auto info = nlohmann::json::parse(fox.read().value_or("{}"));
  EXPECT_EQ(info["op"], "serverInfo");
  const auto advertise = nlohmann::json::parse(fox.read().value_or("{}"));
  EXPECT_EQ(advertise["op"], "advertise");
  EXPECT_EQ(advertise["channels"].size(), swarm::dds::all_topics().size());
  EXPECT_EQ(swarm::test::stats(d.port())["foxglove_clients"], 1);
}

TEST(DashboardBadInput, APortInUseIsOneLineNamingItAndExit2) {
  swarm::test::TempDir dir;
  DashboardProcess first(domain(), dir.file("first"));
  const auto port = std::to_string(first.port());
  swarm::test::ChildProcess second(
      {swarm::test::bin("swarm-dashboard"), "--port", port, "--domain", std::to_string(domain())},
      {}, dir.file("second"));
  EXPECT_EQ(second.wait(20s), 2);
  const auto err = second.err();
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("--port"), std::string::npos) << err;
  EXPECT_NE(err.find(port), std::string::npos) << err;
}

TEST(DashboardBadInput, ABadBindAddressIsOneLineNamingItAndExit2) {
  swarm::test::TempDir dir;
  for (const std::string bad :
       {"999.1.1.1", "localhost:80", "192.0.2.1"}) {  // 192.0.2/24: not ours
    swarm::test::ChildProcess p({swarm::test::bin("swarm-dashboard"), "--bind", bad, "--port", "0"},
                                {}, dir.file("p"));
    EXPECT_EQ(p.wait(20s), 2) << bad;
    const auto err = p.err();
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find("--bind"), std::string::npos) << err;
    EXPECT_NE(err.find(bad), std::string::npos) << err;
  }
}

TEST(DashboardBadInput, ABadConfigurationIsOneLineNamingTheFieldAndExit2) {
  swarm::test::TempDir dir;
  const auto config = dir.write("d.json", R"({"frame_rate_hz": 1000})");
  swarm::test::ChildProcess p({swarm::test::bin("swarm-dashboard"), "--config", config}, {},
                              dir.file("p"));
  EXPECT_EQ(p.wait(20s), 2);
  EXPECT_NE(p.err().find("frame_rate_hz"), std::string::npos) << p.err();
}
