// swarm-optimizer as a process: killed with SIGKILL in the middle of a run and started again, it
// continues the same run (from its state file; the fake robots' samples of the interrupted
// iteration wait on the bus), and the run is still swarm-experiment's run 0, bit for bit.
#include "../support/process.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <thread>

#include "fake_robots.hpp"
#include "swarm/experiment/runner.hpp"

namespace swarm::optimizer {
namespace {

using namespace std::chrono_literals;

TEST(OptimizerProcess, KilledAndRestartedContinuesTheSameRunBitIdentically) {
  swarm::test::TempDir dir;
  const int domain = swarm::test::test_domain();
  const std::string run_id = "kill-test";
  const std::string config_file = dir.write("optimizer.json", R"({
    // Table I set 2 on the default world
    "pso": {"variant": "inertia", "w": 3, "v_max": 500},
    "run_id": "kill-test",
    "state_file": "state.json"
  })");
  const auto config = parse_config(ConfigNode::load_file(config_file));
  ASSERT_EQ(config.state_file, dir.file("state.json"));
  const std::vector<std::string> argv{swarm::test::bin("swarm-optimizer"),
                                      "--config",
                                      config_file,
                                      "--domain",
                                      std::to_string(domain),
                                      "--duration",
                                      "60"};

  test::FakeRobots robots(domain, config.world, run_id);
  constexpr std::uint32_t kKillAfter = 5;
  robots.pause_after(kKillAfter);
  swarm::test::ChildProcess first(argv, {}, dir.file("first"));
  ASSERT_TRUE(robots.wait_state(kKillAfter, 30s)) << first.err();
  first.signal(SIGKILL);
  ASSERT_EQ(first.wait(5s), -SIGKILL);
  // The robots carry on with the iteration whose targets were out: their samples wait on the bus.
  robots.resume();
  std::this_thread::sleep_for(200ms);

  swarm::test::ChildProcess second(argv, {}, dir.file("second"));
  const auto final_state = robots.wait_final(40s);
  ASSERT_EQ(second.wait(10s), 0) << second.err();
  ASSERT_TRUE(final_state) << second.err();
  const std::string log = second.err();
  EXPECT_NE(log.find("resuming run \"kill-test\" after iteration 5"), std::string::npos) << log;
  EXPECT_NE(log.find("run over"), std::string::npos) << log;

  experiment::RunWorkspace ws(config.params, *config.world.field, nullptr);
  experiment::RunTrace trace;
  const auto expected = ws.run(pso::run_seed(config.world.seed, 0), &trace);
  EXPECT_EQ(final_state->termination(), swarm::msg::TERMINATION_STALLED);
  EXPECT_EQ(final_state->iteration(), static_cast<std::uint32_t>(expected.iterations));
  EXPECT_EQ(final_state->gbest_dbm(), -expected.gbest_db);
  const auto states = robots.states();
  ASSERT_EQ(states.size(), trace.gbest_db.size());
  for (std::size_t i = 0; i < trace.gbest_db.size(); ++i) {
    const auto& s = states.at(static_cast<std::uint32_t>(i));
    EXPECT_EQ(s.gbest_dbm(), -trace.gbest_db[i]) << "iteration " << i;
    for (std::size_t k = 0; k < 5; ++k) {
      EXPECT_EQ(s.particles()[k].position().x_mm(), trace.paths[k][i].x()) << i << "/" << k;
      EXPECT_EQ(s.particles()[k].position().y_mm(), trace.paths[k][i].y()) << i << "/" << k;
    }
  }
}

TEST(OptimizerProcess, BadConfigIsOneLineAndExitCode2) {
  swarm::test::TempDir dir;
  const std::string config_file =
      dir.write("bad.json", R"({"pso": {"variant": "inertia", "swarm_size": 9}})");
  swarm::test::ChildProcess p({swarm::test::bin("swarm-optimizer"), "--config", config_file}, {},
                              dir.file("bad"));
  ASSERT_EQ(p.wait(10s), 2);
  const std::string err = p.err();
  EXPECT_EQ(err.rfind("swarm-optimizer: error: ", 0), 0u) << err;
  EXPECT_NE(err.find("swarm_size"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

}  // namespace
}  // namespace swarm::optimizer
