// Configuration: the example parses, typos and bad values are InputErrors naming the field.
#include "swarm/gateway/config.hpp"

#include <gtest/gtest.h>

#include "swarm/core/error.hpp"
#include "swarm/gateway/backend.hpp"

namespace {

using swarm::ConfigNode;
using swarm::gateway::parse_config;

std::string error_of(const std::string& text) {
  try {
    parse_config(ConfigNode::parse(text, "gw.json"));
  } catch (const swarm::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GatewayConfig, TheExampleParses) {
  const auto c = parse_config(ConfigNode::load_file(std::string(SWARM_SOURCE_DIR) +
                                                    "/services/gateway/gateway.example.json"));
  EXPECT_EQ(c.backend, "sim");
  EXPECT_EQ(c.stale_pose_ms, 300);
  EXPECT_TRUE(c.require_poses);
  EXPECT_EQ(c.world.robots.size(), 5u);
  EXPECT_EQ(c.world.clock.mode, swarm::world::ClockMode::kScaled);
  ASSERT_EQ(c.sim.faults.size(), 1u);
  EXPECT_EQ(c.sim.faults[0].robot_id, 3u);
  EXPECT_EQ(c.sim.faults[0].die_at_iteration, 5u);
  EXPECT_EQ(c.timing.afap_moving_ns, 50'000'000);
  auto backend = swarm::gateway::make_backend(c);
  EXPECT_EQ(backend->robot_ids().size(), 5u);
  EXPECT_TRUE(backend->simulated());
}

TEST(GatewayConfig, DefaultsWithoutAFile) {
  const auto c = swarm::gateway::default_config();
  EXPECT_EQ(c.sim.limits.max_speed_mm_s, 200);
  EXPECT_EQ(c.sim.limits.max_turn_rate_rad_s, 3);
  EXPECT_FALSE(c.sim.limits.ideal);
  EXPECT_EQ(c.ground_truth_rate_hz, 100);
  EXPECT_EQ(c.world.clock.mode, swarm::world::ClockMode::kWall);
  EXPECT_FALSE(c.world.robots.empty());
}

TEST(GatewayConfig, LauncherKeysAreAccepted) {
  const auto c = parse_config(ConfigNode::parse(
      R"({"backend": "sim", "run_id": "r1", "domain": 7, "require_poses": false,
          "sim": {"ideal": true}, "world": {"clock": {"mode": "afap"}}})",
      "gw.json"));
  EXPECT_EQ(c.run_id, "r1");
  EXPECT_EQ(c.domain, 7);
  EXPECT_FALSE(c.require_poses);
  EXPECT_TRUE(c.sim.limits.ideal);
  EXPECT_EQ(c.world.clock.mode, swarm::world::ClockMode::kAfap);
}

TEST(GatewayConfig, BadInputNamesTheField) {
  EXPECT_NE(error_of(R"({"stale_pose_msec": 300})").find("stale_pose_msec"), std::string::npos);
  EXPECT_NE(error_of(R"({"backend": "lego"})").find("backend"), std::string::npos);
  EXPECT_NE(error_of(R"({"sim": {"max_speed_mm_s": -1}})").find("sim.max_speed_mm_s"),
            std::string::npos);
  EXPECT_NE(
      error_of(R"({"sim": {"faults": [{"robot": 42, "die_at_iteration": 1}]}})").find("robot"),
      std::string::npos);
  EXPECT_NE(error_of(R"({"sim": {"faults": [{"robot": 1}]}})").find("die_at_iteration"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"clock_master": {"tick_ms": 0}})").find("clock_master.tick_ms"),
            std::string::npos);
}

}  // namespace

namespace {

const char* kLink = R"("link": {"robots": [{"id": 1, "address": "0013A20040AD1001"}]})";

std::string xbee_config(const std::string& xbee_body, const std::string& extra = "") {
  return std::string(
             R"({"backend": "xbee", "world": {"robots": {"count": 3}, "clock": {"mode": "wall"}})") +
         extra + R"(, "xbee": {)" + xbee_body + "}}";
}

TEST(GatewayConfig, XbeeSectionParsesAndBadKeysAreNamed) {
  const auto c = parse_config(ConfigNode::parse(
      xbee_config(
          std::string(R"("serial": {"device": "/dev/ttyUSB0", "baud": 57600, "api_mode": 2}, )") +
          kLink + R"(, "controller": {"max_speed_mm_s": 100}, "control_rate_hz": 8)"),
      "gw.json"));
  EXPECT_EQ(c.backend, "xbee");
  EXPECT_EQ(c.xbee.serial.baud, 57600u);
  EXPECT_EQ(c.xbee.link.robots.size(), 1u);
  EXPECT_EQ(c.xbee.limits.max_speed_mm_s, 100.0);
  EXPECT_EQ(c.xbee.limits.goal_tolerance_mm, 10.0);
  EXPECT_EQ(c.xbee.control_rate_hz, 8.0);

  const std::string serial = R"("serial": {"device": "/dev/ttyUSB0"}, )";
  EXPECT_NE(error_of(R"({"backend": "xbee", "world": {"clock": {"mode": "wall"}}})")
                .find("xbee: required"),
            std::string::npos);
  EXPECT_NE(error_of(xbee_config(kLink)).find("xbee.serial"), std::string::npos);
  EXPECT_NE(error_of(xbee_config(R"("serial": {"device": "/dev/ttyUSB0", "baud": 1000}, )" +
                                 std::string(kLink)))
                .find("xbee.serial.baud"),
            std::string::npos);
  EXPECT_NE(error_of(xbee_config(serial + R"("link": {"robots": [{"id": 9, "address": "01"}]})"))
                .find("xbee.link.robots[0].id"),
            std::string::npos);
  EXPECT_NE(error_of(xbee_config(serial + R"("link": {"robots": [{"id": 1, "address": "zz"}]})"))
                .find("xbee.link.robots[0].address"),
            std::string::npos);
  EXPECT_NE(error_of(xbee_config(serial + R"("link": {"robots": []})")).find("xbee.link.robots"),
            std::string::npos);
  EXPECT_NE(error_of(xbee_config(serial + kLink + R"(, "controller": {"max_speed_mm_s": 0})"))
                .find("xbee.controller.max_speed_mm_s"),
            std::string::npos);
  EXPECT_NE(error_of(xbee_config(serial + kLink + R"(, "heartbeat_period_s": 2)"))
                .find("xbee.heartbeat_period_s"),
            std::string::npos);
  EXPECT_NE(
      error_of(xbee_config(serial + kLink + R"(, "contrl_rate_hz": 2)")).find("contrl_rate_hz"),
      std::string::npos);
  // Real robots run in real time.
  EXPECT_NE(error_of(R"({"backend": "xbee", "world": {"clock": {"mode": "afap"}}, "xbee": {)" +
                     serial + kLink + "}}")
                .find("world.clock.mode"),
            std::string::npos);
}

TEST(GatewayConfig, AnXbeePortThatCannotBeOpenedNamesTheDevice) {
  const auto c = parse_config(ConfigNode::parse(
      xbee_config(std::string(R"("serial": {"device": "/nonexistent/ttyUSB7"}, )") + kLink),
      "gw.json"));
  try {
    swarm::gateway::make_backend(c);
    FAIL() << "opened a port that does not exist";
  } catch (const swarm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("xbee.serial.device"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/nonexistent/ttyUSB7"), std::string::npos) << e.what();
  }
}

}  // namespace
