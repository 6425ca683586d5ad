// ViconReceiver and ViconEmulator over real UDP sockets on 127.0.0.1 (ephemeral ports), plus the
// recording loader and swarm-vicon-replay.
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "swarm/core/error.hpp"
#include "swarm/devices/vicon_emulator.hpp"
#include "swarm/devices/vicon_receiver.hpp"

namespace swarm::devices {
namespace {
namespace asio = boost::asio;
using namespace std::chrono_literals;

ViconConfig local_config(int robots) {
  ViconConfig c;
  c.bind_address = "127.0.0.1";
  c.port = 0;
  for (int i = 1; i <= robots; ++i) c.robots.push_back({i, "robot" + std::to_string(i)});
  return c;
}

// Runs io until pred() or the deadline; true if pred() became true.
template <typename Pred>
bool run_until(asio::io_context& io, Pred pred, std::chrono::milliseconds deadline = 3000ms) {
  const auto end = std::chrono::steady_clock::now() + deadline;
  while (!pred() && std::chrono::steady_clock::now() < end) {
    io.run_for(5ms);
    if (io.stopped()) io.restart();
  }
  return pred();
}

TEST(ViconUdp, EmulatorPosesArriveAtReceiverMappedAndStamped) {
  asio::io_context io;
  ViconReceiver rx(io, local_config(2));
  std::vector<TrackedPose> got;
  rx.start([&](const TrackedPose& p) { got.push_back(p); });
  ViconEmulatorOptions eo;
  eo.port = rx.local_port();
  ViconEmulator em(io, eo);
  const long long before = system_now_ns();
  ASSERT_TRUE(
      em.send_poses({{"robot1", 1000, 2000, 0.25}, {"robot2", -5, 7, -1.0}, {"x", 0, 0, 0}}));
  ASSERT_TRUE(run_until(io, [&] { return got.size() >= 2; }));
  EXPECT_EQ(got[0].robot_id, 1);
  EXPECT_EQ(got[0].x_mm, 1000.0);
  EXPECT_EQ(got[0].y_mm, 2000.0);
  EXPECT_EQ(got[0].heading_rad, 0.25);
  EXPECT_EQ(got[0].frame_number, 1u);
  EXPECT_GE(got[0].receive_stamp_ns, before);
  EXPECT_LE(got[0].receive_stamp_ns, system_now_ns());
  EXPECT_EQ(got[1].robot_id, 2);
  EXPECT_EQ(rx.tracker().stats().unknown_objects, 1u);
}

TEST(ViconUdp, GarbageDatagramsCountedNotFatal) {
  asio::io_context io;
  ViconReceiver rx(io, local_config(1));
  int poses = 0;
  rx.start([&](const TrackedPose&) { ++poses; });
  asio::ip::udp::socket s(io, asio::ip::udp::endpoint(asio::ip::udp::v4(), 0));
  const asio::ip::udp::endpoint to(asio::ip::make_address("127.0.0.1"), rx.local_port());
  const std::uint8_t junk[] = {0xde, 0xad, 0xbe, 0xef, 0x07, 0x00};
  s.send_to(asio::buffer(junk), to);
  s.send_to(asio::buffer(junk, 0), to);
  ViconEmulatorOptions eo;
  eo.port = rx.local_port();
  ViconEmulator em(io, eo);
  em.send_poses({{"robot1", 1, 2, 3}});
  ASSERT_TRUE(run_until(io, [&] { return poses == 1 && rx.tracker().stats().rejected == 2; }));
}

TEST(ViconUdp, InjectedClockDrivesTooOldWithoutSleeping) {
  asio::io_context io;
  auto cfg = local_config(1);
  cfg.check_period_s = 0.001;
  long long fake_now = 1'000'000'000'000LL;
  ViconReceiver rx(io, cfg, {}, [&] { return fake_now; });
  std::vector<StalenessChange> changes;
  rx.start({}, [&](const StalenessChange& c) { changes.push_back(c); });
  ViconEmulatorOptions eo;
  eo.port = rx.local_port();
  ViconEmulator em(io, eo);
  em.send_poses({{"robot1", 1, 2, 3}});
  ASSERT_TRUE(run_until(io, [&] { return changes.size() == 1; }));
  EXPECT_FALSE(changes[0].stale);
  fake_now += 500'000'000;  // 0.5 s later by the injected clock, > max_age 0.2 s
  ASSERT_TRUE(run_until(io, [&] { return changes.size() == 2; }));
  EXPECT_TRUE(changes[1].stale);
  EXPECT_EQ(changes[1].reasons, kTooOld);
}

TEST(ViconUdp, BadBindAddressIsInputError) {
  asio::io_context io;
  auto cfg = local_config(1);
  cfg.bind_address = "not-an-ip";
  EXPECT_THROW(ViconReceiver(io, cfg), InputError);
}

TEST(ViconRecording, LoadsCsvAndJsonlAndRejectsBadRows) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("vicon-rec-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "a.csv")
        << "frame,object,x_mm,y_mm,z_mm,rx_rad,ry_rad,rz_rad\n"
           "10,robot1,1,2,0,0,0,0.5\n10,robot2,3,4,0,0,0,0\n12,robot1,5,6,0,0,0,1\n";
    std::ofstream(dir / "b.jsonl") << "{\"frame\": 3, \"objects\": [{\"name\": \"robot1\", \"t\": "
                                      "[1,2,3], \"r\": [0,0,0.1]}]}\n"
                                      "// comments are fine\n{\"frame\": 4, \"objects\": []}\n";
    std::ofstream(dir / "bad.csv")
        << "frame,object,x_mm,y_mm,z_mm,rx_rad,ry_rad,rz_rad\n10,robot1,1,zz,0,0,0,0\n";
    std::ofstream(dir / "back.csv")
        << "frame,object,x_mm,y_mm,z_mm,rx_rad,ry_rad,rz_rad\n10,r,1,1,0,0,0,0\n9,r,1,1,0,0,0,0\n";
  }
  const auto a = load_vicon_recording(dir / "a.csv");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].frame_number, 10u);
  ASSERT_EQ(a[0].objects.size(), 2u);
  EXPECT_EQ(a[0].objects[1].translation_mm[1], 4.0);
  EXPECT_EQ(a[1].objects[0].rotation_rad[2], 1.0);
  const auto b = load_vicon_recording(dir / "b.jsonl");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].objects[0].translation_mm[2], 3.0);
  EXPECT_TRUE(b[1].objects.empty());
  try {
    load_vicon_recording(dir / "bad.csv");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:2: y_mm"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_vicon_recording(dir / "back.csv"), InputError);
  EXPECT_THROW(load_vicon_recording(dir / "missing.csv"), InputError);
  std::filesystem::remove_all(dir);
}

