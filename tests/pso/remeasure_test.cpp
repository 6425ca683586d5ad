// Re-measurement (Params::remeasure): a better reading is read again before it becomes a Pbest,
// the mean of the two must still be better, readings at a Pbest's spot are averaged into it, and
// Gbest follows the averaged Pbests, so a lucky reading cannot hold the swarm.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "drive.hpp"
#include "swarm/core/config.hpp"
#include "swarm/core/error.hpp"
#include "swarm/pso/params_config.hpp"

namespace swarm::pso {
namespace {

const Box kBox{{0.0, 0.0}, {5000.0, 5000.0}};

Params remeasuring() {
  Params p = Params::inertia_weight(3.0);
  p.swarm_size = 2;
  p.remeasure = true;
  return p;
}

/// Tells both particles their targets with the given costs (one iteration).
void tell_both(Engine& e, double cost0, double cost1) {
  ASSERT_EQ(e.tell(0, e.target(0), cost0), TellStatus::kAccepted);
  ASSERT_EQ(e.tell(1, e.target(1), cost1), TellStatus::kAccepted);
}

TEST(Remeasure, ThePlacementsReadingsAreReadAgainAndAveraged) {
  Engine e(remeasuring(), kBox, 5);
  const Eigen::Vector2d placed0 = e.target(0), placed1 = e.target(1);
  tell_both(e, -50.0, -40.0);  // cost = -RSSI: -50 is the better one
  EXPECT_EQ(e.gbest_cost(), -50.0);
  // Iteration 1: both stay where they read, to read again.
  EXPECT_TRUE(e.confirming(0));
  EXPECT_EQ(e.target(0), placed0);
  EXPECT_EQ(e.target(1), placed1);
  tell_both(e, -44.0, -42.0);
  EXPECT_EQ(e.pbest_cost(0), -47.0);  // (-50 - 44) / 2
  EXPECT_EQ(e.pbest_readings(0), 2);
  EXPECT_EQ(e.pbest_cost(1), -41.0);
  // The Gbest fell back from the lucky -50 to the average: it follows the Pbests.
  EXPECT_EQ(e.gbest_cost(), -47.0);
  EXPECT_FALSE(e.confirming(0));
}

TEST(Remeasure, ALuckyReadingThatTheSecondDoesNotConfirmIsForgotten) {
  Engine e(remeasuring(), kBox, 5);
  tell_both(e, -40.0, -40.0);
  tell_both(e, -40.0, -40.0);  // Pbests confirmed at -40
  const Eigen::Vector2d pbest0 = e.pbest_position(0);
  // Particle 0 moves on and reads a lucky -60: a candidate, not yet its Pbest.
  const Eigen::Vector2d lucky = e.target(0);
  tell_both(e, -60.0, -39.0);
  EXPECT_EQ(e.pbest_cost(0), -40.0);
  EXPECT_TRUE(e.confirming(0));
  EXPECT_EQ(e.target(0), lucky);  // back (it stays) to read again
  EXPECT_FALSE(e.confirming(1));
  // The second reading there is -10: the mean (-35) is worse than the Pbest, which stays.
  tell_both(e, -10.0, -39.0);
  EXPECT_EQ(e.pbest_cost(0), -40.0);
  EXPECT_EQ(e.pbest_position(0), pbest0);
  EXPECT_EQ(e.gbest_cost(), -40.0);
}

TEST(Remeasure, AConfirmedCandidateBecomesThePbestWithItsMean) {
  Engine e(remeasuring(), kBox, 5);
  tell_both(e, -40.0, -40.0);
  tell_both(e, -40.0, -40.0);
  const Eigen::Vector2d better = e.target(0);
  tell_both(e, -52.0, -39.0);
  tell_both(e, -48.0, -39.0);
  EXPECT_EQ(e.pbest_cost(0), -50.0);
  EXPECT_EQ(e.pbest_position(0), better);
  EXPECT_EQ(e.gbest_cost(), -50.0);
  EXPECT_EQ(e.gbest_position(), better);
}

TEST(Remeasure, TheFastPathRunsTheSameAsTellingEachParticle) {
  Params p = Params::inertia_weight(3.0);
  p.remeasure = true;
  const auto cost = [](const Eigen::Vector2d& x) {
    return (x - Eigen::Vector2d(3100, 1900)).norm() / 100.0;
  };
  Engine a(p, kBox, 77), b(p, kBox, 77);
  double distance = 0;
  int samples = 0;
  ASSERT_TRUE(a.run_ideal(cost, distance, samples));
  testing::run_to_end(b, cost);
  EXPECT_EQ(a.snapshot(), b.snapshot());
  EXPECT_GT(a.completed_iterations(), 5);
}

TEST(Remeasure, IsAKeyOfThePsoVariantsOnly) {
  const auto parse = [](const std::string& text) {
    return params_from_config({ConfigNode::parse(text, "exp.json")}, kBox);
  };
  EXPECT_TRUE(parse(R"({"variant": "inertia", "remeasure": true})").remeasure);
  EXPECT_FALSE(parse(R"({"variant": "spso2011"})").remeasure);
  EXPECT_NE(describe(parse(R"({"variant": "inertia", "remeasure": true})")).find("remeasure"),
            std::string::npos);
  try {
    parse(R"({"variant": "surrogate", "remeasure": true})");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exp.json: remeasure: does not apply"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(parse(R"({"variant": "inertia", "remeasure": 1})"), InputError);
}

}  // namespace
}  // namespace swarm::pso
