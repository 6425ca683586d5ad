// swarm-launch's command line apart from main() (libs/launch/command.hpp): what it refuses before
// anything starts, and the run it prepares from a launch file or from one host's part of a
// manifest.
#include "swarm/launch/command.hpp"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>

#include "support/process.hpp"
#include "support/test_domain.hpp"
#include "swarm/core/error.hpp"

namespace {

using swarm::launch::LaunchCommand;
using swarm::launch::prepare_run;

const std::string kSource = SWARM_SOURCE_DIR;

/// The InputError's message of prepare_run(c), or "" when it prepared a run.
std::string refusal(const LaunchCommand& c) {
  try {
    prepare_run(c);
  } catch (const swarm::InputError& e) {
    return e.what();
  }
  return "";
}

/// Parses `args` as swarm-launch's command line.
LaunchCommand parsed(std::vector<std::string> args) {
  CLI::App app;
  LaunchCommand c;
  swarm::launch::add_launch_options(app, c);
  args.insert(args.begin(), "swarm-launch");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
  return c;
}

TEST(LaunchCommand, NeitherLaunchFileNorManifestIsRefusedNamingBoth) {
  const auto why = refusal(LaunchCommand{});
  EXPECT_NE(why.find("launch_file"), std::string::npos) << why;
  EXPECT_NE(why.find("--manifest"), std::string::npos) << why;
}

TEST(LaunchCommand, AManifestWithoutHostIsRefusedNamingHost) {
  LaunchCommand c;
  c.manifest_file = kSource + "/deploy/lab/three-hosts.json";
  EXPECT_NE(refusal(c).find("--host"), std::string::npos) << refusal(c);
}

TEST(LaunchCommand, ABrokenLaunchFileIsRefusedNamingItBeforeADomainIsClaimed) {
  swarm::test::TempDir dir;
  LaunchCommand c;
  c.file = dir.write("launch.json", R"({"services": [], "world": {"seed": "x"}})");
  // A domain that a claim would take: refused before, so it stays free for the claim below.
  c.domain = swarm::test::test_domain();
  const auto why = refusal(c);
  EXPECT_NE(why.find("launch.json"), std::string::npos) << why;
  c.file = kSource + "/deploy/launch/sim.json";
  EXPECT_EQ(prepare_run(c).options.domain, *c.domain);
}

TEST(LaunchCommand, ALaunchFileRunOnItsOwnClaimedDomainWithTheCommandLinesOverrides) {
  const auto c = parsed({kSource + "/deploy/launch/sim.json", "--seed", "42", "--domain",
                         std::to_string(swarm::test::test_domain()), "--run-id", "cmd-test",
                         "--log-level", "warn", "--dashboard"});
  const auto run = prepare_run(c);
  EXPECT_EQ(run.launch.world.seed, 42u);
  ASSERT_TRUE(run.claim.has_value());
  EXPECT_EQ(run.claim->domain(), swarm::test::test_domain());
  EXPECT_EQ(run.options.domain, swarm::test::test_domain());
  EXPECT_EQ(run.options.run_id, "cmd-test");
  EXPECT_EQ(run.options.log_level, "warn");
  EXPECT_EQ(run.options.dashboard_port, 8080);  // --dashboard without a port
  EXPECT_FALSE(run.options.secured);
  EXPECT_TRUE(run.env.empty());
  // Held while the run lives: a second launcher asking for the same domain is refused.
  LaunchCommand again = c;
  const auto why = refusal(again);
  EXPECT_NE(why.find("--domain"), std::string::npos) << why;
}

TEST(LaunchCommand, OneHostsPartOfAManifestSharesTheLabsDomainAndSetsItsEnvironment) {
  LaunchCommand c;
  c.manifest_file = kSource + "/deploy/lab/three-hosts.json";
  c.host = "pc2";
  c.run_id = "lab-cmd-test";
  c.domain = swarm::test::test_domain();
  const auto run = prepare_run(c);
  EXPECT_FALSE(run.claim.has_value());  // the other hosts are meant to be on it: no claim
  EXPECT_EQ(run.options.domain, *c.domain);
  EXPECT_EQ(run.options.run_id, "lab-cmd-test");
  EXPECT_EQ(run.options.launchers, 3);
  EXPECT_FALSE(run.options.remote_roles.empty());
  ASSERT_FALSE(run.env.empty());
  // Set here already, for every participant this host starts.
  for (const auto& [name, value] : run.env) {
    const char* set = std::getenv(name.c_str());
    EXPECT_TRUE(set != nullptr && set == value) << name;
    // The lab's profile (multicast on the lab network) must not reach a later test's participant.
    unsetenv(name.c_str());
  }
}

TEST(LaunchCommand, TheDomainOptionTakesOnlyDdsDomainIds) {
  EXPECT_THROW(parsed({"x.json", "--domain", "233"}), CLI::ValidationError);
  EXPECT_EQ(parsed({"x.json", "--domain", "232"}).domain, 232);
}

}  // namespace
