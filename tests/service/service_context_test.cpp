// ServiceContext: what every DDS service holds before its own endpoints, built from the common
// options and the configuration's domain and run id (the command line wins), on a DDS domain of
// this test's own.
#include "swarm/service/service_context.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>

#include "support/test_domain.hpp"
#include "swarm/dds/endpoints.hpp"

namespace {

using swarm::service::CommonOptions;
using swarm::service::ServiceContext;

CommonOptions options_on_test_domain() {
  CommonOptions o;
  o.domain = swarm::test::test_domain();
  return o;
}

TEST(ServiceContext, TheCommandLineWinsOverTheConfigurationAndNamesFollowTheRole) {
  CommonOptions o = options_on_test_domain();
  o.run_id = "cli-run";
  const ServiceContext context(o, 0, "config-run", std::nullopt, "probe", "sim");
  EXPECT_EQ(context.participant_options.domain_id, swarm::test::test_domain());
  EXPECT_EQ(context.participant.domain_id(), swarm::test::test_domain());
  EXPECT_EQ(context.participant_options.name, "swarm-probe");
  EXPECT_EQ(context.run_id, "cli-run");
  EXPECT_EQ(context.clock, nullptr) << "no clock settings: no clock (and no clock reader)";
  EXPECT_FALSE(context.stop.requested());
}

TEST(ServiceContext, TheConfiguredRunIdAndTheRunsClock) {
  const ServiceContext context(options_on_test_domain(), 0, "config-run",
                               swarm::world::ClockSettings{}, "probe", "");
  EXPECT_EQ(context.run_id, "config-run");
  ASSERT_NE(context.clock, nullptr);
  const auto wall = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::system_clock::now().time_since_epoch())
                        .count();
  EXPECT_TRUE(context.clock->running());
  EXPECT_NEAR(static_cast<double>(context.clock->now_ns()), static_cast<double>(wall), 1e9)
      << "the world's default clock is the wall clock";
}

TEST(ServiceContext, HealthIsPublishedUnderTheRoleWithItsBackendAndRunId) {
  ServiceContext context(options_on_test_domain(), 0, "health-run", std::nullopt, "probe", "vicon");
  std::atomic<bool> seen{false};
  swarm::dds::Reader<swarm::msg::ServiceHealth> reader(
      context.participant, swarm::dds::topics::kHealth,
      [&](const swarm::msg::ServiceHealth& h, const eprosima::fastdds::dds::SampleInfo&) {
        if (h.service() == "probe" && h.backend() == "vicon" &&
            h.header().run_id() == "health-run" && h.message() == "probing") {
          seen = true;
        }
      });
  context.health.set(swarm::service::HealthLevel::kOk, "probing");  // transient local: kept
  EXPECT_TRUE(swarm::dds::wait_until([&] { return seen.load(); }, std::chrono::seconds(10)));
}

}  // namespace
