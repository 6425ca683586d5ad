// The obstacle-aware mover (Table IV): executed positions never inside obstacles, every driven
// segment free, detours counted in the distance, Strategy 2 told the value it measured,
// deterministic for any thread count; and obstacle-free runs exactly as before.
#include "swarm/experiment/obstacle_mover.hpp"

#include <gtest/gtest.h>

#include "swarm/core/error.hpp"
#include "swarm/experiment/experiment_file.hpp"
#include "swarm/experiment/runner.hpp"
#include "swarm/field/synthetic.hpp"
#include "swarm/planning/scenario.hpp"
#include "swarm/pso/params.hpp"

namespace swarm::experiment {
namespace {

const std::filesystem::path kSource(SWARM_SOURCE_DIR);

std::shared_ptr<const planning::PlanningProblem> default_problem(int strategy) {
  planning::PlanningOptions o;
  o.collision_avoidance = false;
  o.strategy =
      strategy == 1 ? planning::StaticStrategy::kStrategy1 : planning::StaticStrategy::kStrategy2;
  return std::make_shared<const planning::PlanningProblem>(
      planning::load_obstacle_map(kSource / "deploy/maps/default-obstacles.json"), o);
}

const ExperimentFile& table4() {
  static const ExperimentFile f = load_experiment(kSource / "deploy/experiments/paper-table4.json");
  return f;
}

const ExperimentSet& set(int id) {
  for (const auto& s : table4().sets) {
    if (s.id == id) return s;
  }
  throw std::runtime_error("no set " + std::to_string(id));
}

double polyline_length(const std::vector<Eigen::Vector2d>& line) {
  double d = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) d += (line[i] - line[i - 1]).norm();
  return d;
}

// Wraps an ObstacleMover and checks every plan as the run goes.
class CheckingMover final : public Mover {
 public:
  explicit CheckingMover(std::shared_ptr<const planning::PlanningProblem> p) : inner_(p) {}
  void place(std::vector<Eigen::Vector2d>& initial) override { inner_.place(initial); }
  void begin_run(std::uint64_t seed, const std::vector<Eigen::Vector2d>& initial) override {
    inner_.begin_run(seed, initial);
  }
  void move(const MoveRequest& r, const field::Field& field, MoveOutcome& out) override {
    inner_.move(r, field, out);
    const auto& plan = inner_.last_plan();
    r.active.for_each([&](int k) {
      const auto& rp = plan.robots[static_cast<std::size_t>(k)];
      if (rp.decision == planning::StaticDecision::kStrategy1) ++random_steps;
      if (rp.decision != planning::StaticDecision::kStrategy2) return;
      ++bug1;
      // The value the PSO gets (the runner samples the field at the executed position) is the
      // strongest reading on the boundary, taken at exactly that point.
      ASSERT_TRUE(rp.final_value_dbm.has_value());
      EXPECT_EQ(*rp.final_value_dbm, field.rssi_dbm(out.executed[k]));
      double strongest = -1e300;
      for (const auto& s : rp.boundary_samples) strongest = std::max(strongest, s.value_dbm);
      EXPECT_EQ(*rp.final_value_dbm, strongest);
      EXPECT_GT(out.distance_mm[k], (out.executed[k] - (*r.from)[k]).norm());  // went round
    });
  }
  ObstacleMover inner_;
  int bug1 = 0;
  int random_steps = 0;
};

void expect_runs_respect_obstacles(const ExperimentSet& s, int runs, bool strategy2) {
  const field::Field& field = *table4().field;
  const planning::PlanningProblem& problem = *s.planning;
  auto mover = std::make_unique<CheckingMover>(s.planning);
  CheckingMover* checking = mover.get();
  RunWorkspace ws(s.params, field, std::move(mover), s.rssi_resolution_db);
  for (int r = 0; r < runs; ++r) {
    RunTrace trace;
    const RunResult result = ws.run(pso::run_seed(s.seed, static_cast<std::uint64_t>(r)), &trace);
    double driven = 0.0;
    for (std::size_t k = 0; k < trace.paths.size(); ++k) {
      for (const auto& p : trace.paths[k]) {
        ASSERT_TRUE(problem.point_is_free(p))
            << "set " << s.id << " run " << r << " robot " << k << " at " << p.transpose();
      }
      const auto& route = trace.routes[k];
      ASSERT_GE(route.size(), trace.paths[k].size());
      EXPECT_EQ(route.back(), trace.paths[k].back());
      for (std::size_t i = 1; i < route.size(); ++i) {
        ASSERT_TRUE(problem.segment_is_free(route[i - 1], route[i]))
            << "set " << s.id << " run " << r << " robot " << k << " segment " << i;
      }
      driven += polyline_length(route);
    }
    // avgTotalD counts what was driven: every detour and circumnavigation.
    EXPECT_NEAR(result.total_distance_mm, driven, 1e-6 * driven);
  }
  EXPECT_EQ(checking->inner_.planning_failures(), 0);
  if (strategy2) {
    EXPECT_GT(checking->bug1, 0) << "no run hit an obstacle: the test checked nothing";
    EXPECT_EQ(checking->random_steps, 0);
  } else {
    EXPECT_GT(checking->random_steps, 0);
    EXPECT_EQ(checking->bug1, 0);
  }
}

TEST(ObstacleMover, InertiaStrategy1StaysOutOfObstacles) {
  expect_runs_respect_obstacles(set(18), 40, false);
}
TEST(ObstacleMover, InertiaStrategy2StaysOutOfObstacles) {
  expect_runs_respect_obstacles(set(19), 40, true);
}
TEST(ObstacleMover, SpsoStrategy1StaysOutOfObstacles) {
  expect_runs_respect_obstacles(set(20), 20, false);
}
TEST(ObstacleMover, SpsoStrategy2StaysOutOfObstacles) {
  expect_runs_respect_obstacles(set(21), 20, true);
}

TEST(ObstacleMover, Strategy2CountsBoundaryReadingsAsSamples) {
  const ExperimentSet& s = set(19);
  RunWorkspace ws(s.params, *table4().field, movers_for(s)());
  long long extra = 0;
  for (int r = 0; r < 20; ++r) {
    const RunResult result = ws.run(pso::run_seed(s.seed, static_cast<std::uint64_t>(r)));
    extra += result.samples - s.params.swarm_size * (result.iterations + 1);
  }
  EXPECT_GT(extra, 0);
}

TEST(ObstacleMover, PlacementInsideAnObstacleMovesToTheNearestFreePoint) {
  const auto problem = default_problem(1);
  ObstacleMover mover(problem);
  // Inside the west L's long arm (x 1000-1150): the nearest free point is just west or east.
  // Just inside the arena's corner: moved by about the clearance. A free point stays.
  std::vector<Eigen::Vector2d> points{{1060.0, 2200.0}, {0.2, 0.3}, {2500.0, 2500.0}};
  const auto drawn = points;
  mover.place(points);
  for (const auto& p : points) EXPECT_TRUE(problem->point_is_free(p)) << p.transpose();
  EXPECT_LT((points[0] - drawn[0]).norm(), 60.0 + problem->clearance_mm() + 1.0);
  EXPECT_LT((points[1] - drawn[1]).norm(), 3.0);
  EXPECT_EQ(points[2], drawn[2]);
  EXPECT_EQ(mover.relocated_placements(), 2);
}

TEST(ObstacleMover, NearestFreePointIsNearest) {
  const auto problem = default_problem(2);
  // Inside the south triangle near its base (y = 900): out through the base.
  const Eigen::Vector2d p(2500.0, 910.0);
  const Eigen::Vector2d q = nearest_free_point(*problem, p);
  EXPECT_TRUE(problem->point_is_free(q));
  EXPECT_NEAR(q.x(), 2500.0, 1.0);
  EXPECT_LT(q.y(), 900.0 - problem->clearance_mm() + 1e-9);
  EXPECT_GT(q.y(), 900.0 - problem->clearance_mm() - 1.0);
}

TEST(ObstacleMover, RefusesCollisionAvoidance) {
  planning::PlanningOptions o;  // collision_avoidance defaults to true
  const auto problem = std::make_shared<const planning::PlanningProblem>(
      planning::load_obstacle_map(kSource / "deploy/maps/default-obstacles.json"), o);
  EXPECT_THROW(ObstacleMover mover(problem), InputError);
}

TEST(ObstacleMover, ResultsDoNotDependOnThreadCount) {
  for (int id : {18, 21}) {
    const ExperimentSet& s = set(id);
    RunOptions one, two;
    one.threads = 1;
    two.threads = 2;
    one.movers = two.movers = movers_for(s);
    const auto a = run_many(s.params, *table4().field, s.seed, 40, one);
    const auto b = run_many(s.params, *table4().field, s.seed, 40, two);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].gbest_db, b[i].gbest_db) << id << " run " << i;
      EXPECT_EQ(a[i].gbest_mm, b[i].gbest_mm) << id << " run " << i;
      EXPECT_EQ(a[i].total_distance_mm, b[i].total_distance_mm) << id << " run " << i;
      EXPECT_EQ(a[i].iterations, b[i].iterations) << id << " run " << i;
      EXPECT_EQ(a[i].samples, b[i].samples) << id << " run " << i;
    }
    // And a replay of one run (the pictures' way) gives the Monte Carlo's result.
    RunWorkspace ws(s.params, *table4().field, movers_for(s)());
    RunTrace trace;
    const RunResult r = ws.run(pso::run_seed(s.seed, 7), &trace);
    EXPECT_EQ(r.gbest_mm, a[7].gbest_mm);
    EXPECT_EQ(r.total_distance_mm, a[7].total_distance_mm);
  }
}

