// Bad input at the edge of every program: one line naming the problem, exit code 2, no core dump,
// nothing half-created (no recording file, no shared-memory segments).
#include <dirent.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "support/process.hpp"

namespace {

using namespace std::chrono_literals;
using swarm::test::bin;
using swarm::test::ChildProcess;

std::set<std::string> shm_entries() {
  std::set<std::string> names;
  if (DIR* d = opendir("/dev/shm")) {
    while (dirent* e = readdir(d)) names.insert(e->d_name);
    closedir(d);
  }
  return names;
}

struct Case {
  std::string name;
  std::string program;
  std::string config_text;  // "" = no file written; the args name what they need
  std::vector<std::string> args;
  std::string expected_in_error;
};

// Shown instead of a byte dump when a case fails.
void PrintTo(const Case& c, std::ostream* os) { *os << c.program << " " << c.name; }

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, OneLineErrorExitTwoNothingLeftBehind) {
  const Case& c = GetParam();
  swarm::test::TempDir dir;
  std::vector<std::string> argv{bin(c.program)};
  if (c.program == "swarm-launch") {
    // The launch file is the argument; its output folder must not be created.
    std::string text = c.config_text;
    text.replace(text.find("@OUT"), 4, dir.file("out"));
    argv.push_back(dir.write("launch.json", text));
  } else if (!c.config_text.empty()) {
    argv.push_back("--config");
    argv.push_back(dir.write("config.json", c.config_text));
  }
  for (const auto& a : c.args) argv.push_back(a == "@DIR" ? dir.path() : a);
  const auto db = dir.file("out.sqlite");
  if (c.program == "swarm-recorder") {
    argv.push_back("--output");
    argv.push_back(db);
  }
  const auto shm_before = shm_entries();
  ChildProcess p(argv, {"SWARM_DOMAIN=" + std::to_string(swarm::test::test_domain())},
                 dir.file("p"));
  ASSERT_EQ(p.wait(10s), 2) << p.err();
  const std::string err = p.err();
  EXPECT_NE(err.find(c.expected_in_error), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "exactly one line: " << err;
  EXPECT_EQ(err.rfind(c.program + ": error: ", 0), 0u) << err;
  EXPECT_FALSE(std::ifstream(db).good()) << "a recording was left behind";
  EXPECT_FALSE(std::filesystem::exists(dir.file("out"))) << "a run folder was left behind";
  for (const auto& name : shm_entries()) {
    if (!shm_before.count(name)) {
      // Another process of this machine may have created segments meanwhile; ours carry our pid.
      EXPECT_EQ(name.find(std::to_string(p.pid())), std::string::npos) << name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Programs, BadInput,
    ::testing::Values(
        Case{"UnknownBackend",
             "swarm-localization",
             R"({"backend": "gps"})",
             {},
             "backend: unknown backend (known: sim, vicon) (got \"gps\")"},
        Case{"NegativeRate",
             "swarm-localization",
             R"({"rate_hz": -5})",
             {},
             "rate_hz: must be in [0.1, 1000] (got -5)"},
        Case{"InvalidJson", "swarm-localization", "{\"rate_hz\": 5,", {}, "invalid JSON"},
        Case{"UnknownField", "swarm-localization", R"({"rate": 5})", {}, "rate: unknown field"},
        Case{"BadRobotPosition",
             "swarm-localization",
             R"({"sim": {"robots": [{"id": 1, "x_mm": 9000, "y_mm": 10}]}})",
             {},
             "sim.robots[0].x_mm: must be in [0, 5000] (got 9000)"},
        Case{"MissingConfig",
             "swarm-localization",
             "",
             {"--config", "/nonexistent/loc.json"},
             "/nonexistent/loc.json: configuration file does not exist"},
        Case{
            "ConfigIsADirectory", "swarm-localization", "", {"--config", "@DIR"}, "is a directory"},
        Case{"UnknownFlag", "swarm-localization", "", {"--bogus"}, "--bogus"},
        Case{"NegativeDuration", "swarm-localization", "", {"--duration", "-1"}, "--duration"},
        Case{"RecorderUnknownTopic",
             "swarm-recorder",
             R"({"topics": ["nope"]})",
             {},
             "topics[0]: unknown topic"},
        Case{"RecorderBadBatch",
             "swarm-recorder",
             R"({"batch_ms": 0})",
             {},
             "batch_ms: must be in [1, 10000] (got 0)"},
        Case{"RecorderUnknownFormat",
             "swarm-recorder",
             "",
             {"--format", "xml"},
             "--format: must be sqlite, mcap or both (got xml)"},
        Case{"RecorderUnknownFormatInConfig",
             "swarm-recorder",
             R"({"format": "xml"})",
             {},
             "format: must be sqlite, mcap or both (got xml)"},
        Case{"RecorderNegativeClockRate",
             "swarm-recorder",
             "",
             {"--clock-hz", "-1"},
             "--clock-hz: must be >= 0"},
        Case{
            "LaunchRowCannotHoldTheRobots",
            "swarm-launch",
            R"({"output_dir": "@OUT", "world": {"robots": {"count": 40}}, "services": [{"role": "planner"}]})",
            {},
            "launch.json: world.robots.count: a row of 40 robots of radius 80 mm does not fit"},
        Case{"LaunchGridCannotHoldTheRobots",
             "swarm-launch",
             R"({"output_dir": "@OUT", "world": {"robots": {"count": 30, "start": "grid",
                 "start_area": {"min_mm": [0, 0], "max_mm": [1000, 1000]}}}, "services": [{"role": "planner"}]})",
             {},
             "launch.json: world.robots.count: a grid of spacing 180 mm (2R + gap_mm) holds at "
             "most 25 robots"},
        Case{
            "LaunchListedStartsTooClose",
            "swarm-launch",
            R"({"output_dir": "@OUT", "world": {"robots": {"start": [{"id": 1, "x_mm": 100, "y_mm": 100},
                 {"id": 2, "x_mm": 200, "y_mm": 100}]}}, "services": [{"role": "planner"}]})",
            {},
            "launch.json: world.robots: robots 1 and 2 start closer than 2 radii"},
        Case{
            "LaunchTooManyRobots",
            "swarm-launch",
            R"({"output_dir": "@OUT", "world": {"robots": {"count": 2000, "start": "grid"}}, "services": [{"role": "planner"}]})",
            {},
            "launch.json: world.robots.count: must be in [1, 1024] (got 2000)"},
        Case{
            "LaunchNoRobots",
            "swarm-launch",
            R"({"output_dir": "@OUT", "world": {"robots": {"count": 0}}, "services": [{"role": "planner"}]})",
            {},
            "launch.json: world.robots.count: must be in [1, 1024] (got 0)"},
        Case{
            "LaunchArenaSmallerThanTheField",
            "swarm-launch",
            R"({"output_dir": "@OUT", "world": {"arena": {"min_mm": [0, 0], "max_mm": [4000, 5000]}}, "services": [{"role": "planner"}]})",
            {},
            "launch.json: world.arena: is smaller than the field, whose bounds are [0, 0] to "
            "[5000, 5000] mm"},
        Case{
            "LaunchGridGapNotPositive",
            "swarm-launch",
            R"({"output_dir": "@OUT", "world": {"robots": {"start": "grid", "gap_mm": -5}}, "services": [{"role": "planner"}]})",
            {},
            "launch.json: world.robots.gap_mm: must be positive (the grid's spacing is 2R + "
            "gap_mm) (got -5)"},
        Case{
            "LaunchBarrierMarginNotPositive",
            "swarm-launch",
            R"({"output_dir": "@OUT", "services": [{"role": "recorder"}, {"role": "optimizer", "config": {"barrier_timeout_s": 0}}]})",
            {},
            "launch.json: services[1].config.barrier_timeout_s: must be in [0.001, 86400] (got 0)"},
        Case{"MonitorUnknownTopic", "swarm-monitor", "", {"echo", "nope"}, "unknown topic"},
        Case{"MonitorNoSubcommand", "swarm-monitor", "", {}, "subcommand"}),
    [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

TEST(BadInput, RecorderNeverOverwritesAnExistingRecording) {
  swarm::test::TempDir dir;
  const auto db = dir.write("exists.sqlite", "precious");
  ChildProcess p({bin("swarm-recorder"), "--output", db, "--duration", "1"},
                 {"SWARM_DOMAIN=" + std::to_string(swarm::test::test_domain())}, dir.file("p"));
  ASSERT_EQ(p.wait(10s), 2) << p.err();
  EXPECT_NE(p.err().find("already exists"), std::string::npos) << p.err();
  EXPECT_EQ(swarm::test::read_file(db), "precious");
}

TEST(BadInput, HelpTellsTheTruthAndExitsZero) {
  swarm::test::TempDir dir;
  for (const std::string program : {"swarm-localization", "swarm-recorder", "swarm-monitor"}) {
    ChildProcess p({bin(program), "--help"}, {}, dir.file(program));
    ASSERT_EQ(p.wait(10s), 0) << program;
    const std::string out = p.out();
    EXPECT_NE(out.find("--duration"), std::string::npos) << program;
    EXPECT_NE(out.find("--config"), std::string::npos) << program;
  }
}

}  // namespace
