// Property tests over thousands of seeded random scenarios (random convex and concave obstacles,
// random starts, PSO-like and arbitrary targets, all three strategies): every plan must keep its
// segments out of the expanded obstacles and inside the arena, its end points 2R apart, and a
// robot moving in its turn 2R from every robot standing still.
#include <gtest/gtest.h>

#include <iostream>

#include "swarm/core/error.hpp"
#include "swarm/planning/repairs.hpp"
#include "test_support.hpp"

namespace swarm::planning {
namespace {

using testing::V;
constexpr double kArena = 5000.0;

Sampler source_field() {
  return [](const V& p) {
    return -30.0 - 20.0 * std::log10(1.0 + (p - V(2500, 2500)).norm() / 1000.0);
  };
}

double polyline_distance(const std::vector<V>& a, const std::vector<V>& b) {
  const auto seg = [](const std::vector<V>& l, std::size_t i) {
    return std::make_pair(l[i], l[std::min(i + 1, l.size() - 1)]);
  };
  double d = 1e300;
  for (std::size_t i = 0; i + 1 < std::max<std::size_t>(a.size(), 2); ++i) {
    for (std::size_t j = 0; j + 1 < std::max<std::size_t>(b.size(), 2); ++j) {
      const auto [p, q] = seg(a, i);
      const auto [r, s] = seg(b, j);
      d = std::min(d, testing::segment_segment(p, q, r, s));
    }
  }
  return d;
}

/// Parallel move slots (repairs.hpp, SlotRule::kParallel) of a sequential plan: robots that share
/// a slot keep 2R apart wherever each is on its drive, robots whose drives come closer move in
/// turn order, and the iteration takes no longer than one robot at a time.
std::string check_parallel_slots(const SwarmMoves& plan, double two_r) {
  std::vector<char> moves(plan.robots.size(), 1);
  const auto one = one_turn_per_robot(plan, moves, two_r);
  const auto par = one_turn_per_robot(plan, moves, two_r, SlotRule::kParallel);
  std::vector<std::size_t> rank(plan.robots.size());
  for (std::size_t i = 0; i < plan.robots.size(); ++i) rank[i] = one.slot[i];
  for (std::size_t a = 0; a < par.drive.size(); ++a) {
    for (std::size_t b = a + 1; b < par.drive.size(); ++b) {
      const double d = polyline_distance(par.drive[a], par.drive[b]);
      if (d >= two_r - 1e-6) continue;
      if (par.slot[a] == par.slot[b]) {
        return "robots " + std::to_string(a) + " and " + std::to_string(b) + " share slot " +
               std::to_string(par.slot[a]) + " but come " + std::to_string(d) + " mm close";
      }
      if ((rank[a] < rank[b]) != (par.slot[a] < par.slot[b])) {
        return "robots " + std::to_string(a) + " and " + std::to_string(b) +
               " cross but move against their turn order";
      }
    }
  }
  if (slot_makespan_s(par, 1.0) > slot_makespan_s(one, 1.0) + 1e-9) return "parallel is slower";
  return "";
}

struct Counts {
  int scenarios = 0;
  int sequential = 0;
  int strategy_used = 0;
  int arranged = 0;
  int changed = 0;
};

void run_properties(bool collision_avoidance, int maps, int per_map, int max_robots,
                    Counts& counts) {
  const StaticStrategy strategies[] = {StaticStrategy::kStrategy1, StaticStrategy::kStrategy2,
                                       StaticStrategy::kNone};
  for (int m = 0; m < maps; ++m) {
    std::mt19937_64 map_rng(1000 + static_cast<std::uint64_t>(m));
    const int obstacle_count = 3 + static_cast<int>(testing::u01(map_rng) * 10);
    ObstacleMap map(rectangle(0, 0, kArena, kArena),
                    testing::random_obstacles(map_rng, obstacle_count, kArena));
    for (StaticStrategy strategy : strategies) {
      PlanningOptions o;
      o.strategy = strategy;
      o.collision_avoidance = collision_avoidance;
      o.robot_radius_mm = 80.0;
      const PlanningProblem problem(map, o);
      for (int s = 0; s < per_map; ++s) {
        std::mt19937_64 rng(77 * static_cast<std::uint64_t>(m) +
                            13 * static_cast<std::uint64_t>(s) +
                            static_cast<std::uint64_t>(strategy));
        const int n = 1 + static_cast<int>(testing::u01(rng) * max_robots);
        const auto starts =
            testing::random_starts(rng, problem, n, kArena, 2 * o.robot_radius_mm + 1e-3);
        std::vector<V> targets;
        for (const auto& st : starts) {
          if (testing::u01(rng) < 0.7) {
            const double a = testing::uniform(rng, 0, 2 * testing::kPi);
            targets.push_back(st + testing::uniform(rng, 0, 900) * V(std::cos(a), std::sin(a)));
          } else {
            targets.emplace_back(testing::uniform(rng, -200, kArena + 200),
                                 testing::uniform(rng, -200, kArena + 200));
          }
        }
        const SwarmMoves plan = plan_iteration(problem, starts, targets, source_field(), rng);
        const std::string problem_text = testing::check_plan(problem, starts, plan, 0.0, kArena);
        ASSERT_EQ(problem_text, "")
            << "map " << m << " strategy " << to_string(strategy) << " scenario " << s;
        if (plan.mode == MoveMode::kSequential) {
          ASSERT_EQ(check_parallel_slots(plan, 2 * o.robot_radius_mm), "")
              << "map " << m << " strategy " << to_string(strategy) << " scenario " << s;
        }
        ++counts.scenarios;
        counts.sequential += plan.mode == MoveMode::kSequential;
        counts.arranged += plan.arrangement_sweeps > 0;
        for (const auto& rp : plan.robots) {
          counts.strategy_used += rp.decision != StaticDecision::kClear;
          counts.changed += rp.target_changed;
        }
      }
    }
  }
}

TEST(PlanningProperties, RealRobotsThousandsOfRandomScenarios) {
  Counts counts;
  run_properties(true, 40, 35, 14, counts);
  std::cout << counts.scenarios << " scenarios, " << counts.sequential << " sequential, "
            << counts.arranged << " arranged, " << counts.strategy_used
            << " robots with a strategy, " << counts.changed << " targets changed\n";
  EXPECT_EQ(counts.scenarios, 40 * 3 * 35);
  // The generator must actually exercise the interesting stages, or the test proves little.
  EXPECT_GT(counts.sequential, counts.scenarios / 20);
  EXPECT_GT(counts.arranged, counts.scenarios / 50);
  EXPECT_GT(counts.strategy_used, counts.scenarios / 10);
}

TEST(PlanningProperties, PointRobotsRandomScenarios) {
  Counts counts;
  run_properties(false, 30, 15, 12, counts);
  EXPECT_EQ(counts.scenarios, 30 * 3 * 15);
  EXPECT_GT(counts.strategy_used, counts.scenarios / 10);
}

TEST(PlanningProperties, CrowdedScenariosStaySeparated) {
  // Many robots, targets bunched together near the source: Algorithm 2 and the sequential moves
  // under pressure.
  Counts counts;
  for (int s = 0; s < 60; ++s) {
    std::mt19937_64 rng(5000 + static_cast<std::uint64_t>(s));
    ObstacleMap map(rectangle(0, 0, kArena, kArena), testing::random_obstacles(rng, 6, kArena));
    PlanningOptions o;
    o.strategy = s % 2 ? StaticStrategy::kStrategy1 : StaticStrategy::kNone;
    const PlanningProblem problem(map, o);
    const auto starts = testing::random_starts(rng, problem, 40, kArena, 161.0);
    std::vector<V> targets;
    for (std::size_t i = 0; i < starts.size(); ++i) {
      targets.emplace_back(2500 + testing::uniform(rng, -300, 300),
                           2500 + testing::uniform(rng, -300, 300));
    }
    const SwarmMoves plan = plan_iteration(problem, starts, targets, source_field(), rng);
    ASSERT_EQ(testing::check_plan(problem, starts, plan, 0.0, kArena), "") << "scenario " << s;
    counts.arranged += plan.arrangement_sweeps > 0;
  }
  EXPECT_EQ(counts.arranged, 60);
}

TEST(PlanningProperties, SameSeedSamePlanBitForBit) {
  std::mt19937_64 map_rng(4);
  ObstacleMap map(rectangle(0, 0, kArena, kArena), testing::random_obstacles(map_rng, 10, kArena));
  for (StaticStrategy strategy : {StaticStrategy::kStrategy1, StaticStrategy::kStrategy2}) {
    PlanningOptions o;
    o.strategy = strategy;
    const PlanningProblem problem(map, o);
    std::mt19937_64 setup(9);
    const auto starts = testing::random_starts(setup, problem, 12, kArena, 170.0);
    std::vector<V> targets;
    for (std::size_t i = 0; i < starts.size(); ++i)
      targets.emplace_back(testing::uniform(setup, 0, kArena), testing::uniform(setup, 0, kArena));
    std::mt19937_64 a(42), b(42);
    const SwarmMoves pa = plan_iteration(problem, starts, targets, source_field(), a);
    const SwarmMoves pb = plan_iteration(problem, starts, targets, source_field(), b);
    ASSERT_EQ(pa.turn_order, pb.turn_order);
    for (std::size_t i = 0; i < starts.size(); ++i) {
      ASSERT_EQ(pa.robots[i].waypoints_mm.size(), pb.robots[i].waypoints_mm.size());
      for (std::size_t k = 0; k < pa.robots[i].waypoints_mm.size(); ++k) {
        EXPECT_EQ(pa.robots[i].waypoints_mm[k].x(), pb.robots[i].waypoints_mm[k].x());
        EXPECT_EQ(pa.robots[i].waypoints_mm[k].y(), pb.robots[i].waypoints_mm[k].y());
      }
    }
    EXPECT_EQ(a(), b());  // the same number of draws
  }
}

}  // namespace
}  // namespace swarm::planning
