// The update equations and constraints against values computed by hand.
#include "swarm/pso/update.hpp"

#include <gtest/gtest.h>

namespace swarm::pso {
namespace {

const Eigen::Vector2d v0{10.0, -20.0};
const Eigen::Vector2d x0{100.0, 200.0};
const Eigen::Vector2d pb{300.0, 100.0};
const Eigen::Vector2d lb{0.0, 400.0};
const Draws draws{{0.5, 0.25}, {0.1, 1.0}};

TEST(Update, InertiaWeightEquation5) {
  // vx = 0.5*10 + 2*0.5*(300-100) + 2*0.1*(0-100)  = 5 + 200 - 20  = 185
  // vy = 0.5*-20 + 2*0.25*(100-200) + 2*1*(400-200) = -10 - 50 + 400 = 340
  const Eigen::Vector2d v = velocity_inertia(v0, x0, pb, lb, 0.5, 2.0, 2.0, draws);
  EXPECT_DOUBLE_EQ(v.x(), 185.0);
  EXPECT_DOUBLE_EQ(v.y(), 340.0);
}

TEST(Update, OriginalEquation3IsWeightOne) {
  const Eigen::Vector2d v = velocity_inertia(v0, x0, pb, lb, 1.0, 2.0, 2.0, draws);
  EXPECT_DOUBLE_EQ(v.x(), 190.0);
  EXPECT_DOUBLE_EQ(v.y(), 330.0);
}

TEST(Update, ConstrictionFactorEquation8) {
  EXPECT_DOUBLE_EQ(constriction_k(4.5), 0.5);  // |2 - 4.5 - 1.5| = 4
  EXPECT_NEAR(constriction_k(4.05), 0.8, 1e-12);
  EXPECT_NEAR(constriction_k(4.1), 0.7298437881, 1e-10);  // the paper's 0.73
  EXPECT_NEAR(constriction_k(4.01), 0.9049, 1e-4);        // the paper's 0.90
}

TEST(Update, ConstrictionEquation7) {
  // inner x = 10 + 2.05*0.5*200 + 2.05*0.1*(-100) = 194.5; y = -20 - 51.25 + 410 = 338.75
  const double k = constriction_k(4.1);
  const Eigen::Vector2d v = velocity_constriction(v0, x0, pb, lb, k, 2.05, 2.05, draws);
  EXPECT_NEAR(v.x(), k * 194.5, 1e-9);
  EXPECT_NEAR(v.y(), k * 338.75, 1e-9);
}

TEST(Update, Spso2006UsesOneCoefficient) {
  // c = 1.5: vx = 0.7*10 + 1.5*0.5*200 - 1.5*0.1*100 = 7 + 150 - 15 = 142
  //          vy = -14 - 1.5*0.25*100 + 1.5*200 = -14 - 37.5 + 300 = 248.5
  const Eigen::Vector2d v = velocity_spso2006(v0, x0, pb, lb, 0.7, 1.5, draws);
  EXPECT_NEAR(v.x(), 142.0, 1e-12);
  EXPECT_NEAR(v.y(), 248.5, 1e-12);
}

TEST(Update, Spso2011CentreOfGravity) {
  const Eigen::Vector2d x{0.0, 0.0}, p{300.0, 0.0}, l{0.0, 600.0};
  const Eigen::Vector2d g = spso2011_centre(x, p, l, 1.5, false);  // 1.5 * (300, 600) / 3
  EXPECT_DOUBLE_EQ(g.x(), 150.0);
  EXPECT_DOUBLE_EQ(g.y(), 300.0);
  const Eigen::Vector2d own = spso2011_centre(x, p, p, 1.5, true);  // 1.5 * (300, 0) / 2
  EXPECT_DOUBLE_EQ(own.x(), 225.0);
  EXPECT_DOUBLE_EQ(own.y(), 0.0);
}

TEST(Update, Spso2011VelocityFromDiscPoint) {
  // G = (300, 400) from x = 0: radius 500; unit-disc point (0.5, 0) gives x' = (550, 400);
  // v' = 0.5 * (10, -20) + (550, 400) = (555, 390).
  const Eigen::Vector2d v =
      velocity_spso2011(v0, Eigen::Vector2d(0, 0), Eigen::Vector2d(300, 400), 0.5, {0.5, 0.0});
  EXPECT_DOUBLE_EQ(v.x(), 555.0);
  EXPECT_DOUBLE_EQ(v.y(), 390.0);
}

TEST(Constraint2, LimitsSpeedKeepingDirection) {
  const Eigen::Vector2d v = limit_speed({300.0, 400.0}, 250.0);
  EXPECT_DOUBLE_EQ(v.x(), 150.0);
  EXPECT_DOUBLE_EQ(v.y(), 200.0);
  const Eigen::Vector2d slow = limit_speed({30.0, 40.0}, 250.0);
  EXPECT_EQ(slow, Eigen::Vector2d(30.0, 40.0));
}

const Box kBox{{0.0, 0.0}, {5000.0, 5000.0}};

TEST(Constraint1, InsideIsUnchanged) {
  Eigen::Vector2d v{100.0, -50.0};
  const Eigen::Vector2d y = confine_along_ray({1000.0, 1000.0}, v, kBox);
  EXPECT_EQ(y, Eigen::Vector2d(1100.0, 950.0));
  EXPECT_EQ(v, Eigen::Vector2d(100.0, -50.0));
}

TEST(Constraint1, BoundaryPointInTheDirectionOfV) {
  Eigen::Vector2d v{400.0, 200.0};  // leaves through x = 5000 halfway
  const Eigen::Vector2d y = confine_along_ray({4800.0, 1000.0}, v, kBox);
  EXPECT_DOUBLE_EQ(y.x(), 5000.0);
  EXPECT_DOUBLE_EQ(y.y(), 1100.0);
  EXPECT_DOUBLE_EQ(v.x(), 200.0);  // the step actually taken
  EXPECT_DOUBLE_EQ(v.y(), 100.0);
}

TEST(Constraint1, FirstBoundaryHitWins) {
  Eigen::Vector2d v{-200.0, -400.0};  // y = 0 is reached at t = 0.25, x = 0 only at t = 0.5
  const Eigen::Vector2d y = confine_along_ray({100.0, 100.0}, v, kBox);
  EXPECT_DOUBLE_EQ(y.x(), 50.0);
  EXPECT_DOUBLE_EQ(y.y(), 0.0);
}

TEST(SpsoConfinement, ClampsAndReversesHalfVelocity) {
  Eigen::Vector2d v{400.0, 200.0};
  const Eigen::Vector2d y = confine_clamp({4800.0, 1000.0}, v, kBox, -0.5);
  EXPECT_EQ(y, Eigen::Vector2d(5000.0, 1200.0));
  EXPECT_EQ(v, Eigen::Vector2d(-200.0, 200.0));
  Eigen::Vector2d v6{400.0, 200.0};
  confine_clamp({4800.0, 1000.0}, v6, kBox, 0.0);
  EXPECT_EQ(v6, Eigen::Vector2d(0.0, 200.0));
}

}  // namespace
}  // namespace swarm::pso
