// The XBee libraries against emulated radios on real pseudo-terminals speaking real frames:
// the RSSI radio (both API modes, overwrite guard, timeouts, line garbage) and the robot link
// (commands decoded for several robots, retries and give-up on injected failures, replies).
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <chrono>
#include <optional>

#include "swarm/devices/robot_commander.hpp"
#include "swarm/devices/simulated_shieldbot.hpp"
#include "swarm/devices/xbee_emulators.hpp"
#include "swarm/devices/xbee_rssi_radio.hpp"

namespace swarm::devices {
namespace {
namespace asio = boost::asio;
namespace robot = codecs::robot;
using namespace std::chrono_literals;

template <typename Pred>
bool run_until(asio::io_context& io, Pred pred, std::chrono::milliseconds deadline = 3000ms) {
  const auto end = std::chrono::steady_clock::now() + deadline;
  while (!pred() && std::chrono::steady_clock::now() < end) {
    io.run_for(2ms);
    if (io.stopped()) io.restart();
  }
  return pred();
}

constexpr std::uint64_t kSource = 0x0013A20040AD142Eull;

RssiConfig rssi_config(int n) {
  RssiConfig c;
  c.source_address64 = kSource;
  c.samples_per_request = n;
  c.db_timeout_s = 0.1;
  c.request_timeout_s = 2.0;
  return c;
}

class RssiPty : public ::testing::TestWithParam<codecs::ApiMode> {};

TEST_P(RssiPty, MeasuresNReadingsFromTheEmulatedRadio) {
  asio::io_context io;
  RssiEmulatorOptions eo;
  eo.mode = GetParam();
  eo.source_address64 = kSource;
  eo.inject_period_s = 0.005;
  int k = 0;
  // 0x11 and 0x13 (-17, -19 dBm) and 0x7D (-125) must be escaped in AP=2; one outlier (-125).
  const double values[] = {-17, -19, -17, -19, -125, -18};
  RssiRadioEmulator emulator(io, eo, [&] { return values[k++ % 6]; });
  SerialConfig sc;
  sc.device = emulator.device_path();
  sc.api_mode = GetParam();
  XbeeRssiRadio radio(io, sc, rssi_config(6));
  radio.start();
  std::optional<RssiResult> result;
  radio.measure(0, [&](const RssiResult& r) { result = r; });
  ASSERT_TRUE(run_until(io, [&] { return result.has_value(); }));
  EXPECT_EQ(result->status, RssiStatus::kOk);
  ASSERT_EQ(result->readings_dbm.size(), 6u);
  // Under load a reading can be discarded by the overwrite guard (a source packet between query
  // and reply), which shifts the emulator's cycle: count what was actually read.
  int outliers = 0;
  double sum = 0;
  for (double r : result->readings_dbm) {
    if (r == -125) {
      ++outliers;
    } else {
      sum += r;
    }
  }
  EXPECT_EQ(result->outliers, outliers);  // every -125 rejected as an outlier, nothing else
  EXPECT_EQ(result->sample_count, 6 - outliers);
  EXPECT_NEAR(result->dbm, sum / (6 - outliers), 1e-9);
  EXPECT_GE(emulator.db_queries(), 6u);
  EXPECT_EQ(radio.link_stats().rejected(), 0u);
}

INSTANTIATE_TEST_SUITE_P(BothModes, RssiPty,
                         ::testing::Values(codecs::ApiMode::kUnescaped, codecs::ApiMode::kEscaped),
                         [](const auto& param_info) {
                           return param_info.param == codecs::ApiMode::kEscaped ? "AP2" : "AP1";
                         });

TEST(RssiPtyTraffic, ForeignPacketsBeforeTheReplyAreNotTakenAsSourceReadings) {
  asio::io_context io;
  RssiEmulatorOptions eo;
  eo.source_address64 = kSource;
  eo.inject_period_s = 0.005;
  eo.foreign_after_source = true;
  eo.foreign_dbm = -95;
  RssiRadioEmulator emulator(io, eo, [] { return -42.0; });
  XbeeRssiRadio radio(io, {emulator.device_path(), 9600, codecs::ApiMode::kUnescaped},
                      rssi_config(3));
  radio.start();
  std::optional<RssiResult> result;
  radio.measure(3, [&](const RssiResult& r) { result = r; });
  ASSERT_TRUE(run_until(io, [&] { return radio.stats().overwritten >= 3; }));
  EXPECT_FALSE(result);  // every reading so far was of a foreign packet: none kept
  emulator.set_foreign_after_source(false);
  ASSERT_TRUE(run_until(io, [&] { return result.has_value(); }));
  EXPECT_EQ(result->status, RssiStatus::kOk);
  EXPECT_EQ(result->dbm, -42.0);  // never -95
  EXPECT_GE(result->overwritten, 3);
}

TEST(RssiPtyTraffic, UnansweredQueriesTimeOutAndTheRequestReportsIt) {
  asio::io_context io;
  RssiEmulatorOptions eo;
  eo.source_address64 = kSource;
  eo.inject_period_s = 0.01;
  eo.answer_db = false;
  RssiRadioEmulator emulator(io, eo, [] { return -60.0; });
  auto cfg = rssi_config(3);
  cfg.db_timeout_s = 0.02;
  cfg.request_timeout_s = 0.3;
  XbeeRssiRadio radio(io, {emulator.device_path(), 9600, codecs::ApiMode::kUnescaped}, cfg);
  radio.start();
  std::optional<RssiResult> result;
  const auto t0 = std::chrono::steady_clock::now();
  radio.measure(3, [&](const RssiResult& r) { result = r; });
  ASSERT_TRUE(run_until(io, [&] { return result.has_value(); }));
  const auto took = std::chrono::steady_clock::now() - t0;
  EXPECT_EQ(result->status, RssiStatus::kTimeout);
  EXPECT_EQ(result->sample_count, 0);
  EXPECT_GE(result->db_timeouts, 2);
  EXPECT_GE(took, 300ms);
  EXPECT_LT(took, 1500ms);
}

TEST(RssiPtyTraffic, GarbageOnTheLineIsCountedAndDropped) {
  asio::io_context io;
  RssiEmulatorOptions eo;
  eo.source_address64 = kSource;
  eo.inject_period_s = 0;  // packets only when the test says so
  RssiRadioEmulator emulator(io, eo, [] { return -70.0; });
  XbeeRssiRadio radio(io, {emulator.device_path(), 9600, codecs::ApiMode::kUnescaped},
                      rssi_config(1));
  radio.start();
  std::optional<RssiResult> result;
  radio.measure(1, [&](const RssiResult& r) { result = r; });
  // Noise, a frame with a bad checksum, an oversized length, then a good source packet.
  emulator.port().send_raw(
      {0x00, 0xFF, 0x42, 0x7E, 0x00, 0x02, 0x90, 0x00, 0x00, 0x7E, 0xFF, 0xFF, 0x01, 0x02});
  emulator.inject_source_packet();
  ASSERT_TRUE(run_until(io, [&] { return result.has_value(); }));
  EXPECT_EQ(result->dbm, -70.0);
  EXPECT_EQ(radio.link_stats().bad_checksum, 1u);
  EXPECT_EQ(radio.link_stats().oversized, 1u);
  EXPECT_GE(radio.link_stats().garbage_bytes, 3u);
}

// ---- robots -------------------------------------------------------------------------------------

constexpr std::uint64_t kR1 = 0x0013A20040AD1001ull, kR2 = 0x0013A20040AD1002ull;

struct RobotRig {
  asio::io_context io;
  std::map<std::uint64_t, SimulatedShieldBot> bots;
  std::vector<std::pair<std::uint64_t, robot::MessageType>> received;
  std::uint32_t sim_ms = 0;
  RobotRadioEmulator emulator;
  XbeeSerialLink link;
  RobotCommander commander;