TEST(ObstacleMover, ObstaclesChangeTheRunsAndStrategiesDiffer) {
  // Same seeds with and without obstacles: the obstacles must make a difference, and so must
  // the strategy (otherwise the mover would not be in the loop).
  const ExperimentSet& s1 = set(18);
  const ExperimentSet& s2 = set(19);
  RunWorkspace free_floor(s1.params, *table4().field, nullptr);
  RunWorkspace strategy1(s1.params, *table4().field, movers_for(s1)());
  RunWorkspace strategy2(s2.params, *table4().field, movers_for(s2)());
  double d0 = 0, d1 = 0, d2 = 0;
  for (int r = 0; r < 20; ++r) {
    const auto seed = pso::run_seed(1, static_cast<std::uint64_t>(r));
    d0 += free_floor.run(seed).total_distance_mm;
    d1 += strategy1.run(seed).total_distance_mm;
    d2 += strategy2.run(seed).total_distance_mm;
  }
  EXPECT_NE(d0, d1);
  EXPECT_NE(d1, d2);
}

// --- obstacle-free runs are what they were ---------------------------------------------------

TEST(ObstacleFree, FilesWithoutObstaclesUseIdealRobots) {
  const ExperimentFile f = load_experiment(kSource / "deploy/experiments/paper-table1.json");
  EXPECT_EQ(f.obstacles, nullptr);
  for (const auto& s : f.sets) {
    EXPECT_EQ(s.obstacle_strategy, 0);
    EXPECT_EQ(s.planning, nullptr);
    EXPECT_FALSE(static_cast<bool>(movers_for(s)));
  }
}

