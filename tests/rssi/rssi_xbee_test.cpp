// The rssi service's xbee backend against the emulated XBee RSSI radio on a pseudo-terminal
// speaking real API frames: sample counts, other traffic that must not overwrite the reading,
// DB timeouts (partial and empty measurements) reported in the backend's status, line garbage
// counted, one radio per robot, and the service over DDS publishing the sample count.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <chrono>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

#include "support/test_domain.hpp"
#include "swarm/core/error.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/devices/xbee_emulators.hpp"
#include "swarm/rssi/service.hpp"
#include "swarm/rssi/xbee_rssi_source.hpp"

namespace swarm::rssi {
namespace {

namespace asio = boost::asio;
using namespace std::chrono_literals;
constexpr std::uint64_t kSource = 0x0013A20040AD142Eull;

/// An emulated radio on its own io thread. The rssi function runs on that thread, before each
/// source packet, and may change the emulator's behaviour (it gets the emulator).
class EmulatedRadio {
 public:
  using RssiFn = std::function<double(devices::RssiRadioEmulator&)>;
  EmulatedRadio(RssiFn rssi, codecs::ApiMode mode = codecs::ApiMode::kUnescaped)
      : work_(asio::make_work_guard(io_)) {
    devices::RssiEmulatorOptions o;
    o.mode = mode;
    o.source_address64 = kSource;
    o.inject_period_s = 0.004;
    emulator_ = std::make_unique<devices::RssiRadioEmulator>(
        io_, o, [this, rssi] { return rssi(*emulator_); });
    thread_ = std::thread([this] { io_.run(); });
  }
  ~EmulatedRadio() {
    std::promise<void> stopped;
    asio::post(io_, [&] {
      emulator_->stop();
      stopped.set_value();
    });
    stopped.get_future().wait();
    io_.stop();
    thread_.join();
  }
  const std::string& device() const { return emulator_->device_path(); }
  /// Runs f on the emulator's thread.
  void post(std::function<void(devices::RssiRadioEmulator&)> f) {
    asio::post(io_, [this, f] { f(*emulator_); });
  }

