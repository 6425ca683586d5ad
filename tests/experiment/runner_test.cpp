// The in-process runner: the same loop as driving the engine by hand, movers plugged in,
// statistics, and results independent of the number of threads.
#include "swarm/experiment/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "swarm/field/synthetic.hpp"

namespace swarm::experiment {
namespace {

field::FieldPtr map() { return field::default_map(); }

TEST(Runner, SameAsDrivingTheEngineByHand) {
  // What the optimizer service does over DDS with ideal robots: ask, move, sample, tell.
  const field::FieldPtr f = map();
  const pso::Params params = pso::Params::inertia_weight(3.0);
  const std::uint64_t seed = 31;
  pso::Engine e(params, search_box(*f), seed);
  double distance = 0.0;
  while (!e.finished()) {
    std::vector<Eigen::Vector2d> from(params.swarm_size);
    for (int k = 0; k < e.size(); ++k) from[k] = e.position(k);
    const bool placement = e.iteration() == 0;
    for (int k = 0; k < e.size(); ++k) {
      const Eigen::Vector2d t = e.target(k);
      if (!placement) distance += (t - from[k]).norm();
      e.tell(k, t, -f->rssi_dbm(t));
    }
  }
  RunWorkspace ws(params, *f, nullptr);
  const RunResult r = ws.run(seed);
  EXPECT_EQ(r.gbest_db, e.gbest_cost());
  EXPECT_EQ(r.gbest_mm, e.gbest_position());
  EXPECT_EQ(r.iterations, e.completed_iterations());
  EXPECT_DOUBLE_EQ(r.total_distance_mm, distance);
  EXPECT_EQ(r.samples, params.swarm_size * (r.iterations + 1));
}

// A robot that only gets halfway each time, and samples once more on the way.
class HalfwayMover final : public Mover {
 public:
  void move(const MoveRequest& req, const field::Field& f, MoveOutcome& out) override {
    for (int k = 0; k < static_cast<int>(req.targets->size()); ++k) {
      if (!req.active.test(k)) continue;
      const Eigen::Vector2d& a = (*req.from)[k];
      out.executed[k] = a + 0.5 * ((*req.targets)[k] - a);
      out.distance_mm[k] = (out.executed[k] - a).norm();
      (void)f.rssi_dbm(a);
      ++out.extra_samples;
    }
  }
};

TEST(Runner, MoverDecidesTheExecutedPosition) {
  const field::FieldPtr f = map();
  const pso::Params params = pso::Params::inertia_weight(2.0);
  RunWorkspace ideal(params, *f, nullptr);
  RunWorkspace halfway(params, *f, std::make_unique<HalfwayMover>());
  RunTrace ti, th;
  const RunResult ri = ideal.run(5, &ti);
  const RunResult rh = halfway.run(5, &th);
  ASSERT_EQ(ti.paths[0][0], th.paths[0][0]);  // same placement
  EXPECT_NE(ti.paths[0][1], th.paths[0][1]);  // different first move
  EXPECT_EQ(rh.samples,
            params.swarm_size * (rh.iterations + 1) + params.swarm_size * rh.iterations);
  // The engine was told the executed positions: the trace's last points are the engine's.
  for (int k = 0; k < params.swarm_size; ++k) {
    EXPECT_EQ(th.paths[k].back(), halfway.engine().position(k));
    EXPECT_EQ(th.paths[k].size(), static_cast<std::size_t>(rh.iterations + 1));
  }
  double d = 0.0;
  for (const auto& path : th.paths) {
    for (std::size_t i = 1; i < path.size(); ++i) d += (path[i] - path[i - 1]).norm();
  }
  EXPECT_NEAR(rh.total_distance_mm, d, 1e-6 * d);
  EXPECT_NE(ri.total_distance_mm, rh.total_distance_mm);
}

TEST(Runner, TraceRecordsGbestPerIteration) {
  const field::FieldPtr f = map();
  RunWorkspace ws(pso::Params::spso(), *f, nullptr);
  RunTrace trace;
  const RunResult r = ws.run(9, &trace);
  ASSERT_EQ(trace.gbest_db.size(), static_cast<std::size_t>(r.iterations + 1));
  for (std::size_t i = 1; i < trace.gbest_db.size(); ++i) {
    EXPECT_LE(trace.gbest_db[i], trace.gbest_db[i - 1]);  // Gbest never gets worse
  }
  EXPECT_EQ(trace.gbest_db.back(), r.gbest_db);
  EXPECT_DOUBLE_EQ(r.gbest_db, -f->rssi_dbm(r.gbest_mm));
}

TEST(Runner, ResultsDoNotDependOnThreadCount) {
  const field::FieldPtr f = map();
  const pso::Params params =
      pso::Params::spso(pso::Variant::kSpso2011, pso::Topology::kAdaptiveRandom);
  RunOptions one, two, five;
  one.threads = 1;
  two.threads = 2;
  five.threads = 5;
  const auto a = run_many(params, *f, 77, 101, one);
  const auto b = run_many(params, *f, 77, 101, two);
  const auto c = run_many(params, *f, 77, 101, five);
  ASSERT_EQ(a.size(), 101u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].gbest_db, b[i].gbest_db) << i;
    EXPECT_EQ(a[i].gbest_mm, c[i].gbest_mm) << i;
    EXPECT_EQ(a[i].total_distance_mm, b[i].total_distance_mm) << i;
    EXPECT_EQ(a[i].iterations, c[i].iterations) << i;
  }
  // Run r is run_seed(seed, r) whatever the batch.
  RunWorkspace ws(params, *f, nullptr);
  EXPECT_EQ(ws.run(pso::run_seed(77, 42)).gbest_mm, a[42].gbest_mm);
}

