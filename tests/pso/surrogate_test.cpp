// The surrogate variant through the Engine's ask/tell calls: it finds the maximum of a bumpy
// function, obeys Constraints 1 and 2, is deterministic, does not depend on the order of the
// reports, and a snapshot continues bit-identically.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "drive.hpp"
#include "swarm/core/error.hpp"

namespace swarm::pso {
namespace {

const Box kBox{{0.0, 0.0}, {5000.0, 5000.0}};
// Cost = -RSSI: a cone to (3600, 1400) with ripples (local minima of the cost).
double bumpy(const Eigen::Vector2d& p) {
  return 28.0 + (p - Eigen::Vector2d(3600, 1400)).norm() / 150.0 +
         1.5 * std::sin(p.x() / 170.0) * std::cos(p.y() / 230.0);
}

TEST(Surrogate, FindsTheMaximumWithinConstraints) {
  Params p = Params::surrogate_search();
  Engine e(p, kBox, 5);
  int iterations = 0;
  while (!e.finished()) {
    const std::vector<Eigen::Vector2d> before = e.positions();
    testing::step(e, bumpy);
    if (e.finished()) break;
    ++iterations;
    for (int k = 0; k < e.size(); ++k) {
      EXPECT_LE((e.target(k) - e.position(k)).norm(), p.v_max_mm + 1e-9);
      EXPECT_TRUE(e.target(k).x() >= 0 && e.target(k).x() <= 5000 && e.target(k).y() >= 0 &&
                  e.target(k).y() <= 5000);
    }
  }
  EXPECT_EQ(e.stop_reason(), StopReason::kStalled);
  EXPECT_LT(e.gbest_cost(), 29.5);
  EXPECT_LT((e.source_estimate() - Eigen::Vector2d(3600, 1400)).norm(), 500.0);
  EXPECT_EQ(e.surrogate_model().size(), 5 * (e.completed_iterations() + 1));
}

TEST(Surrogate, ReportOrderDoesNotMatter) {
  const Params p = Params::surrogate_search();
  Engine a(p, kBox, 9), b(p, kBox, 9);
  while (!a.finished()) {
    testing::step(a, bumpy);
    for (int k = b.size() - 1; k >= 0; --k) {
      if (b.awaiting(k)) b.tell(k, b.target(k), bumpy(b.target(k)));
    }
    ASSERT_EQ(a.targets(), b.targets());
  }
  EXPECT_EQ(a.snapshot(), b.snapshot());
}

TEST(Surrogate, FastPathMatchesTell) {
  const Params p = Params::surrogate_search(Acquisition::kEi);
  Engine a(p, kBox, 3), b(p, kBox, 3);
  testing::run_to_end(a, bumpy);
  double distance = 0;
  int samples = 0;
  ASSERT_TRUE(b.run_ideal(bumpy, distance, samples));
  EXPECT_EQ(a.snapshot(), b.snapshot());
  EXPECT_GT(distance, 0.0);
}

TEST(Surrogate, SnapshotMidIterationContinuesIdentically) {
  Params p = Params::surrogate_search();
  Engine a(p, kBox, 2024);
  for (int i = 0; i < 12 && !a.finished(); ++i) testing::step(a, bumpy);
  a.tell(1, a.target(1), bumpy(a.target(1)));  // half an iteration reported
  a.mark_lost(3);
  Engine b = Engine::restore(nlohmann::json::parse(a.snapshot().dump()));
  EXPECT_EQ(b.snapshot(), a.snapshot());
  while (!a.finished()) {
    ASSERT_FALSE(b.finished());
    ASSERT_EQ(a.targets(), b.targets());
    testing::step(a, bumpy);
    testing::step(b, bumpy);
  }
  EXPECT_TRUE(b.finished());
  EXPECT_EQ(a.gbest_cost(), b.gbest_cost());
  EXPECT_EQ(a.source_estimate(), b.source_estimate());
  EXPECT_EQ(a.snapshot(), b.snapshot());
}

TEST(Surrogate, RestartGivesTheSameRunAsANewEngine) {
  const Params p = Params::surrogate_search();
  Engine a(p, kBox, 4);
  testing::run_to_end(a, bumpy);
  a.restart(8);
  Engine b(p, kBox, 8);
  testing::run_to_end(a, bumpy);
  testing::run_to_end(b, bumpy);
  EXPECT_EQ(a.snapshot(), b.snapshot());
}

TEST(Surrogate, BadParametersNameTheField) {
  Params p = Params::surrogate_search();
  p.noise_min = 0.0;
  EXPECT_THROW(
      {
        try {
          Engine e(p, kBox, 1);
        } catch (const InputError& err) {
          EXPECT_NE(std::string(err.what()).find("noise_min"), std::string::npos) << err.what();
          throw;
        }
      },
      InputError);
  p = Params::surrogate_search();
  p.length_scale_max = p.length_scale_min / 2;
  ASSERT_TRUE(find_problem(p, kBox).has_value());
  EXPECT_EQ(find_problem(p, kBox)->field, "length_scale_max");
  p = Params::surrogate_search();
  p.topology = Topology::kRing;
  EXPECT_EQ(find_problem(p, kBox)->field, "topology");
}

}  // namespace
}  // namespace swarm::pso