TEST(ObstacleFree, RunsBitIdenticalToDrivingTheEngineStraight) {
  // The runner with ideal robots (and with a trace, which now records routes too) must equal
  // the engine driven by hand: placement as drawn, executed = target, distance the straight
  // line, one sample per robot per iteration.
  const ExperimentFile f = load_experiment(kSource / "deploy/experiments/paper-table3.json");
  const ExperimentSet& s = f.sets[1];
  const field::Field& field = *f.field;
  RunWorkspace ws(s.params, field, nullptr);
  for (int r = 0; r < 10; ++r) {
    const auto seed = pso::run_seed(s.seed, static_cast<std::uint64_t>(r));
    RunTrace trace;
    const RunResult traced = ws.run(seed, &trace);
    const RunResult plain = ws.run(seed);
    pso::Engine e(s.params, search_box(field), seed);
    double distance = 0.0;
    for (int k = 0; k < e.size(); ++k) {
      const Eigen::Vector2d p = e.target(k);
      e.tell(k, p, -field.rssi_dbm(p));
    }
    while (!e.finished()) {
      for (int k = 0; k < e.size(); ++k) {
        const Eigen::Vector2d from = e.position(k), to = e.target(k);
        distance += (to - from).norm();
        e.tell(k, to, -field.rssi_dbm(to));
      }
    }
    for (const RunResult* x : {&traced, &plain}) {
      EXPECT_EQ(x->gbest_db, e.gbest_cost());
      EXPECT_EQ(x->gbest_mm, e.gbest_position());
      EXPECT_EQ(x->iterations, e.completed_iterations());
      EXPECT_EQ(x->total_distance_mm, distance);
      EXPECT_EQ(x->samples, s.params.swarm_size * (x->iterations + 1));
    }
    for (std::size_t k = 0; k < trace.paths.size(); ++k) EXPECT_EQ(trace.routes[k], trace.paths[k]);
  }
}

}  // namespace
}  // namespace swarm::experiment
