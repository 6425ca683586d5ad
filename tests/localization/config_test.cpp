// swarm-localization configuration: the vicon section on top of parse_vicon_config, the backend
// list, and the errors naming file, field and value.
#include "swarm/core/config.hpp"

#include <gtest/gtest.h>

#include <string>

#include "swarm/core/error.hpp"
#include "swarm/localization/config.hpp"

namespace swarm::localization {
namespace {

LocalizationConfig parse(const std::string& text) {
  return parse_config(swarm::ConfigNode::parse(text, "loc.json"));
}

// The message of the InputError that parsing `text` throws ("" if none is thrown).
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const swarm::InputError& e) {
    return e.what();
  }
  return "";
}

const char* kThreeRobots =
    R"("robots": [{"id": 1, "object": "robot1"}, {"id": 2, "object": "robot2"},
                                        {"id": 3, "object": "robot3"}])";

TEST(LocalizationConfig, KnownBackendsAreSimAndVicon) {
  EXPECT_EQ(known_backends(), (std::vector<std::string>{"sim", "vicon"}));
}

TEST(LocalizationConfig, UnknownBackendListsBothBackends) {
  EXPECT_EQ(error_of(R"({"backend": "gps"})"),
            "loc.json: backend: unknown backend (known: sim, vicon) (got \"gps\")");
}

TEST(LocalizationConfig, ViconSectionWithDefaults) {
  const auto c = parse(std::string(R"({"backend": "vicon", "vicon": {)") + kThreeRobots + "}}");
  EXPECT_EQ(c.backend, "vicon");
  ASSERT_TRUE(c.vicon.configured);
  const auto& d = c.vicon.device;
  EXPECT_EQ(d.bind_address, "127.0.0.1");  // the service's default, not the library's 0.0.0.0
  EXPECT_EQ(d.port, 51001);
  ASSERT_EQ(d.robots.size(), 3u);
  EXPECT_EQ(d.robots[2].robot_id, 3);
  EXPECT_EQ(d.robots[2].object_name, "robot3");
  EXPECT_DOUBLE_EQ(d.min_rate_hz, 50.0);
  EXPECT_DOUBLE_EQ(d.max_rate_hz, 150.0);
  EXPECT_DOUBLE_EQ(d.max_age_s, 0.2);
}

TEST(LocalizationConfig, ViconSectionEveryKey) {
  const auto c = parse(R"({"backend": "vicon", "rate_hz": 5, "vicon": {
      "bind_address": "0.0.0.0", "port": 40000, "frame_rate_hz": 200, "tracker_latency_s": 0.004,
      "rate_band_hz": [150, 250], "rate_window_s": 2, "check_period_s": 0.02,
      "robots": [{"id": 7, "object": "bot-a"}],
      "stale": {"max_frame_gap": 3, "repeat_frames": 4, "missing_frames": 6, "max_age_s": 0.5}}})");
  const auto& d = c.vicon.device;
  EXPECT_DOUBLE_EQ(c.rate_hz, 5.0);
  EXPECT_EQ(d.bind_address, "0.0.0.0");
  EXPECT_EQ(d.port, 40000);
  EXPECT_DOUBLE_EQ(d.frame_rate_hz, 200.0);
  EXPECT_DOUBLE_EQ(d.tracker_latency_s, 0.004);
  EXPECT_DOUBLE_EQ(d.min_rate_hz, 150.0);
  EXPECT_DOUBLE_EQ(d.max_rate_hz, 250.0);
  EXPECT_DOUBLE_EQ(d.rate_window_s, 2.0);
  EXPECT_DOUBLE_EQ(d.check_period_s, 0.02);
  EXPECT_EQ(d.max_frame_gap, 3u);
  EXPECT_EQ(d.repeat_frames, 4u);
  EXPECT_EQ(d.missing_frames, 6u);
  EXPECT_DOUBLE_EQ(d.max_age_s, 0.5);
}

TEST(LocalizationConfig, ViconBackendNeedsItsSection) {
  EXPECT_NE(error_of(R"({"backend": "vicon"})").find("loc.json: vicon: is required with backend"),
            std::string::npos);
}

TEST(LocalizationConfig, SimBackendAcceptsAndChecksAViconSection) {
  EXPECT_EQ(parse(std::string(R"({"vicon": {)") + kThreeRobots + "}}").backend, "sim");
  EXPECT_NE(error_of(R"({"vicon": {"robots": [{"id": 1, "object": "r"}], "prot": 1}})")
                .find("vicon.prot: unknown field"),
            std::string::npos);
}

