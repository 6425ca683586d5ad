// swarm-rssi as a real process: the example configuration runs, bad input is one line + exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "support/process.hpp"

namespace {

using namespace std::chrono_literals;
using swarm::test::ChildProcess;

int run_rssi(const std::vector<std::string>& args, const std::string& log, std::string* err) {
  std::vector<std::string> argv{swarm::test::bin("swarm-rssi")};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv, {"SWARM_DOMAIN=" + std::to_string(swarm::test::test_domain())}, log);
  const int rc = p.wait(20s);
  *err = p.err();
  return rc;
}

TEST(RssiProcess, TheExampleConfigurationRunsAndStopsCleanly) {
  swarm::test::TempDir dir;
  std::string err;
  const int rc =
      run_rssi({"--config", std::string(SWARM_SOURCE_DIR) + "/services/rssi/rssi.example.json",
                "--duration", "1"},
               dir.file("ok"), &err);
  EXPECT_EQ(rc, 0) << err;
  EXPECT_NE(err.find("sampling arrivals of 5 robot(s)"), std::string::npos) << err;
  EXPECT_NE(err.find("stopping: 0 sample(s) and 0 walk reading(s) published"), std::string::npos)
      << err;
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

TEST(RssiProcess, BadXbeeSectionNamesTheKey) {
  swarm::test::TempDir dir;
  std::string err;
  struct Case {
    const char* json;
    const char* key;
  };
  const Case cases[] = {
      {R"({"backend": "xbee"})", "xbee: required"},
      {R"({"backend": "xbee", "xbee": {"serial": {}}})", "xbee.serial.device"},
      {R"({"backend": "xbee", "xbee": {"serial": {"device": "/dev/null", "baud": 1234}}})",
       "xbee.serial.baud"},
      {R"({"backend": "xbee", "xbee": {"serial": {"device": "/dev/null", "api_mode": 3}}})",
       "xbee.serial.api_mode"},
      {R"({"backend": "xbee", "xbee": {"serial": {"device": "/dev/null"}, "rssi": {"source_address": "xyz"}}})",
       "xbee.rssi.source_address"},
      {R"({"backend": "xbee", "xbee": {"serial": {"device": "/dev/null"}, "rssi": {"samples": 0}}})",
       "xbee.rssi.samples"},
      {R"({"backend": "xbee", "xbee": {"serial": {"device": "/dev/null"}, "robots": [{"id": 99, "device": "/dev/null"}]}})",
       "xbee.robots[0].id"},
      {R"({"backend": "xbee", "xbee": {"serial": {"device": "/dev/null"}, "sampels": 3}})",
       "sampels"},
      {R"({"backend": "xbee", "xbee": {"serial": {"device": "/nonexistent/ttyUSB9"}}})",
       "xbee.serial.device"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const auto file = dir.write("x" + std::to_string(i) + ".json", c.json);
    EXPECT_EQ(run_rssi({"--config", file}, dir.file("x" + std::to_string(i++)), &err), 2)
        << c.json << err;
    EXPECT_EQ(err.rfind("swarm-rssi: error: ", 0), 0u) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find(c.key), std::string::npos) << c.json << " -> " << err;
  }
}

}  // namespace
