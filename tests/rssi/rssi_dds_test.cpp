// swarm-rssi over DDS, in process, on a domain of its own: ROBOT_ARRIVED in, an RssiSample out.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "../support/test_domain.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/rssi/service.hpp"

namespace swarm::rssi {
namespace {

using swarm::test::test_domain;

using namespace std::chrono_literals;

swarm::dds::ParticipantOptions participant_options() {
  swarm::dds::ParticipantOptions o;
  o.domain_id = test_domain();
  o.name = "rssi-test";
  return o;
}

swarm::msg::RobotStatus status(std::uint32_t robot, std::uint32_t iteration, double x, double y,
                               swarm::msg::RobotState state = swarm::msg::ROBOT_ARRIVED) {
  swarm::msg::RobotStatus s;
  s.header().run_id("rssi-dds-test");
  s.robot_id(robot);
  s.iteration(iteration);
  s.state(state);
  s.position().x_mm(x);
  s.position().y_mm(y);
  s.backend("sim");
  return s;
}

TEST(RssiDds, ArrivalInSampleOutWithTheFieldValueThere) {
  swarm::dds::Participant participant(participant_options());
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
  auto count = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return samples.size();
  };

  // Published before the service starts: transient local, so it still gets it.
  status_writer.write(status(2, 0, 2500.0, 2500.0));

  RssiServiceConfig config = default_config();
  swarm::service::CommonOptions options;
  options.domain = test_domain();
  options.duration_s = 3.5;
  options.run_id = "rssi-dds-test";
  SamplingSummary summary;
  std::thread service([&] { summary = RssiService(config, options).run(); });

  ASSERT_TRUE(swarm::dds::wait_until([&] { return count() >= 1; }, 3000ms));
  {
    std::lock_guard<std::mutex> lock(mutex);
    const auto& s = samples.front();
    EXPECT_EQ(s.robot_id(), 2u);
    EXPECT_EQ(s.iteration(), 0u);
    EXPECT_NEAR(s.rssi_dbm(), -28.0, 1e-9);  // the default map's source
    EXPECT_EQ(s.position().x_mm(), 2500.0);
    EXPECT_EQ(s.sample_count(), 1);
    EXPECT_EQ(s.source().to_string(), "sim");
    EXPECT_EQ(s.header().run_id().to_string(), "rssi-dds-test");
  }
  // Not sampled: the same arrival again, a moving robot, a robot not in the world, a NaN position.
  status_writer.write(status(2, 0, 2500.0, 2500.0));
  status_writer.write(status(3, 1, 1000.0, 1000.0, swarm::msg::ROBOT_MOVING));
  status_writer.write(status(42, 1, 1000.0, 1000.0));
  status_writer.write(status(4, 1, NAN, 1000.0));
  // Sampled: robot 2's next arrival, at its executed position.
  status_writer.write(status(2, 1, 1200.0, 3400.0));
  ASSERT_TRUE(swarm::dds::wait_until([&] { return count() >= 2; }, 2000ms));
  std::this_thread::sleep_for(300ms);  // anything wrongly sampled would have come by now
  service.join();
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(samples[1].robot_id(), 2u);
  EXPECT_EQ(samples[1].iteration(), 1u);
  EXPECT_EQ(samples[1].rssi_dbm(), config.world.field->rssi_dbm({1200.0, 3400.0}));
  EXPECT_EQ(summary.samples, 2u);
  EXPECT_EQ(summary.rejected, 2u);
}

TEST(RssiDds, ARestartedServiceSkipsArrivalsItAlreadySampled) {
  swarm::dds::Participant participant(participant_options());
  swarm::dds::Writer<swarm::msg::RobotStatus> status_writer(participant,
                                                            swarm::dds::topics::kRobotStatus);
  // The previous instance's sample of robot 1, iteration 5, still on the topic (transient local).
  swarm::dds::Writer<swarm::msg::RssiSample> previous(participant, swarm::dds::topics::kRssi);
  swarm::msg::RssiSample old;
  old.robot_id(1);
  old.iteration(5);
  old.rssi_dbm(-40.0);
  previous.write(old);
  status_writer.write(status(1, 5, 2000.0, 2000.0));
  status_writer.write(status(2, 5, 3000.0, 2000.0));

  swarm::service::CommonOptions options;
  options.domain = test_domain();
  options.duration_s = 2.0;
  SamplingSummary summary;
  std::thread service([&] { summary = RssiService(default_config(), options).run(); });
  service.join();
  EXPECT_EQ(summary.samples, 1u);  // robot 2 only
}

}  // namespace
}  // namespace swarm::rssi