 private:
  asio::io_context io_;
  asio::executor_work_guard<asio::io_context::executor_type> work_;
  std::unique_ptr<devices::RssiRadioEmulator> emulator_;
  std::thread thread_;
};

XbeeRssiSettings settings(const std::string& device, int samples,
                          codecs::ApiMode mode = codecs::ApiMode::kUnescaped) {
  XbeeRssiSettings s;
  s.serial.device = device;
  s.serial.api_mode = mode;
  s.rssi.source_address64 = kSource;
  s.rssi.samples_per_request = samples;
  s.rssi.db_timeout_s = 0.1;
  s.rssi.request_timeout_s = 1.5;
  return s;
}

/// Measures once and waits for the result (generous timeout for a loaded machine).
Measurement measure_once(XbeeRssiSource& source, std::uint32_t robot, std::uint32_t iteration = 0) {
  auto promise = std::make_shared<std::promise<Measurement>>();
  auto future = promise->get_future();
  source.measure({robot, iteration, {1000.0, 1000.0}},
                 [promise](const Measurement& m) { promise->set_value(m); });
  EXPECT_EQ(future.wait_for(20s), std::future_status::ready);
  return future.get();
}

TEST(RssiXbee, CollectsTheConfiguredNumberOfReadingsAndReportsTheCount) {
  for (const auto mode : {codecs::ApiMode::kUnescaped, codecs::ApiMode::kEscaped}) {
    int k = 0;
    // -17 and -19 dBm are 0x11 and 0x13: escaped in API mode 2.
    EmulatedRadio radio([&](devices::RssiRadioEmulator&) { return k++ % 2 ? -17.0 : -19.0; }, mode);
    XbeeRssiSource source(settings(radio.device(), 6, mode), {});
    const Measurement m = measure_once(source, 1);
    ASSERT_TRUE(m.ok) << m.detail;
    EXPECT_FALSE(m.partial);
    EXPECT_EQ(m.sample_count, 6);
    EXPECT_EQ(m.rejected_count, 0);
    EXPECT_GE(m.rssi_dbm, -19.0);
    EXPECT_LE(m.rssi_dbm, -17.0);
    EXPECT_GT(m.spread_db, 0.0);
    const auto c = source.counters();
    EXPECT_EQ(c.requests, 1u);
    EXPECT_EQ(c.ok, 1u);
    EXPECT_FALSE(source.status().degraded);
  }
}

TEST(RssiXbee, OtherTrafficBetweenSourcePacketAndReplyNeverBecomesTheReading) {
  int k = 0;
  // Every other source packet is followed at once by a foreign one at -90 dBm, which replaces the
  // module's last RSSI before the DB reply: those readings must be discarded, not published.
  EmulatedRadio radio([&](devices::RssiRadioEmulator& e) {
    e.set_foreign_after_source(k++ % 2 == 1);
    return -50.0;
  });
  XbeeRssiSource source(settings(radio.device(), 8), {});
  const Measurement m = measure_once(source, 1);
  ASSERT_TRUE(m.ok) << m.detail;
  EXPECT_EQ(m.sample_count, 8);
  EXPECT_EQ(m.rssi_dbm, -50.0);  // no -90 got in
  EXPECT_GT(source.counters().overwritten, 0u);
}

TEST(RssiXbee, UnansweredQueriesEndInAPartialSampleThenInNoneAndHealthSaysSo) {
  // The radio answers exactly three DB queries, then none.
  EmulatedRadio radio([](devices::RssiRadioEmulator& e) {
    if (e.db_queries() >= 3) e.set_answer_db(false);
    return -60.0;
  });
  XbeeRssiSource source(settings(radio.device(), 10), {});
  const Measurement partial = measure_once(source, 1, 0);
  ASSERT_TRUE(partial.ok) << partial.detail;
  EXPECT_TRUE(partial.partial);
  EXPECT_EQ(partial.sample_count, 3);
  EXPECT_EQ(partial.rssi_dbm, -60.0);
  EXPECT_NE(partial.detail.find("3 of 10"), std::string::npos) << partial.detail;
  EXPECT_TRUE(source.status().degraded);

  const Measurement none = measure_once(source, 1, 1);
  EXPECT_FALSE(none.ok);
  EXPECT_EQ(none.sample_count, 0);
  const auto c = source.counters();
  EXPECT_EQ(c.partial, 1u);
  EXPECT_EQ(c.timeouts, 1u);
  EXPECT_GT(c.db_timeouts, 0u);
  const SourceStatus s = source.status();
  EXPECT_TRUE(s.degraded);
  EXPECT_NE(s.text.find("1 partial, 1 timed out"), std::string::npos) << s.text;
  EXPECT_NE(s.text.find("robot 1 iteration 1"), std::string::npos) << s.text;
}

TEST(RssiXbee, GarbageOnTheLineIsCountedAndDropped) {
  EmulatedRadio radio([](devices::RssiRadioEmulator&) { return -45.0; });
  XbeeRssiSource source(settings(radio.device(), 4), {});
  // Bytes outside frames, then a frame with a wrong checksum.
  radio.post([](devices::RssiRadioEmulator& e) {
    e.port().send_raw({0x00, 0xFF, 0x13, 0x42, 0x7E, 0x00, 0x02, 0x8A, 0x00, 0x00});
  });
  const Measurement m = measure_once(source, 1);
  ASSERT_TRUE(m.ok) << m.detail;
  EXPECT_EQ(m.rssi_dbm, -45.0);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (source.status().dropped == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(20ms);
  EXPECT_GT(source.status().dropped, 0u);
}

TEST(RssiXbee, EachRobotIsMeasuredOnItsOwnRadioAndOneRadioQueuesRequests) {
  EmulatedRadio shared([](devices::RssiRadioEmulator&) { return -41.0; });
  EmulatedRadio own([](devices::RssiRadioEmulator&) { return -77.0; });
  XbeeRssiSettings s = settings(shared.device(), 3);
  s.robot_devices[2] = own.device();
  XbeeRssiSource source(s, {});
  // Three requests at once: robots 1 and 3 share a radio (queued, not cancelled), robot 2 has its
  // own.
  std::mutex mutex;
  std::map<std::uint32_t, Measurement> results;
  std::atomic<int> done{0};
  for (const std::uint32_t robot : {1u, 2u, 3u}) {
    source.measure({robot, 0, {0.0, 0.0}}, [&, robot](const Measurement& m) {
      std::lock_guard<std::mutex> lock(mutex);
      results[robot] = m;
      ++done;
    });
  }
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (done < 3 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(10ms);
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(results.size(), 3u);
  EXPECT_TRUE(results[1].ok && results[3].ok && results[2].ok);
  EXPECT_EQ(results[1].rssi_dbm, -41.0);
  EXPECT_EQ(results[3].rssi_dbm, -41.0);
  EXPECT_EQ(results[2].rssi_dbm, -77.0);
  EXPECT_EQ(source.counters().ok, 3u);
}

TEST(RssiXbee, TheServicePublishesTheSampleCountOverDds) {
  EmulatedRadio radio([](devices::RssiRadioEmulator&) { return -63.0; });
  const int domain = swarm::test::test_domain();
  swarm::dds::ParticipantOptions po;
  po.domain_id = domain;
  po.name = "rssi-xbee-test";
  swarm::dds::Participant participant(po);
  swarm::dds::Writer<swarm::msg::RobotStatus> status_writer(participant,
                                                            swarm::dds::topics::kRobotStatus);
  std::mutex mutex;
  std::vector<swarm::msg::RssiSample> samples;
  swarm::dds::Reader<swarm::msg::RssiSample> reader(
      participant, swarm::dds::topics::kRssi,
      [&](const swarm::msg::RssiSample& s, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex);
        samples.push_back(s);
      });
  swarm::msg::RobotStatus arrived;
  arrived.robot_id(3);
  arrived.iteration(2);
  arrived.state(swarm::msg::ROBOT_ARRIVED);
  arrived.position().x_mm(1500.0);
  arrived.position().y_mm(2500.0);
  status_writer.write(arrived);

  RssiServiceConfig config = default_config();
  config.backend = "xbee";
  config.xbee = settings(radio.device(), 5);
  swarm::service::CommonOptions options;
  options.domain = domain;
  options.duration_s = 6;  // runs this long whatever happens (a shutdown request would stay set)
  SamplingSummary summary;
  std::thread service([&] { summary = RssiService(config, options).run(); });
  ASSERT_TRUE(swarm::dds::wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return !samples.empty();
      },
      20000ms));
  service.join();
  std::lock_guard<std::mutex> lock(mutex);
  const auto& s = samples.front();
  EXPECT_EQ(s.robot_id(), 3u);
  EXPECT_EQ(s.iteration(), 2u);
  EXPECT_EQ(s.rssi_dbm(), -63.0);
  EXPECT_EQ(s.sample_count(), 5);
  EXPECT_EQ(s.source().to_string(), "xbee");
  EXPECT_EQ(summary.samples, 1u);
}

TEST(RssiXbee, AMixedSwarmSamplesItsSimulatedRobotsFromTheField) {
  EmulatedRadio radio([](devices::RssiRadioEmulator&) { return -52.0; });
  auto config = parse_config(ConfigNode::parse(
      R"({"backend": "xbee", "world": {"robots": {"count": 3}}, "xbee": {"serial": {"device": ")" +
          radio.device() +
          R"("}, "rssi": {"source_address": "0013A20040AD142E", "samples": 3}, "simulated_robots": [3]}})",
      "mixed.json"));
  EXPECT_EQ(config.xbee.simulated_robots, std::vector<std::uint32_t>{3});
  auto source = make_rssi_source(config);
  EXPECT_EQ(source->source_of(1), "xbee");
  EXPECT_EQ(source->source_of(3), "sim");
  auto measure = [&](std::uint32_t robot) {
    auto promise = std::make_shared<std::promise<Measurement>>();
    auto future = promise->get_future();
    source->measure({robot, 0, {2500.0, 2500.0}},
                    [promise](const Measurement& m) { promise->set_value(m); });
    EXPECT_EQ(future.wait_for(20s), std::future_status::ready);
    return future.get();
  };
  EXPECT_EQ(measure(1).rssi_dbm, -52.0);          // the radio
  EXPECT_NEAR(measure(3).rssi_dbm, -28.0, 1e-9);  // the default map at its source
  // A simulated robot cannot also have a radio.
  EXPECT_THROW(
      parse_config(ConfigNode::parse(
          R"({"backend": "xbee", "world": {"robots": {"count": 3}}, "xbee": {"serial": {"device": "/dev/null"},
                       "robots": [{"id": 3, "device": "/dev/null"}], "simulated_robots": [3]}})",
          "bad.json")),
      InputError);
}

}  // namespace
}  // namespace swarm::rssi
