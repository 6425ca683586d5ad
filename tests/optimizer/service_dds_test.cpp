// swarm-optimizer's service object in process over DDS, on a domain of this test's own, closed by
// a fake robot+rssi loop: the run must be swarm-experiment's run 0 of the same seed, bit for bit.
#include <gtest/gtest.h>

#include <thread>

#include "../support/process.hpp"
#include "fake_robots.hpp"
#include "swarm/experiment/runner.hpp"
#include "swarm/optimizer/service.hpp"

namespace swarm::optimizer {
namespace {

using namespace std::chrono_literals;

TEST(OptimizerService, IdealClosedLoopOverDdsEqualsExperimentRunZero) {
  const int domain = swarm::test::test_domain();
  const auto config = test::set2_config();
  swarm::service::CommonOptions options;
  options.domain = domain;
  options.run_id = "dds-closed-loop";
  options.duration_s = 60.0;  // a hung test ends

  test::FakeRobots robots(domain, config.world, options.run_id);
  OptimizerService service(config, options);
  OptimizerSummary summary;
  std::thread optimizer([&] { summary = service.run(); });
  const auto final_state = robots.wait_final(50s);
  optimizer.join();  // exit_when_done: returns by itself shortly after the final state
  ASSERT_TRUE(final_state) << "no final swarm state";

  experiment::RunWorkspace ws(config.params, *config.world.field, nullptr);
  experiment::RunTrace trace;
  const experiment::RunResult expected = ws.run(pso::run_seed(config.world.seed, 0), &trace);

  EXPECT_TRUE(summary.finished);
  EXPECT_FALSE(summary.resumed);
  EXPECT_EQ(summary.rejected, 0u);
  EXPECT_EQ(summary.termination, swarm::msg::TERMINATION_STALLED);
  EXPECT_EQ(final_state->termination(), swarm::msg::TERMINATION_STALLED);
  EXPECT_EQ(final_state->iteration(), static_cast<std::uint32_t>(expected.iterations));
  EXPECT_EQ(final_state->gbest_dbm(), -expected.gbest_db);
  EXPECT_EQ(final_state->gbest().x_mm(), expected.gbest_mm.x());
  EXPECT_EQ(final_state->gbest().y_mm(), expected.gbest_mm.y());
  EXPECT_GT(final_state->termination_detail().size(), 0u);
  EXPECT_EQ(final_state->header().run_id().to_string(), options.run_id);
  for (const auto& p : final_state->particles()) EXPECT_TRUE(p.alive());

  const auto states = robots.states();
  ASSERT_EQ(states.size(), trace.gbest_db.size());
  for (std::size_t i = 0; i < trace.gbest_db.size(); ++i) {
    ASSERT_EQ(states.count(static_cast<std::uint32_t>(i)), 1u) << "missing state " << i;
    const auto& s = states.at(static_cast<std::uint32_t>(i));
    EXPECT_EQ(s.gbest_dbm(), -trace.gbest_db[i]) << "iteration " << i;
    for (std::size_t k = 0; k < 5; ++k) {
      EXPECT_EQ(s.particles()[k].position().x_mm(), trace.paths[k][i].x()) << i << "/" << k;
      EXPECT_EQ(s.particles()[k].position().y_mm(), trace.paths[k][i].y()) << i << "/" << k;
    }
  }
  EXPECT_EQ(robots.samples_published(), 5 * trace.gbest_db.size());
}

}  // namespace
}  // namespace swarm::optimizer