  RobotRig(codecs::ApiMode mode, RobotLinkConfig cfg)
      : emulator(io, {mode, {kR1, kR2}, 0x0013A20040000001ull},
                 [this](std::uint64_t addr, const robot::Message& m) {
                   received.emplace_back(addr, m.type);
                   if (bots.at(addr).on_message(m, sim_ms)) {
                     emulator.send_from_robot(addr, bots.at(addr).behaviour().status_message());
                   }
                 }),
        link(io, {emulator.device_path(), 115200, mode}),
        commander(std::move(cfg), link) {
    bots.emplace(kR1, SimulatedShieldBot({0, 0, 0}));
    bots.emplace(kR2, SimulatedShieldBot({500, 0, 0}));
    link.start([this](const codecs::Bytes& fd) { commander.on_frame(fd, system_now_ns()); });
  }
  template <typename Pred>
  bool until(Pred pred) {
    return run_until(io, [&] {
      commander.poll(system_now_ns());
      return pred();
    });
  }
};

RobotLinkConfig link_config() {
  RobotLinkConfig c;
  c.robots = {{1, kR1}, {2, kR2}};
  c.max_attempts = 3;
  c.status_timeout_s = 0.2;
  c.deadman_ms = 300;
  return c;
}

class RobotPty : public ::testing::TestWithParam<codecs::ApiMode> {};

TEST_P(RobotPty, CommandsReachTheRightRobotAndRepliesComeBack) {
  RobotRig rig(GetParam(), link_config());
  std::vector<int> delivered;
  rig.commander.set_on_delivered(
      [&](int id, robot::MessageType, std::uint8_t) { delivered.push_back(id); });
  std::optional<robot::Status> status;
  rig.commander.set_on_status([&](int id, const robot::Status& s, long long) {
    EXPECT_EQ(id, 2);
    status = s;
  });
  const long long now = system_now_ns();
  // 0x13 in the addresses and -19 = 0xFFED in the speeds exercise AP=2 escaping.
  ASSERT_EQ(rig.commander.set_wheels(1, 120, -19, now), SendResult::kQueued);
  ASSERT_EQ(rig.commander.heartbeat(2, now), SendResult::kQueued);
  ASSERT_TRUE(rig.until([&] { return delivered.size() == 2 && status.has_value(); }));
  const auto& w = rig.bots.at(kR1).behaviour().wheels();
  EXPECT_EQ(w.left_mm_s, 120.0f);
  EXPECT_EQ(w.right_mm_s, -19.0f);
  EXPECT_EQ(rig.bots.at(kR2).behaviour().deadman().timeout_ms(), 300);
  EXPECT_EQ(status->mode, robot::RobotMode::kIdle);
  EXPECT_EQ(rig.emulator.stats().delivered, 2u);
  EXPECT_EQ(rig.link.stats().rejected(), 0u);
}

INSTANTIATE_TEST_SUITE_P(BothModes, RobotPty,
                         ::testing::Values(codecs::ApiMode::kUnescaped, codecs::ApiMode::kEscaped),
                         [](const auto& param_info) {
                           return param_info.param == codecs::ApiMode::kEscaped ? "AP2" : "AP1";
                         });

TEST(RobotPtyFailures, InjectedFailuresAreRetriedThenTheRobotIsMarkedFaulty) {
  RobotRig rig(codecs::ApiMode::kEscaped, link_config());
  std::vector<int> faults;
  rig.commander.set_on_fault([&](int id, const std::string&) { faults.push_back(id); });
  rig.emulator.fail_next(kR1, 2);  // two failures, the third attempt gets through
  rig.commander.set_wheels(1, 50, 50, system_now_ns());
  ASSERT_TRUE(rig.until([&] { return rig.commander.state(1).delivered == 1; }));
  EXPECT_EQ(rig.commander.state(1).retries, 2u);
  EXPECT_TRUE(faults.empty());
  EXPECT_EQ(rig.bots.at(kR1).behaviour().commands_received(), 1);

  rig.emulator.fail_next(kR2, 10);
  rig.commander.set_wheels(2, 50, 50, system_now_ns());
  ASSERT_TRUE(rig.until([&] { return !faults.empty(); }));
  EXPECT_EQ(faults, (std::vector<int>{2}));
  EXPECT_TRUE(rig.commander.state(2).faulty);
  EXPECT_EQ(rig.emulator.stats().failed, 5u);  // 2 for robot 1, 3 for robot 2
  EXPECT_EQ(rig.bots.at(kR2).behaviour().mode(), robot::RobotMode::kIdle);  // never drove
}

TEST(RobotPtyFailures, UnknownAddressIsAFailedDeliveryNotAHang) {
  auto cfg = link_config();
  cfg.robots.push_back({3, 0x0013A200DEADBEEFull});  // configured, but no such radio
  cfg.max_attempts = 2;
  RobotRig rig(codecs::ApiMode::kUnescaped, cfg);
  std::vector<int> faults;
  rig.commander.set_on_fault([&](int id, const std::string&) { faults.push_back(id); });
  rig.commander.stop(3, system_now_ns());
  ASSERT_TRUE(rig.until([&] { return !faults.empty(); }));
  EXPECT_EQ(rig.emulator.stats().unknown_address, 2u);
}

}  // namespace
}  // namespace swarm::devices
