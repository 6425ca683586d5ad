// The one shape of a service program: service_main reads the command line and the configuration,
// constructs the service and runs it; --help exits 0, bad input exits 2 naming the file and
// field, a failure while running exits 1.
#include "swarm/service/service_main.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct EchoConfig {
  int rate = 5;
  bool fail = false;
};

EchoConfig parse_echo(const swarm::ConfigNode& root) {
  EchoConfig c;
  c.rate = static_cast<int>(root.integer("rate", 5, 1, 100));
  c.fail = root.boolean("fail", false);
  return c;
}

// What the test service saw, for the assertions.
EchoConfig g_ran_with;
int g_runs = 0;

class EchoService {
 public:
  EchoService(const EchoConfig& config, const swarm::service::CommonOptions& options)
      : config_(config) {
    EXPECT_EQ(options.log_level, "warn");
  }
  int run() {
    if (config_.fail) throw std::runtime_error("the device went away");
    g_ran_with = config_;
    ++g_runs;
    return 0;
  }
  void stop() {}

 private:
  EchoConfig config_;
};

const swarm::service::ServiceProgram<EchoConfig> kProgram{
    "swarm-echo", "echo", "swarm-echo: a service of the test, which runs once.",
    [] { return EchoConfig{}; }, parse_echo};

int run_main(std::vector<std::string> args) {
  args.insert(args.begin(), "swarm-echo");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return swarm::service::service_main<EchoConfig, EchoService>(static_cast<int>(argv.size()),
                                                               argv.data(), kProgram);
}

std::string write_config(const std::string& name, const std::string& text) {
  const auto path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(ServiceMain, RunsTheServiceWithTheConfigurationFile) {
  g_runs = 0;
  const auto file = write_config("echo-good.json", R"({"rate": 42})");
  EXPECT_EQ(run_main({"--config", file, "--log-level", "warn"}), 0);
  EXPECT_EQ(g_runs, 1);
  EXPECT_EQ(g_ran_with.rate, 42);
}

TEST(ServiceMain, WithoutAConfigurationTheDefaultsRun) {
  g_runs = 0;
  EXPECT_EQ(run_main({"--log-level", "warn"}), 0);
  EXPECT_EQ(g_runs, 1);
  EXPECT_EQ(g_ran_with.rate, 5);
}

TEST(ServiceMain, HelpTellsTheDescriptionAndTheCommonOptions) {
  testing::internal::CaptureStdout();
  EXPECT_EQ(run_main({"--help"}), 0);
  const auto out = testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("a service of the test, which runs once"), std::string::npos) << out;
  EXPECT_NE(out.find("--config"), std::string::npos) << out;
  EXPECT_NE(out.find("--duration"), std::string::npos) << out;
}

TEST(ServiceMain, AValueOutOfRangeExitsTwoNamingTheFileAndField) {
  g_runs = 0;
  const auto file = write_config("echo-bad.json", R"({"rate": 1000})");
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_main({"--config", file, "--log-level", "warn"}), 2);
  const auto err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("swarm-echo"), std::string::npos) << err;
  EXPECT_NE(err.find("echo-bad.json"), std::string::npos) << err;
  EXPECT_NE(err.find("rate"), std::string::npos) << err;
  EXPECT_EQ(g_runs, 0);
}

TEST(ServiceMain, AFailureWhileRunningExitsOne) {
  const auto file = write_config("echo-fail.json", R"({"fail": true})");
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_main({"--config", file, "--log-level", "warn"}), 1);
  const auto err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("the device went away"), std::string::npos) << err;
}

}  // namespace
