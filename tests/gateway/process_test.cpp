// swarm-gateway as a process: bad configuration is one line and exit 2; SIGTERM ends a run cleanly.
#include "support/process.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using namespace std::chrono_literals;
using swarm::test::ChildProcess;
using swarm::test::TempDir;

TEST(GatewayProcess, BadConfigurationIsOneLineAndExit2) {
  TempDir dir;
  const auto config =
      dir.write("gw.json", R"({"sim": {"faults": [{"robot": 42, "die_at_iteration": 1}]}})");
  ChildProcess p({swarm::test::bin("swarm-gateway"), "--config", config}, {}, dir.file("bad"));
  ASSERT_EQ(p.wait(20s), 2);
  const std::string err = p.err();
  EXPECT_EQ(err.rfind("swarm-gateway: error: ", 0), 0u) << err;
  EXPECT_NE(err.find("sim.faults[0].robot"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST(GatewayProcess, RunsAfapUntilSigtermAndSaysHowFarTheClockGot) {
  TempDir dir;
  const auto config =
      dir.write("gw.json", R"({"require_poses": false, "world": {"clock": {"mode": "afap"}}})");
  ChildProcess p({swarm::test::bin("swarm-gateway"), "--config", config},
                 {"SWARM_DOMAIN=" + std::to_string(swarm::test::test_domain())}, dir.file("run"));
  std::this_thread::sleep_for(1500ms);
  p.signal(SIGTERM);
  ASSERT_EQ(p.wait(20s), 0) << p.err();
  const std::string err = p.err();
  EXPECT_NE(err.find("clock afap"), std::string::npos) << err;
  // Idle afap: 100 ms of sim time per ~2 ms of wall, so well over 5 s of sim time in 1.5 s.
  const auto at = err.find("stopping at sim time ");
  ASSERT_NE(at, std::string::npos) << err;
  EXPECT_GT(std::stod(err.substr(at + 21)), 5.0) << err;
}

}  // namespace