TEST(LocalizationConfig, ViconErrorsNameFileFieldAndValue) {
  struct Case {
    std::string section, expected;
  };
  const std::vector<Case> cases{
      {R"({"port": 70000, "robots": [{"id": 1, "object": "r"}]})",
       "loc.json: vicon.port: must be in [0, 65535] (got 70000)"},
      {R"({"bind_address": "lab-pc", "robots": [{"id": 1, "object": "r"}]})",
       "loc.json: vicon.bind_address: must be an IPv4 or IPv6 address (got \"lab-pc\")"},
      {R"({"robots": []})", "loc.json: vicon.robots: must map at least one Vicon object"},
      {R"({})", "loc.json: vicon.robots: is required"},
      {R"({"robots": [{"id": 0, "object": "r"}]})",
       "loc.json: vicon.robots[0].id: robot ids start at 1 (got 0)"},
      {R"({"robots": [{"id": 1, "object": "a"}, {"id": 1, "object": "b"}]})",
       "loc.json: vicon: robots[1].id: duplicate robot id (got 1)"},
      {R"({"robots": [{"id": 1, "object": "a"}, {"id": 2, "object": "a"}]})",
       "robots[1].object: duplicate object name"},
      {R"({"robots": [{"id": 1, "object": "r"}], "rate_band_hz": [150, 50]})",
       "vicon.rate_band_hz: must be [min_hz, max_hz]"},
      {R"({"robots": [{"id": 1, "object": "r"}], "stale": {"max_age": 1}})",
       "vicon.stale.max_age: unknown field"},
      {R"({"robots": [{"id": 1, "object": "r", "name": "x"}]})",
       "vicon.robots[0].name: unknown field"},
  };
  for (const auto& c : cases) {
    const std::string err = error_of(R"({"backend": "vicon", "vicon": )" + c.section + "}");
    EXPECT_NE(err.find(c.expected), std::string::npos) << c.section << "\n  got: " << err;
  }
}

TEST(LocalizationConfig, WithAWorldTheViconMapMustCoverExactlyTheWorldRobots) {
  const std::string world = R"("world": {"robots": {"count": 3}})";
  const auto ok = parse("{" + world + R"(, "backend": "vicon", "vicon": {)" + kThreeRobots + "}}");
  EXPECT_EQ(ok.vicon.device.robots.size(), 3u);
  EXPECT_NE(error_of("{" + world + R"(, "backend": "vicon", "vicon": {"robots": [
                {"id": 1, "object": "robot1"}, {"id": 2, "object": "robot2"}]}})")
                .find("vicon.robots: world robot 3 has no Vicon object"),
            std::string::npos);
  EXPECT_NE(error_of("{" + world + R"(, "backend": "vicon", "vicon": {"robots": [
                {"id": 1, "object": "robot1"}, {"id": 2, "object": "robot2"},
                {"id": 3, "object": "robot3"}, {"id": 9, "object": "robot9"}]}})")
                .find("vicon.robots[3].id: is not a robot of the world (got 9)"),
            std::string::npos);
}

}  // namespace
}  // namespace swarm::localization

namespace swarm::localization {
namespace {

const char* kWorld3 = R"("world": {"robots": {"count": 3}, "clock": {"mode": "wall"}})";

TEST(LocalizationConfig, AMixedSwarmLeavesItsSimulatedRobotsUntracked) {
  const auto c = parse(
      std::string(R"({"backend": "vicon", )") + kWorld3 +
      R"(, "untracked_robots": [3], "vicon": {"robots": [{"id": 1, "object": "a"}, {"id": 2, "object": "b"}]}})");
  EXPECT_EQ(c.untracked_robots, std::vector<std::uint32_t>{3});
  EXPECT_EQ(c.vicon.device.robots.size(), 2u);
  // Without untracked_robots the same mapping misses robot 3, and the error says what to do.
  EXPECT_NE(
      error_of(std::string(R"({"backend": "vicon", )") + kWorld3 +
               R"(, "vicon": {"robots": [{"id": 1, "object": "a"}, {"id": 2, "object": "b"}]}})")
          .find("untracked_robots"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          std::string(R"({"backend": "vicon", )") + kWorld3 +
          R"(, "untracked_robots": [2, 3], "vicon": {"robots": [{"id": 1, "object": "a"}, {"id": 2, "object": "b"}]}})")
          .find("vicon.robots[1].id: is listed in untracked_robots"),
      std::string::npos);
  EXPECT_NE(
      error_of(std::string(R"({"backend": "vicon", )") + kWorld3 +
               R"(, "untracked_robots": [9], "vicon": {"robots": [{"id": 1, "object": "a"}]}})")
          .find("untracked_robots"),
      std::string::npos);
  EXPECT_NE(
      error_of(std::string(R"({"backend": "sim", )") + kWorld3 + R"(, "untracked_robots": [3]})")
          .find("only the vicon backend"),
      std::string::npos);
}

TEST(LocalizationConfig, TheSimBackendStampsWithTheWorldsClock) {
  EXPECT_EQ(
      parse(R"({"world": {"robots": {"count": 3}, "clock": {"mode": "afap"}}})").sim.clock.mode,
      swarm::world::ClockMode::kAfap);
  EXPECT_EQ(parse(std::string("{") + kWorld3 + "}").sim.clock.mode, swarm::world::ClockMode::kWall);
  EXPECT_EQ(parse("{}").sim.clock.mode, swarm::world::ClockMode::kWall);  // no world: wall time
}

}  // namespace
}  // namespace swarm::localization
