// The complete engine state survives JSON: a restored engine continues bit-identically.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "drive.hpp"
#include "swarm/core/error.hpp"

namespace swarm::pso {
namespace {

const Box kBox{{0.0, 0.0}, {5000.0, 5000.0}};
double bumpy(const Eigen::Vector2d& p) {
  return (p - Eigen::Vector2d(2500, 2500)).norm() / 100.0 +
         3.0 * std::sin(p.x() / 170.0) * std::cos(p.y() / 230.0);
}

void expect_same_continuation(Params p) {
  p.max_iterations = 200;
  Engine a(p, kBox, 2024);
  for (int i = 0; i < 10 && !a.finished(); ++i) testing::step(a, bumpy);
  ASSERT_EQ(a.iteration(), 10);
  // Through text, as a restarted optimizer would read it from disk.
  const std::string text = a.snapshot().dump();
  Engine b = Engine::restore(nlohmann::json::parse(text));
  EXPECT_EQ(b.snapshot(), a.snapshot());
  while (!a.finished()) {
    ASSERT_FALSE(b.finished());
    ASSERT_EQ(a.iteration(), b.iteration());
    for (int k = 0; k < p.swarm_size; ++k) ASSERT_EQ(a.target(k), b.target(k)) << "particle " << k;
    testing::step(a, bumpy);
    testing::step(b, bumpy);
  }
  EXPECT_TRUE(b.finished());
  EXPECT_EQ(a.completed_iterations(), b.completed_iterations());
  EXPECT_EQ(a.gbest_cost(), b.gbest_cost());
  EXPECT_EQ(a.snapshot(), b.snapshot());
}

TEST(Snapshot, InertiaRoundTripContinuesIdentically) {
  expect_same_continuation(Params::inertia_weight(3.0));
}
TEST(Snapshot, ConstrictionRoundTripContinuesIdentically) {
  expect_same_continuation(Params::constriction_factor(4.05));
}
TEST(Snapshot, AdaptiveRandomSpso2011RoundTripContinuesIdentically) {
  Params p = Params::spso(Variant::kSpso2011, Topology::kAdaptiveRandom);
  p.confinement = Confinement::kSpso;
  expect_same_continuation(p);
}
TEST(Snapshot, RingSpso2006RoundTripContinuesIdentically) {
  expect_same_continuation(Params::spso(Variant::kSpso2006, Topology::kRing));
}

TEST(Snapshot, ReMeasuringInertiaRoundTripContinuesIdentically) {
  Params p = Params::inertia_weight(3.0);
  p.remeasure = true;  // candidates waiting for their second reading are part of the state
  expect_same_continuation(p);
}

TEST(Snapshot, ALargeRingSwarmRoundTripsWithMasksOfSeveralWords) {
  Params p = Params::spso(Variant::kSpso2006, Topology::kRing);
  p.swarm_size = 300;  // informant masks of 5 words; the lost robot sits in the fourth
  Engine a(p, kBox, 11);
  testing::step(a, bumpy);
  a.mark_lost(200);
  const nlohmann::json snap = a.snapshot();
  EXPECT_TRUE(snap["particles"][0]["informants"].is_array());
  Engine b = Engine::restore(nlohmann::json::parse(snap.dump()));
  EXPECT_FALSE(b.live(200));
  EXPECT_TRUE(b.informants_of(0).test(299));
  EXPECT_EQ(b.snapshot(), snap);
  testing::run_to_end(a, bumpy);
  testing::run_to_end(b, bumpy);
  EXPECT_EQ(a.snapshot(), b.snapshot());
}

TEST(Snapshot, MidIterationWithLostRobotRoundTrips) {
  Engine a(Params::inertia_weight(2.0), kBox, 5);
  testing::step(a, bumpy);
  a.tell(0, a.target(0), bumpy(a.target(0)));
  a.mark_lost(3);
  Engine b = Engine::restore(nlohmann::json::parse(a.snapshot().dump()));
  EXPECT_FALSE(b.live(3));
  EXPECT_FALSE(b.awaiting(0));
  EXPECT_TRUE(b.awaiting(1));
  testing::run_to_end(a, bumpy);
  testing::run_to_end(b, bumpy);
  EXPECT_EQ(a.snapshot(), b.snapshot());
}

TEST(Snapshot, BadSnapshotNamesTheField) {
  Engine a(Params::inertia_weight(2.0), kBox, 5);
  nlohmann::json s = a.snapshot();
  s["particles"][2]["v"] = "fast";
  try {
    Engine::restore(s);
    FAIL() << "accepted a bad velocity";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("particles[2].v"), std::string::npos) << e.what();
  }
  nlohmann::json r = a.snapshot();
  r["rng"] = "not a state";
  EXPECT_THROW(Engine::restore(r), InputError);
  nlohmann::json q = a.snapshot();
  q["params"]["v_max"] = -3.0;
  EXPECT_THROW(Engine::restore(q), InputError);
}

}  // namespace
}  // namespace swarm::pso
