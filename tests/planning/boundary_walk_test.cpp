// Strategy 2's walk as a measuring robot drives it: the legs between stops cover the loop exactly,
// the leave rule picks the first strongest reading and the shorter way, a plan made without a
// field ends at the loop for the robot to measure, and with the field's values as readings the
// walk leaves exactly where the in-process Bug 1 goes (the closed loop's promise).
#include "swarm/planning/boundary_walk.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace swarm::planning {
namespace {

using testing::V;

/// A 1000 mm square loop from (0, 0) counter-clockwise, sample points every 250 mm.
LoopWalk square() {
  LoopWalk w;
  w.loop = {{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}, {0, 0}};
  w.length_mm = 4000;
  for (int k = 0; k < 16; ++k) {
    const double a = 250.0 * k;
    w.sample_arcs_mm.push_back(a);
    const int side = k / 4;
    const double t = a - 1000.0 * side;
    const V corners[] = {{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}};
    const V dirs[] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    w.sample_points.push_back(corners[side] + t * dirs[side]);
  }
  return w;
}

double length(const V& from, const std::vector<V>& path) {
  double d = 0;
  V at = from;
  for (const auto& p : path) {
    d += (p - at).norm();
    at = p;
  }
  return d;
}

TEST(LoopLegs, EndAtEverySamplePointAndTogetherDriveTheLoopOnce) {
  const LoopWalk w = square();
  const auto legs = loop_legs(w);
  ASSERT_EQ(legs.size(), w.sample_points.size() + 1);
  EXPECT_TRUE(legs[0].empty());
  double driven = 0;
  V at = w.sample_points[0];
  for (std::size_t k = 1; k < legs.size(); ++k) {
    ASSERT_FALSE(legs[k].empty());
    const V end = k < w.sample_points.size() ? w.sample_points[k] : w.loop.back();
    EXPECT_EQ(legs[k].back(), end) << "leg " << k;
    driven += length(at, legs[k]);
    at = legs[k].back();
  }
  EXPECT_NEAR(driven, 4000.0, 1e-9);
  // A corner that is also a sample point is driven to once, as the sample point.
  EXPECT_EQ(legs[4].size(), 1u);
}

TEST(LeaveAtStrongest, TakesTheFirstStrongestTheShorterWay) {
  const LoopWalk w = square();
  std::vector<std::optional<double>> r(16, -60.0);
  r[3] = -40.0;
  r[13] = -40.0;  // a tie: the first reading wins
  auto leave = leave_at_strongest(w, r);
  EXPECT_TRUE(leave.measured);
  EXPECT_EQ(leave.sample, 3u);
  EXPECT_TRUE(leave.forward);
  EXPECT_EQ(leave.path.back(), w.sample_points[3]);
  EXPECT_NEAR(length(w.loop.back(), leave.path), 750.0, 1e-9);

  r[3] = -60.0;  // now 13 (arc 3250) is best: 750 mm back against the loop
  leave = leave_at_strongest(w, r);
  EXPECT_EQ(leave.sample, 13u);
  EXPECT_FALSE(leave.forward);
  EXPECT_EQ(leave.path.back(), w.sample_points[13]);
  EXPECT_NEAR(length(w.loop.back(), leave.path), 750.0, 1e-9);
}

TEST(LeaveAtStrongest, SkipsPointsWithoutAReadingAndWithNoneLeavesWhereItMetTheLoop) {
  const LoopWalk w = square();
  std::vector<std::optional<double>> r(16, std::nullopt);
  auto leave = leave_at_strongest(w, r);
  EXPECT_FALSE(leave.measured);
  EXPECT_EQ(leave.sample, 0u);
  EXPECT_EQ(leave.path.back(), w.sample_points[0]);
  r[9] = -70.0;
  leave = leave_at_strongest(w, r);
  EXPECT_TRUE(leave.measured);
  EXPECT_EQ(leave.sample, 9u);
}

TEST(LeavePointsClearOf, DropsPointsNearALaterMoverButKeepsWhereTheLoopBegins) {
  const LoopWalk w = square();
  // A later robot drives along x = 1100 (100 mm right of the loop's east side) to (1100, 500).
  const std::vector<V> later{{1100, -500}, {1100, 500}};
  const LoopWalk kept = leave_points_clear_of(w, {&later}, 160.0);
  // Points of the east side with y <= 500 + 160 and the corners near it go.
  for (const auto& p : kept.sample_points) {
    const bool near = p.x() >= 940 && p.y() <= 660;
    EXPECT_FALSE(near) << p.transpose();
  }
  EXPECT_EQ(kept.sample_points.front(), w.sample_points.front());
  EXPECT_EQ(kept.sample_points.size(), kept.sample_arcs_mm.size());
  EXPECT_LT(kept.sample_points.size(), w.sample_points.size());
  EXPECT_EQ(leave_points_clear_of(w, {&later}, 0.0).sample_points.size(), 16u);
}

// hand_made_test's U trap, a robot inside, a target below.
PlanningProblem u_trap_problem() {
  PlanningOptions o;
  o.strategy = StaticStrategy::kStrategy2;
  o.collision_avoidance = false;
  o.robot_radius_mm = 80;
  return PlanningProblem(ObstacleMap(rectangle(0, 0, 5000, 5000), {testing::u_trap()}), o);
}

TEST(MeasuredWalk, WithoutAFieldThePlanEndsWithTheLoopForTheRobotToMeasure) {
  const auto problem = u_trap_problem();
  Rng rng(1);
  const auto plan = plan_iteration(problem, {{2500, 2500}}, {{2500, 1500}}, Sampler{}, rng);
  const auto& rp = plan.robots[0];
  EXPECT_EQ(rp.decision, StaticDecision::kStrategy2);
  EXPECT_TRUE(rp.leave_measured);
  ASSERT_TRUE(rp.walk.has_value());
  EXPECT_FALSE(rp.final_value_dbm.has_value());
  EXPECT_EQ(rp.final_target_mm, rp.walk->loop.back());
  ASSERT_EQ(rp.waypoints_mm.size(), rp.walk_loop_start + rp.walk->loop.size());
  for (std::size_t i = 0; i < rp.walk->loop.size(); ++i) {
    EXPECT_EQ(rp.waypoints_mm[rp.walk_loop_start + i], rp.walk->loop[i]);
  }
  ASSERT_EQ(rp.boundary_samples.size(), rp.walk->sample_points.size());
  for (const auto& s : rp.boundary_samples) EXPECT_TRUE(std::isnan(s.value_dbm));
}

TEST(MeasuredWalk, ReadingsOfTheFieldLeaveWhereInProcessBug1GoesBitForBit) {
  const auto problem = u_trap_problem();
  const Sampler field = [](const V& p) { return -(p - V(2300, 1000)).norm() / 100.0; };
  Rng a(1), b(1);
  const auto measured = plan_iteration(problem, {{2500, 2500}}, {{2500, 1500}}, Sampler{}, a);
  const auto in_process = plan_iteration(problem, {{2500, 2500}}, {{2500, 1500}}, field, b);
  const auto& walk = *measured.robots[0].walk;
  std::vector<std::optional<double>> readings;
  for (const auto& p : walk.sample_points) readings.emplace_back(field(p));
  const LeaveChoice leave = leave_at_strongest(walk, readings);
  std::vector<V> driven = measured.robots[0].waypoints_mm;
  for (const auto& p : leave.path) {
    if (p != driven.back()) driven.push_back(p);
  }
  EXPECT_EQ(driven, in_process.robots[0].waypoints_mm);
  EXPECT_EQ(driven.back(), in_process.robots[0].final_target_mm);
}

}  // namespace
}  // namespace swarm::planning
