// The surrogate variant through the Engine's ask/tell calls: it finds the maximum of a bumpy
// function, obeys Constraints 1 and 2, is deterministic, does not depend on the order of the
// reports, and a snapshot continues bit-identically.
#include "swarm/pso/surrogate.hpp"

#include <gtest/gtest.h>

#include <limits>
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

// The explorers' candidates: only where the model's mean is within explore_within of the best
// reading, or farther than cover_radius from every sample. The samples cover a 5 m square on a
// 500 mm lattice, strongest at (1000, 1000), except a 2 m hole in the far corner that nobody
// measured: UCB alone sends the explorers (the two robots left once three refine) into it.
struct HolePlan {
  std::vector<Eigen::Vector2d> explorer_targets;
  double best = 0.0;  ///< best reading, dBm
  GpModel model;
};
HolePlan plan_beside_the_hole(double explore_within, double cover_radius) {
  Params p = Params::surrogate_search();
  p.v_max_mm = 1e6;  // targets are then the chosen candidates themselves
  // A short length scale: the smooth cone would otherwise fit a long one, under which the hole's
  // centre, 1.5 m from the nearest sample, is no longer uncertain.
  p.length_scale_min = p.length_scale_max = 500.0;
  p.kappa = 6.0;  // optimism enough for the hole's sd to outweigh the strong readings' mean
  p.explore_within = explore_within;
  p.cover_radius = cover_radius;
  SurrogatePlanner planner;
  planner.reset(p, kBox);
  const Eigen::Vector2d strongest(1000, 1000);
  double best_cost = 1e9;
  for (double x = 0; x <= 5000; x += 500) {
    for (double y = 0; y <= 5000; y += 500) {
      if (x >= 3000 && y >= 3000) continue;  // the hole
      const double cost = 40.0 + (Eigen::Vector2d(x, y) - strongest).norm() / 200.0;
      planner.add(Eigen::Vector2d(x, y), cost);
      best_cost = std::min(best_cost, cost);
    }
  }
  // Three robots at the strong readings refine them; two beside the hole explore.
  const std::vector<Eigen::Vector2d> x = {
      {1000, 1000}, {2500, 2500}, {2500, 3000}, {1000, 2000}, {2000, 1000}};
  std::vector<Eigen::Vector2d> targets(x.size());
  planner.plan(x, Mask{}, best_cost, strongest, targets);
  HolePlan out{{}, -best_cost, planner.model()};
  out.explorer_targets = {targets[1], targets[2]};
  return out;
}
bool in_hole(const Eigen::Vector2d& t) { return t.x() > 3000 && t.y() > 3000; }

TEST(Surrogate, ExplorersStayNearTheBestReadingsUnlessNobodyMeasuredThere) {
  const HolePlan unlimited = plan_beside_the_hole(1000.0, 10.0);
  EXPECT_TRUE(in_hole(unlimited.explorer_targets[0]) || in_hole(unlimited.explorer_targets[1]))
      << "without the limit, UCB should send an explorer into the unmeasured corner";

  const HolePlan limited = plan_beside_the_hole(3.0, 1e6);
  for (const auto& t : limited.explorer_targets) {
    EXPECT_FALSE(in_hole(t)) << t.transpose();
    EXPECT_GE(limited.model.mean_at(t), limited.best - 3.0 - 1e-9) << t.transpose();
  }

  // The hole's centre is over 700 mm from every sample: with cover_radius 600 it stays open.
  const HolePlan covered = plan_beside_the_hole(3.0, 600.0);
  EXPECT_TRUE(in_hole(covered.explorer_targets[0]) || in_hole(covered.explorer_targets[1]));
}

// On a floor with a wall (x 2400-2600 mm, a door at y 4000-4600 mm): every target from iteration 1
// on is where a robot can stand, each step toward a goal on the far side goes by the door (the
// floor's stepper), never through the wall, and the search still ends at the maximum beyond it.
TEST(Surrogate, OnAFloorWithAWallTargetsStayReachableAndStepsGoByTheDoor) {
  auto in_wall = [](const Eigen::Vector2d& p) {
    return p.x() > 2400 && p.x() < 2600 && !(p.y() > 4000 && p.y() < 4600);
  };
  auto crosses_wall = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    for (int i = 0; i <= 100; ++i) {
      if (in_wall(a + (b - a) * (i / 100.0))) return true;
    }
    return false;
  };
  int stepped = 0;
  const Eigen::Vector2d door(2500, 4300);
  auto step = [&](const Eigen::Vector2d& from, const Eigen::Vector2d& goal, double max_mm) {
    ++stepped;
    // Through the door when the straight line crosses the wall: to a point in front of the door
    // on the robot's side, then to one on the far side, then on.
    const double side = from.x() <= 2400 ? -1.0 : from.x() >= 2600 ? 1.0 : 0.0;
    const Eigen::Vector2d front = door + Eigen::Vector2d(150.0 * side, 0.0);
    Eigen::Vector2d via = goal;
    if (crosses_wall(from, goal))
      via = (from - front).norm() > 1e-6 ? front : door - (front - door);
    const Eigen::Vector2d leg = via - from;
    return leg.norm() <= max_mm ? via : Eigen::Vector2d(from + leg * (max_mm / leg.norm()));
  };
  Params p = Params::surrogate_search();
  Engine e(p, kBox, 5);
  e.set_floor({[&](const Eigen::Vector2d& q) { return !in_wall(q); }, step, {}});
  // The robots start on the left of the wall; the maximum (3600, 1400) is on the right.
  auto cost = [](const Eigen::Vector2d& q) { return bumpy(q); };
  for (int k = 0; k < e.size(); ++k) {
    const Eigen::Vector2d start(400 + 300 * k, 600 + 200 * k);
    e.tell(k, start, cost(start));
  }
  while (!e.finished()) {
    for (int k = 0; k < e.size(); ++k) {
      EXPECT_FALSE(in_wall(e.target(k))) << e.target(k).transpose();
      EXPECT_FALSE(crosses_wall(e.position(k), e.target(k)))
          << e.position(k).transpose() << " -> " << e.target(k).transpose();
      EXPECT_LE((e.target(k) - e.position(k)).norm(), p.v_max_mm + 1e-9);
    }
    testing::step(e, cost);
  }
  EXPECT_GT(stepped, 0);
  EXPECT_LT((e.source_estimate() - Eigen::Vector2d(3600, 1400)).norm(), 500.0);
}

