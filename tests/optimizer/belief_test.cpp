// The belief the optimizer publishes (rt/swarm/belief, rt/swarm/belief_grid): what it says must be
// what the engine holds, for PSO and for the surrogate, and the Foxglove grid must carry the
// belief's own numbers in the layout Foxglove reads.
#include "swarm/optimizer/belief.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core_fixture.hpp"

namespace swarm::optimizer {
namespace {

using test::ideal_samples;
using test::kSecond;

OptimizerConfig surrogate_config() {
  return parse_config(ConfigNode::parse(
      R"({"pso": {"variant": "surrogate", "v_max": 500}, "run_id": "test-run"})", "test config"));
}

/// Runs `iterations` ideal iterations and returns the belief that came with the last state.
swarm::msg::Belief belief_after(OptimizerCore& core, const OptimizerConfig& config,
                                int iterations) {
  auto targets = core.issue_targets(0);
  swarm::msg::Belief last;
  for (int i = 0; i < iterations && !core.finished(); ++i) {
    Output out;
    for (const auto& s : ideal_samples(config.world, targets)) core.on_sample(s, i * kSecond, out);
    EXPECT_TRUE(out.state && out.belief) << "iteration " << i;
    if (!out.belief) break;
    EXPECT_EQ(out.belief->iteration(), out.state->iteration());
    last = *out.belief;
    if (out.targets) targets = *out.targets;
  }
  return last;
}

TEST(Belief, PsoCarriesEveryParticlesMemoryAndNoGrid) {
  const auto config = test::set2_config();
  OptimizerCore core(test::core_options(config));
  const auto b = belief_after(core, config, 4);
  const auto& e = core.engine();
  EXPECT_EQ(b.variant().to_string(), "inertia");
  EXPECT_EQ(b.grid().columns(), 0u);
  EXPECT_TRUE(b.grid().mean_dbm().empty());
  EXPECT_TRUE(b.choices().empty());
  EXPECT_FALSE(belief_grid(b).has_value());
  ASSERT_EQ(b.particles().size(), static_cast<std::size_t>(e.size()));
  for (int k = 0; k < e.size(); ++k) {
    EXPECT_EQ(b.particles()[k].robot_id(), config.world.robots[k].id);
    EXPECT_EQ(b.particles()[k].pbest().x_mm(), e.pbest_position(k).x());
    EXPECT_EQ(b.particles()[k].pbest_dbm(), -e.pbest_cost(k));
  }
  EXPECT_EQ(b.gbest_dbm(), -e.gbest_cost());
  EXPECT_EQ(b.estimate().x_mm(), e.gbest_position().x());
}

TEST(Belief, SurrogateGridIsTheModelsMeanAndSdOverTheArena) {
  const auto config = surrogate_config();
  OptimizerCore core(test::core_options(config));
  const auto b = belief_after(core, config, 6);
  const auto& model = core.engine().surrogate_model();
  const auto& g = b.grid();
  ASSERT_GT(g.columns(), 1u);
  ASSERT_GT(g.rows(), 1u);
  const std::size_t cells = static_cast<std::size_t>(g.columns()) * g.rows();
  ASSERT_EQ(g.mean_dbm().size(), cells);
  ASSERT_EQ(g.sd_db().size(), cells);
  ASSERT_EQ(g.weighed().size(), cells);
  EXPECT_EQ(b.samples(), static_cast<std::uint32_t>(model.size()));
  // The grid spans the arena, and every cell is the model at that cell's centre.
  const auto box = config.box();
  EXPECT_NEAR(g.origin().x_mm(), box.lo.x(), 1e-9);
  EXPECT_NEAR(g.origin().x_mm() + g.cell_x_mm() * (g.columns() - 1), box.hi.x(), 1e-6);
  EXPECT_NEAR(g.origin().y_mm() + g.cell_y_mm() * (g.rows() - 1), box.hi.y(), 1e-6);
  for (std::size_t c = 0; c < g.columns(); c += 3) {
    for (std::size_t r = 0; r < g.rows(); r += 3) {
      const Eigen::Vector2d at(g.origin().x_mm() + g.cell_x_mm() * static_cast<double>(c),
                               g.origin().y_mm() + g.cell_y_mm() * static_cast<double>(r));
      const std::size_t i = r * g.columns() + c;
      EXPECT_NEAR(g.mean_dbm()[i], model.mean_at(at), 1e-3) << c << "," << r;
      EXPECT_NEAR(g.sd_db()[i], std::sqrt(model.var_at(at)), 1e-3) << c << "," << r;
    }
  }
  // Some cells were weighed, some passed over (a model of six iterations knows weak regions).
  int weighed = 0;
  for (auto w : g.weighed()) weighed += w;
  EXPECT_GT(weighed, 0);
  EXPECT_LT(weighed, static_cast<int>(cells));
  // One choice per live robot; the model's estimate beside Gbest.
  EXPECT_EQ(b.choices().size(), config.world.robots.size());
  for (const auto& c : b.choices()) {
    EXPECT_NEAR(c.mean_dbm(), model.mean_at({c.goal().x_mm(), c.goal().y_mm()}), 1e-9);
  }
  const auto estimate = core.engine().source_estimate();
  EXPECT_EQ(b.estimate().x_mm(), estimate.x());
  EXPECT_NEAR(b.estimate_dbm(), model.mean_at(estimate), 1e-9);
}

TEST(Belief, TheFoxgloveGridCarriesTheBeliefsNumbersInMetres) {
  const auto config = surrogate_config();
  OptimizerCore core(test::core_options(config));
  const auto b = belief_after(core, config, 3);
  const auto grid = belief_grid(b);
  ASSERT_TRUE(grid.has_value());
  const auto& g = b.grid();
  EXPECT_EQ(grid->column_count(), g.columns());
  EXPECT_EQ(grid->cell_stride(), 8u);
  EXPECT_EQ(grid->row_stride(), 8u * g.columns());
  ASSERT_EQ(grid->data().size(), static_cast<std::size_t>(g.columns()) * g.rows() * 8);
  EXPECT_DOUBLE_EQ(grid->cell_size().x(), g.cell_x_mm() / 1000.0);
  EXPECT_DOUBLE_EQ(grid->pose().position().x(), (g.origin().x_mm() - g.cell_x_mm() / 2) / 1000.0);
  EXPECT_EQ(grid->pose().orientation().w(), 1.0);
  EXPECT_EQ(grid->frame_id(), "arena");
  ASSERT_EQ(grid->fields().size(), 2u);
  EXPECT_EQ(grid->fields()[0].name(), "mean_dbm");
  EXPECT_EQ(grid->fields()[1].offset(), 4u);
  EXPECT_EQ(grid->fields()[1].type(), ::foxglove::FLOAT32);
  // The last cell's sd, read back little-endian as Foxglove reads it.
  const std::size_t last = g.sd_db().size() - 1;
  std::uint32_t bits = 0;
  for (int i = 0; i < 4; ++i) bits |= std::uint32_t{grid->data()[last * 8 + 4 + i]} << (8 * i);
  float sd = 0;
  std::memcpy(&sd, &bits, sizeof sd);
  EXPECT_EQ(sd, g.sd_db()[last]);
  EXPECT_EQ(grid->timestamp().sec(),
            static_cast<std::uint32_t>(b.header().stamp_ns() / 1'000'000'000));
}

}  // namespace
}  // namespace swarm::optimizer