TEST(Runner, ProgressReachesTheTotal) {
  const field::FieldPtr f = map();
  RunOptions o;
  o.threads = 2;
  int last_done = -1, last_total = -1;
  o.progress = [&](int done, int total) {
    EXPECT_GE(done, last_done);
    last_done = done;
    last_total = total;
  };
  run_many(pso::Params::inertia_weight(2.0), *f, 1, 50, o);
  EXPECT_EQ(last_done, 50);
  EXPECT_EQ(last_total, 50);
}

TEST(Runner, ReadingsRoundedToTheResolution) {
  const field::FieldPtr f = map();
  RunWorkspace ws(pso::Params::inertia_weight(2.0), *f, nullptr, 1.0);
  RunTrace trace;
  ws.run(3, &trace);
  for (double g : trace.gbest_db) EXPECT_EQ(g, std::round(g));
}

TEST(Summary, StatisticsByHand) {
  const field::FieldPtr f = map();  // max -28 dBm: success is Gbest <= 28.5
  std::vector<RunResult> rs(3);
  rs[0].gbest_db = 28.0;
  rs[1].gbest_db = 28.4;
  rs[2].gbest_db = 29.6;
  rs[0].iterations = 30;
  rs[1].iterations = 40;
  rs[2].iterations = 50;
  rs[0].total_distance_mm = 1000;
  rs[1].total_distance_mm = 2000;
  rs[2].total_distance_mm = 6000;
  // Judged by the truth: the field at each estimate. Run 0's Gbest was a lucky reading (its
  // estimate lies where the field is 1 dB below the max); run 2's estimate is right although its
  // Gbest is not.
  rs[0].field_at_estimate_dbm = -29.0;
  rs[1].field_at_estimate_dbm = -28.4;
  rs[2].field_at_estimate_dbm = -28.1;
  rs[0].estimate_error_mm = 300;
  rs[1].estimate_error_mm = 100;
  rs[2].estimate_error_mm = 50;
  const SetSummary s = summarise(rs, *f, 0.5, 1.25);
  EXPECT_EQ(s.runs, 3);
  EXPECT_NEAR(s.avg_gbest_db, 28.666666666666667, 1e-12);
  // deviations -2/3, -4/15, 14/15: squares sum 0.44444 + 0.07111 + 0.87111 = 1.38667; / 2
  EXPECT_NEAR(s.std_gbest_db, std::sqrt(1.3866666666666667 / 2.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.avg_iterations, 40.0);
  EXPECT_DOUBLE_EQ(s.avg_total_distance_mm, 3000.0);
  EXPECT_DOUBLE_EQ(s.gbest_success_rate, 2.0 / 3.0);  // runs 0 and 1
  EXPECT_DOUBLE_EQ(s.success_rate, 2.0 / 3.0);        // runs 1 and 2
  EXPECT_DOUBLE_EQ(s.avg_estimate_error_mm, 150.0);
  EXPECT_EQ(s.avg_readings, -1.0);  // no sensor: not measured
  EXPECT_EQ(s.seconds, 1.25);
  rs[1].field_at_estimate_dbm = -28.6;
  EXPECT_DOUBLE_EQ(summarise(rs, *f, 0.5, 1.25).success_rate, 1.0 / 3.0);
}

}  // namespace
}  // namespace swarm::experiment