// With the floor's distances, "no sample within cover_radius" is measured along the floor: the
// room behind a wall (x 2400-2600 mm, its door at y 4000-4600 mm), whose near side lies within
// cover_radius of the readings on the wall's other side, is no longer covered by them, and its
// nodes are weighed as candidates; without the distances they are left out.
TEST(Surrogate, AlongTheFloorARoomBehindAWallIsNotCoveredByTheReadingsBeyondIt) {
  auto in_wall = [](const Eigen::Vector2d& p) {
    return p.x() > 2400 && p.x() < 2600 && !(p.y() > 4000 && p.y() < 4600);
  };
  const Eigen::Vector2d door(2500, 4300);
  auto way = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const bool crosses = (a.x() < 2500) != (b.x() < 2500);
    return crosses ? (a - door).norm() + (door - b).norm() : (a - b).norm();
  };
  int distance_calls = 0;
  auto distances = [&](const std::vector<Eigen::Vector2d>& sources,
                       const std::vector<Eigen::Vector2d>& targets) {
    ++distance_calls;
    std::vector<double> out(targets.size(), std::numeric_limits<double>::infinity());
    for (std::size_t t = 0; t < targets.size(); ++t) {
      if (in_wall(targets[t])) continue;
      for (const auto& s : sources) out[t] = std::min(out[t], way(s, targets[t]));
    }
    return out;
  };
  auto plan = [&](bool along_floor) {
    Params p = Params::surrogate_search();
    p.length_scale_min = p.length_scale_max = 500.0;
    p.explore_within = 3.0;
    p.cover_radius = 1500.0;
    SurrogatePlanner planner;
    planner.reset(p, kBox);
    planner.set_floor({[&](const Eigen::Vector2d& q) { return !in_wall(q); },
                       {},
                       along_floor ? SurrogatePlanner::Distances(distances) : nullptr});
    const Eigen::Vector2d strongest(1000, 1000);
    double best_cost = 1e9;
    for (double x = 0; x <= 2000; x += 500) {  // the left room only
      for (double y = 0; y <= 5000; y += 500) {
        const double cost = 40.0 + (Eigen::Vector2d(x, y) - strongest).norm() / 200.0;
        planner.add(Eigen::Vector2d(x, y), cost);
        best_cost = std::min(best_cost, cost);
      }
    }
    const std::vector<Eigen::Vector2d> x = {
        {1000, 1000}, {2000, 2000}, {2000, 3000}, {1000, 2000}, {2000, 1000}};
    std::vector<Eigen::Vector2d> targets(x.size());
    planner.plan(x, Mask{}, best_cost, strongest, targets);
    // Nodes of the right room within cover_radius of a reading in a straight line, far from the
    // door (the nodes by the door are within cover_radius of the readings along the floor too).
    int near_behind = 0, weighed = 0;
    for (int g = 0; g < planner.model().grid_size(); ++g) {
      const Eigen::Vector2d q = planner.model().grid_point(g);
      if (q.x() < 2600 || q.x() > 3400 || q.y() > 2500) continue;  // the door is 1.5 m on
      ++near_behind;
      if (planner.weighed(g)) ++weighed;
    }
    EXPECT_GT(near_behind, 10);
    return std::pair<int, int>{weighed, near_behind};
  };
  const auto straight = plan(false);
  EXPECT_EQ(distance_calls, 0);
  EXPECT_EQ(straight.first, 0) << "in a straight line the readings beyond the wall cover them";
  const auto along = plan(true);
  EXPECT_GT(distance_calls, 1);  // the samples' distances, and each explorer's
  EXPECT_EQ(along.first, along.second) << "along the floor every one of them is open";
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
  p.explore_within = -1.0;
  EXPECT_EQ(find_problem(p, kBox)->field, "explore_within");
  p = Params::surrogate_search();
  p.cover_radius = 0.0;
  EXPECT_EQ(find_problem(p, kBox)->field, "cover_radius");
  p = Params::surrogate_search();
  p.topology = Topology::kRing;
  EXPECT_EQ(find_problem(p, kBox)->field, "topology");
}

}  // namespace
}  // namespace swarm::pso
