// swarm-planner as a real process: the example configuration runs, bad input is one line + exit 2.
#include <gtest/gtest.h>

#include <chrono>

#include "support/process.hpp"

namespace {

using namespace std::chrono_literals;
using swarm::test::ChildProcess;

int run_planner(const std::vector<std::string>& args, const std::string& log, std::string* err) {
  std::vector<std::string> argv{swarm::test::bin("swarm-planner")};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv, {"SWARM_DOMAIN=" + std::to_string(swarm::test::test_domain())}, log);
  const int rc = p.wait(20s);
  *err = p.err();
  return rc;
}

TEST(PlannerProcess, TheExampleConfigurationRunsAndStopsCleanly) {
  swarm::test::TempDir dir;
  std::string err;
  const int rc = run_planner(
      {"--config", std::string(SWARM_SOURCE_DIR) + "/services/planner/planner.example.json",
       "--duration", "1"},
      dir.file("ok"), &err);
  EXPECT_EQ(rc, 0) << err;
  EXPECT_NE(err.find("planning with strategy1 for 5 robot(s) among 7 obstacle(s)"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("stopping: 0 plan(s) published"), std::string::npos) << err;
}

TEST(PlannerProcess, BadConfigurationIsOneLineAndExitCode2) {
  swarm::test::TempDir dir;
  std::string err;
  const auto bad = dir.write("bad.json", R"({"strategy": "bug2"})");
  EXPECT_EQ(run_planner({"--config", bad}, dir.file("bad"), &err), 2);
  EXPECT_EQ(err, "swarm-planner: error: " + bad +
                     ": strategy: must be one of: none, strategy1, strategy2 (got \"bug2\")\n")
      << err;
}

}  // namespace
