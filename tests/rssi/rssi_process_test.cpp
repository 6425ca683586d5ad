// swarm-rssi as a real process: the example configuration runs, bad input is one line + exit 2.
#include <chrono>

#include <gtest/gtest.h>

#include "support/process.hpp"

namespace {

using namespace std::chrono_literals;
using swarm::test::ChildProcess;

int run_rssi(const std::vector<std::string>& args, const std::string& log, std::string* err) {
  std::vector<std::string> argv{swarm::test::bin("swarm-rssi")};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv, {"SWARM_DOMAIN=" + std::to_string(swarm::test::own_domain(60))}, log);
  const int rc = p.wait(20s);
  *err = p.err();
  return rc;
}

TEST(RssiProcess, TheExampleConfigurationRunsAndStopsCleanly) {
  swarm::test::TempDir dir;
  std::string err;
  const int rc = run_rssi({"--config", std::string(SWARM_SOURCE_DIR) + "/services/rssi/rssi.example.json",
                           "--duration", "1"}, dir.file("ok"), &err);
  EXPECT_EQ(rc, 0) << err;
  EXPECT_NE(err.find("sampling arrivals of 5 robot(s)"), std::string::npos) << err;
  EXPECT_NE(err.find("stopping: 0 sample(s) published"), std::string::npos) << err;
}

TEST(RssiProcess, BadConfigurationIsOneLineAndExitCode2) {
  swarm::test::TempDir dir;
  std::string err;
  const auto bad = dir.write("bad.json", R"({"samples": 0})");
  EXPECT_EQ(run_rssi({"--config", bad}, dir.file("bad"), &err), 2);
  EXPECT_EQ(err, "swarm-rssi: error: " + bad + ": samples: must be in [1, 1000] (got 0)\n") << err;
  const auto backend = dir.write("backend.json", R"({"backend": "xbee"})");
  EXPECT_EQ(run_rssi({"--config", backend}, dir.file("backend"), &err), 2);
  EXPECT_NE(err.find("backend"), std::string::npos) << err;
}

}  // namespace
