// Engine::run_ideal, the in-process fast path, against the public ask/tell path it stands for:
// every variant, confinement and topology ends in the same complete state (the snapshot: every
// particle, Gbest, w, links, RNG), bit for bit, and a refused reading is handled as tell() does.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "drive.hpp"
#include "swarm/pso/engine.hpp"

namespace swarm::pso {
namespace {

const Box kBox{{0.0, 0.0}, {5000.0, 5000.0}};

// A rough multimodal cost with a plateau, so runs differ in length and Pbests often tie.
double bumpy(const Eigen::Vector2d& p) {
  const double r = (p - Eigen::Vector2d(3100.0, 1900.0)).norm();
  return std::floor(0.01 * r + 3.0 * std::sin(p.x() / 170.0) * std::cos(p.y() / 230.0));
}

std::vector<Params> every_configuration() {
  std::vector<Params> all;
  for (Variant v : {Variant::kOriginal, Variant::kInertia, Variant::kConstriction,
                    Variant::kSpso2006, Variant::kSpso2011}) {
    for (Topology t : {Topology::kFull, Topology::kRing, Topology::kAdaptiveRandom}) {
      for (Confinement c : {Confinement::kPaper, Confinement::kSpso}) {
        const bool spso = v == Variant::kSpso2006 || v == Variant::kSpso2011;
        if (c == Confinement::kSpso && !spso) continue;  // the SPSO variants' own rule only
        Params p = v == Variant::kConstriction ? Params::constriction_factor(4.1, 400.0)
                   : v == Variant::kSpso2006 || v == Variant::kSpso2011
                       ? Params::spso(v, t)
                       : Params::inertia_weight(3.0);
        p.variant = v;
        p.topology = t;
        p.confinement = c;
        p.swarm_size = t == Topology::kAdaptiveRandom ? 12 : 5;
        p.informants = 3;
        if (v == Variant::kOriginal) p.w = 1.0;
        p.max_iterations = 200;
        all.push_back(p);
      }
    }
  }
  return all;
}

TEST(FastPath, SameStateAsTellForEveryVariantAndTopology) {
  int configurations = 0;
  for (const Params& params : every_configuration()) {
    ++configurations;
    for (std::uint64_t seed : {1ull, 77ull, 123456789ull}) {
      SCOPED_TRACE(describe(params) + " " + std::string(to_string(params.topology)) + " " +
                   std::string(to_string(params.confinement)) + " seed " + std::to_string(seed));
      Engine by_tell(params, kBox, seed);
      double distance_tell = 0.0;
      int samples_tell = 0;
      while (!by_tell.finished()) {
        const bool move = by_tell.iteration() > 0;
        by_tell.awaiting_mask().for_each([&](int k) {
          const Eigen::Vector2d t = by_tell.target(k);
          if (move) distance_tell += (t - by_tell.position(k)).norm();
          ++samples_tell;
          ASSERT_EQ(by_tell.tell(k, t, bumpy(t)), TellStatus::kAccepted);
        });
      }
      Engine fast(params, kBox, seed);
      double distance_fast = 0.0;
      int samples_fast = 0;
      EXPECT_TRUE(fast.run_ideal(bumpy, distance_fast, samples_fast));
      EXPECT_EQ(fast.snapshot(), by_tell.snapshot());
      EXPECT_EQ(fast.stop_reason(), by_tell.stop_reason());
      EXPECT_EQ(fast.completed_iterations(), by_tell.completed_iterations());
      EXPECT_EQ(distance_fast, distance_tell);  // exactly: same terms, same order
      EXPECT_EQ(samples_fast, samples_tell);
      EXPECT_GT(samples_fast, params.swarm_size);
    }
  }
  EXPECT_EQ(configurations, 21);  // 3 classic x 3 topologies + 2 SPSO x 3 x 2 confinements
}

TEST(FastPath, RestartedEngineRunsLikeANewOne) {
  const Params params = Params::spso(Variant::kSpso2011, Topology::kAdaptiveRandom);
  Engine reused(params, kBox, 5);
  double d = 0.0;
  int n = 0;
  reused.run_ideal(bumpy, d, n);
  reused.restart(9);
  Engine fresh(params, kBox, 9);
  testing::run_to_end(fresh, bumpy);
  reused.run_ideal(bumpy, d, n);
  EXPECT_EQ(reused.snapshot(), fresh.snapshot());
}

TEST(FastPath, NonFiniteReadingIsRefusedAsTellRefusesIt) {
  // Particle 2's third reading is NaN: tell() refuses it and keeps the particle awaited while
  // the others of that iteration are told; run_ideal must stop in exactly that state.
  const Params params = Params::inertia_weight(2.0);
  int calls = 0;
  const auto cost = [&calls](const Eigen::Vector2d& p) {
    ++calls;
    return calls == 13 ? std::numeric_limits<double>::quiet_NaN() : bumpy(p);
  };
  Engine fast(params, kBox, 3);
  double d = 0.0;
  int samples = 0;
  EXPECT_FALSE(fast.run_ideal(cost, d, samples));
  EXPECT_EQ(samples, 15);  // the refused reading was taken too
  EXPECT_EQ(fast.iteration(), 2);
  EXPECT_EQ(fast.awaiting_mask(), Mask::single(2));

  Engine by_tell(params, kBox, 3);
  int told = 0;
  for (int it = 0; it < 3; ++it) {
    for (int k = 0; k < by_tell.size(); ++k) {
      const Eigen::Vector2d t = by_tell.target(k);
      const double c = ++told == 13 ? std::numeric_limits<double>::quiet_NaN() : bumpy(t);
      by_tell.tell(k, t, c);
    }
  }
  EXPECT_EQ(fast.snapshot(), by_tell.snapshot());
  // Both go on with tell() from there and end alike.
  testing::run_to_end(fast, bumpy);
  testing::run_to_end(by_tell, bumpy);
  EXPECT_EQ(fast.snapshot(), by_tell.snapshot());
}

}  // namespace
}  // namespace swarm::pso