TEST(ViconSynthetic, RobotsStayOnTheirCircleWithTangentHeading) {
  SyntheticCircles c;
  c.count = 4;
  for (std::uint32_t f : {0u, 137u, 5000u}) {
    const auto frame = synthetic_frame(c, f, 100.0);
    ASSERT_EQ(frame.objects.size(), 4u);
    for (const auto& o : frame.objects) {
      const double dx = o.translation_mm[0] - c.center_x_mm,
                   dy = o.translation_mm[1] - c.center_y_mm;
      EXPECT_NEAR(std::hypot(dx, dy), c.radius_mm, 1e-6);
      // Tangent (counter-clockwise): heading = bearing from centre + pi/2.
      EXPECT_NEAR(std::remainder(o.rotation_rad[2] - std::atan2(dy, dx) - M_PI / 2, 2 * M_PI), 0,
                  1e-9);
    }
  }
  EXPECT_EQ(synthetic_frame(c, 1, 100).objects[3].name, "robot4");
}

TEST(ViconReplayTool, SendsSyntheticFramesAtTheRequestedRate) {
  asio::io_context io;
  ViconReceiver rx(io, local_config(3));
  std::vector<TrackedPose> got;
  rx.start([&](const TrackedPose& p) { got.push_back(p); });
  const std::string cmd = std::string(SWARM_BIN_DIR) +
                          "/swarm-vicon-replay --synthetic 3 --rate 200 --frames 40 --port " +
                          std::to_string(rx.local_port()) + " --quiet";
  std::thread tool([&] { EXPECT_EQ(std::system(cmd.c_str()), 0); });
  const bool all = run_until(
      io, [&] { return got.size() >= 120; }, 5000ms);
  tool.join();
  EXPECT_TRUE(all) << got.size();
  EXPECT_EQ(rx.tracker().stats().frames_lost, 0u);
  EXPECT_EQ(rx.tracker().stats().datagrams, 40u);
  // 40 frames at 200 Hz: 39 periods = 195 ms; the measured span is close to that.
  const double span_ms =
      static_cast<double>(got.back().receive_stamp_ns - got.front().receive_stamp_ns) / 1e6;
  EXPECT_GT(span_ms, 150.0);
  EXPECT_LT(span_ms, 1000.0);
}

TEST(ViconReplayTool, BadArgumentsExitWithTwoAndOneLine) {
  const std::string bin = std::string(SWARM_BIN_DIR) + "/swarm-vicon-replay";
  EXPECT_EQ(WEXITSTATUS(std::system((bin + " --rate -3 --frames 1 2>/dev/null").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system((bin + " --file /nonexistent.csv 2>/dev/null").c_str())), 2);
}

}  // namespace
}  // namespace swarm::devices
