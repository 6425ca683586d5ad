// The engine: seeded initialisation and first update replayed by hand from the same random
// numbers, constraints on every step, termination, ask/tell with lost robots and short moves.
#include <gtest/gtest.h>

#include <cmath>

#include "drive.hpp"
#include "swarm/core/error.hpp"
#include "swarm/pso/update.hpp"

namespace swarm::pso {
namespace {

using testing::run_to_end;
using testing::step;

const Box kBox{{0.0, 0.0}, {5000.0, 5000.0}};
const Eigen::Vector2d kSource{3100.0, 1900.0};
double cone(const Eigen::Vector2d& p) { return (p - kSource).norm(); }

// Replays the documented draw order of the initialisation (per particle: position x, y, then
// velocity x, y) and of the first update (per particle r1.x, r1.y, r2.x, r2.y) for a classic
// variant, and checks the engine's targets against the equations computed here.
void check_first_update(const Params& params, std::uint64_t seed) {
  Engine e(params, kBox, seed);
  Rng rng(seed);
  const int n = params.swarm_size;
  std::vector<Eigen::Vector2d> x(n), v(n);
  for (int k = 0; k < n; ++k) {
    x[k] = {rng.uniform(0, 5000), rng.uniform(0, 5000)};
    if (params.variant == Variant::kSpso2006) {
      v[k] = {(rng.uniform(0, 5000) - x[k].x()) / 2, (rng.uniform(0, 5000) - x[k].y()) / 2};
    } else {
      v[k] = {rng.uniform(-params.v_max_mm, params.v_max_mm),
              rng.uniform(-params.v_max_mm, params.v_max_mm)};
    }
    v[k] = limit_speed(v[k], params.v_max_mm);
    ASSERT_EQ(e.target(k), x[k]) << "initial position of particle " << k;
    ASSERT_EQ(e.velocity(k), v[k]) << "initial velocity of particle " << k;
  }
  step(e, cone);
  int best = 0;
  for (int k = 1; k < n; ++k) best = cone(x[k]) < cone(x[best]) ? k : best;
  EXPECT_EQ(e.gbest_particle(), best);
  EXPECT_EQ(e.gbest_cost(), cone(x[best]));
  for (int k = 0; k < n; ++k) {
    Draws r;
    r.r1 = {rng.u01(), rng.u01()};
    r.r2 = {rng.u01(), rng.u01()};
    Eigen::Vector2d nv;
    switch (params.variant) {
      case Variant::kConstriction:
        nv = velocity_constriction(v[k], x[k], x[k], x[best], constriction_k(params.c1 + params.c2),
                                   params.c1, params.c2, r);
        break;
      case Variant::kSpso2006:
        nv = velocity_spso2006(v[k], x[k], x[k], x[best], params.w, params.c, r);
        break;
      case Variant::kOriginal:
        nv = velocity_inertia(v[k], x[k], x[k], x[best], 1.0, params.c1, params.c2, r);
        break;
      default:
        nv = velocity_inertia(v[k], x[k], x[k], x[best], params.w, params.c1, params.c2, r);
        break;
    }
    nv = limit_speed(nv, params.v_max_mm);
    const Eigen::Vector2d expected = confine_along_ray(x[k], nv, kBox);
    EXPECT_EQ(e.target(k), expected) << to_string(params.variant) << " particle " << k;
    EXPECT_EQ(e.velocity(k), nv) << to_string(params.variant) << " particle " << k;
  }
}

TEST(Engine, InertiaFirstUpdateMatchesEquation5) {
  check_first_update(Params::inertia_weight(3.0, 500.0), 42);
}
TEST(Engine, OriginalFirstUpdateMatchesEquation3) {
  Params p;
  p.variant = Variant::kOriginal;
  p.v_max_mm = 800.0;
  check_first_update(p, 7);
}
TEST(Engine, ConstrictionFirstUpdateMatchesEquation7) {
  check_first_update(Params::constriction_factor(4.05, 1000.0), 11);
}
TEST(Engine, Spso2006FirstUpdateMatches) {
  Params p = Params::spso(Variant::kSpso2006);
  check_first_update(p, 5);
}

TEST(Engine, Spso2011FirstUpdateMatches) {
  const Params params = Params::spso(Variant::kSpso2011);
  const std::uint64_t seed = 99;
  Engine e(params, kBox, seed);
  Rng rng(seed);
  const int n = params.swarm_size;
  std::vector<Eigen::Vector2d> x(n), v(n);
  for (int k = 0; k < n; ++k) {
    x[k] = {rng.uniform(0, 5000), rng.uniform(0, 5000)};
    v[k] = {rng.uniform(0 - x[k].x(), 5000 - x[k].x()), rng.uniform(0 - x[k].y(), 5000 - x[k].y())};
    v[k] = limit_speed(v[k], params.v_max_mm);
  }
  step(e, cone);
  const int best = e.gbest_particle();
  for (int k = 0; k < n; ++k) {
    // Pbest is x itself after one sample; with the full topology L is the Gbest particle's Pbest.
    const Eigen::Vector2d g = spso2011_centre(x[k], x[k], x[best], params.c, k == best);
    Eigen::Vector2d nv = velocity_spso2011(v[k], x[k], g, params.w, rng.unit_disc());
    nv = limit_speed(nv, params.v_max_mm);
    EXPECT_EQ(e.target(k), confine_along_ray(x[k], nv, kBox)) << "particle " << k;
  }
}

TEST(Engine, InertiaWeightDampsOncePerIteration) {
  Engine e(Params::inertia_weight(4.0), kBox, 1);
  EXPECT_DOUBLE_EQ(e.inertia(), 4.0);
  step(e, cone);  // initial samples in, first update done with w1 = 4
  EXPECT_DOUBLE_EQ(e.inertia(), 4.0 * 0.95);
  step(e, cone);
  step(e, cone);
  EXPECT_DOUBLE_EQ(e.inertia(), 4.0 * 0.95 * 0.95 * 0.95);
}

TEST(Engine, EveryStepObeysConstraints1And2) {
  for (Variant variant : {Variant::kOriginal, Variant::kInertia, Variant::kConstriction,
                          Variant::kSpso2006, Variant::kSpso2011}) {
    for (Confinement conf : {Confinement::kPaper, Confinement::kSpso}) {
      Params p = variant == Variant::kSpso2006 || variant == Variant::kSpso2011
                     ? Params::spso(variant)
                     : Params::inertia_weight(5.0, 700.0);
      if (conf == Confinement::kSpso && p.variant == Variant::kInertia) continue;
      if (variant == Variant::kOriginal) p.variant = Variant::kOriginal;
      if (variant == Variant::kConstriction) p = Params::constriction_factor(4.01, 700.0);
      p.confinement = conf;
      p.max_iterations = 200;
      Engine e(p, kBox, 3);
      // A corner attractor outside the box pushes particles into the walls.
      const auto corner = [](const Eigen::Vector2d& q) {
        return (q - Eigen::Vector2d(6000, -900)).norm();
      };
      int steps = 0;
      while (!e.finished()) {
        std::vector<Eigen::Vector2d> before(p.swarm_size);
        for (int k = 0; k < p.swarm_size; ++k) before[k] = e.position(k);
        const bool moving = e.iteration() > 0;
        for (int k = 0; k < p.swarm_size; ++k) {
          const Eigen::Vector2d& t = e.target(k);
          ASSERT_GE(t.x(), 0.0);
          ASSERT_LE(t.x(), 5000.0);
          ASSERT_GE(t.y(), 0.0);
          ASSERT_LE(t.y(), 5000.0);
          if (moving) {
            ASSERT_LE((t - before[k]).norm(), p.v_max_mm * (1 + 1e-12));
          }
          ++steps;
        }
        step(e, corner);
      }
      EXPECT_GT(steps, 0);
    }
  }
}

TEST(Engine, StopsWhenGbestStallsForNIterations) {
  Params p = Params::inertia_weight(2.0);
  p.stall_iterations = 20;
  Engine e(p, kBox, 4);
  run_to_end(e, [](const Eigen::Vector2d&) { return 1.0; });  // nothing ever improves
  EXPECT_EQ(e.stop_reason(), StopReason::kStalled);
  EXPECT_EQ(e.completed_iterations(), 20);
  EXPECT_EQ(e.stall_count(), 20);
}

TEST(Engine, StopsAtIterationCap) {
  Params p = Params::inertia_weight(2.0);
  p.max_iterations = 7;
  Engine e(p, kBox, 4);
  int counter = 0;  // every sample better than the last: never stalls
  run_to_end(e, [&counter](const Eigen::Vector2d&) { return -static_cast<double>(++counter); });
  EXPECT_EQ(e.stop_reason(), StopReason::kIterationCap);
  EXPECT_EQ(e.completed_iterations(), 7);
  EXPECT_EQ(e.gbest_cost(), -static_cast<double>(counter));
}

TEST(Engine, RefusesBadReportsWithoutThrowing) {
  Engine e(Params::inertia_weight(2.0), kBox, 4);
  EXPECT_EQ(e.tell(-1, {0, 0}, 1.0), TellStatus::kUnknownParticle);
  EXPECT_EQ(e.tell(5, {0, 0}, 1.0), TellStatus::kUnknownParticle);
  EXPECT_EQ(e.tell(0, {0, 0}, std::nan("")), TellStatus::kNotFinite);
  EXPECT_EQ(e.tell(0, e.target(0), 1.0), TellStatus::kAccepted);
  EXPECT_EQ(e.tell(0, e.target(0), 1.0), TellStatus::kAlreadyReported);
  e.mark_lost(1);
  EXPECT_EQ(e.tell(1, e.target(1), 1.0), TellStatus::kParticleLost);
  EXPECT_EQ(e.awaiting_count(), 3);
}

TEST(Engine, LostRobotNoLongerBlocksOrIsAsked) {
  Engine e(Params::inertia_weight(2.0), kBox, 8);
  for (int k = 0; k < 4; ++k) e.tell(k, e.target(k), cone(e.target(k)));
  EXPECT_EQ(e.iteration(), 0);  // particle 4 still awaited
  e.mark_lost(4);               // its loss completes the iteration
  EXPECT_EQ(e.iteration(), 1);
  EXPECT_FALSE(e.awaiting(4));
  EXPECT_FALSE(e.live(4));
  EXPECT_EQ(e.awaiting_count(), 4);
  step(e, cone);
  EXPECT_EQ(e.iteration(), 2);
  for (int k = 0; k < 4; ++k) e.mark_lost(k);
  EXPECT_TRUE(e.finished());
  EXPECT_EQ(e.stop_reason(), StopReason::kNoParticles);
}

TEST(Engine, ShortMoveBecomesTheVelocity) {
  Engine e(Params::inertia_weight(2.0), kBox, 8);
  step(e, cone);
  const Eigen::Vector2d from = e.position(2);
  const Eigen::Vector2d planned = e.velocity(2);
  const Eigen::Vector2d halfway = from + 0.5 * (e.target(2) - from);
  ASSERT_NE(halfway, e.target(2));
  e.tell(2, halfway, cone(halfway));  // the others have not reported: nothing recomputed yet
  EXPECT_EQ(e.position(2), halfway);
  EXPECT_EQ(e.velocity(2), halfway - from);
  EXPECT_NE(e.velocity(2), planned);
  // A robot that arrives exactly keeps the planned velocity.
  const Eigen::Vector2d v3 = e.velocity(3);
  e.tell(3, e.target(3), cone(e.target(3)));
  EXPECT_EQ(e.velocity(3), v3);
}

TEST(Engine, SameSeedSameRunDifferentSeedDifferentRun) {
  const Params p = Params::spso(Variant::kSpso2011, Topology::kAdaptiveRandom);
  Engine a(p, kBox, 123), b(p, kBox, 123), c(p, kBox, 124);
  EXPECT_NE(a.target(0), c.target(0));  // another seed, another swarm
  const Eigen::Vector2d c_start = c.target(0);
  run_to_end(a, cone);
  run_to_end(b, cone);
  run_to_end(c, cone);
  EXPECT_EQ(a.completed_iterations(), b.completed_iterations());
  EXPECT_EQ(a.gbest_cost(), b.gbest_cost());
  EXPECT_EQ(a.gbest_position(), b.gbest_position());
  for (int k = 0; k < p.swarm_size; ++k) EXPECT_EQ(a.position(k), b.position(k));
  // restart() reproduces a fresh engine exactly.
  a.restart(124);
  EXPECT_EQ(a.target(0), c_start);
  run_to_end(a, cone);
  EXPECT_EQ(a.gbest_position(), c.gbest_position());
  EXPECT_EQ(a.completed_iterations(), c.completed_iterations());
}

TEST(Engine, ConstructorRejectsBadParameters) {
  Params p = Params::inertia_weight(2.0);
  p.swarm_size = 0;
  try {
    Engine e(p, kBox, 1);
    FAIL() << "swarm of 0 accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("swarm_size"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("(got 0)"), std::string::npos) << err.what();
  }
}

}  // namespace
}  // namespace swarm::pso
