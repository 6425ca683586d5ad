// RunWorkspace::run_batch (four runs at a time in AVX2 lanes where the CPU has them) against
// run() of each seed (the scalar fast path): every variant, topology and confinement, exact and
// rounded readings, swarms of 1 to 12, termination by stall and by the iteration cap at
// different iterations in different lanes, and batches that leave lanes idle. Every figure of
// every run equal bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "run_comparison.hpp"
#include "swarm/experiment/experiment_file.hpp"
#include "swarm/experiment/runner.hpp"
#include "swarm/field/survey.hpp"
#include "swarm/field/synthetic.hpp"
#include "swarm/field/theoretical.hpp"

namespace swarm::experiment {
namespace {

using testing::expect_same_run;

bool cpu_has_avx2() { return __builtin_cpu_supports("avx2"); }

TEST(LaneRunner, SameResultsAsOneRunAtATime) {
  const field::FieldPtr grid = field::default_map();
  using pso::Variant;
  int compared = 0, in_lanes = 0;
  for (Variant v : {Variant::kOriginal, Variant::kInertia, Variant::kConstriction,
                    Variant::kSpso2006, Variant::kSpso2011}) {
    for (pso::Topology t :
         {pso::Topology::kFull, pso::Topology::kRing, pso::Topology::kAdaptiveRandom}) {
      for (pso::Confinement c : {pso::Confinement::kPaper, pso::Confinement::kSpso}) {
        const bool spso = v == Variant::kSpso2006 || v == Variant::kSpso2011;
        if (c == pso::Confinement::kSpso && !spso) continue;
        for (int swarm : {1, 2, 5, 12}) {
          for (double resolution : {0.0, 1.0}) {
            pso::Params params = testing::variant_params(v, t, c);
            params.swarm_size = swarm;
            // Short stalls and a low cap, so lanes end at different iterations, by both rules.
            params.stall_iterations = 6;
            params.max_iterations = 25;
            RunWorkspace ws(params, *grid, nullptr, resolution);
            const bool lanes_expected = cpu_has_avx2() && t != pso::Topology::kAdaptiveRandom;
            EXPECT_EQ(ws.uses_lanes(), lanes_expected) << pso::describe(params);
            in_lanes += ws.uses_lanes() ? 1 : 0;
            // 11 runs from run 3 on: two full rounds of lanes and a last one with idle lanes.
            std::vector<RunResult> batch(11);
            ws.run_batch(7, 3, 14, batch.data());
            for (int r = 3; r < 14; ++r) {
              SCOPED_TRACE(pso::describe(params) + " " + std::string(pso::to_string(t)) + " " +
                           std::string(pso::to_string(c)) + " swarm " + std::to_string(swarm) +
                           " resolution " + std::to_string(resolution) + " run " +
                           std::to_string(r));
              const RunResult single = ws.run(pso::run_seed(7, static_cast<std::uint64_t>(r)));
              expect_same_run(batch[static_cast<std::size_t>(r - 3)], single);
              ++compared;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(compared, 21 * 4 * 2 * 11);
  if (cpu_has_avx2()) {
    EXPECT_EQ(in_lanes,
              7 * 2 * 4 * 2);  // (variant, confinement) x full/ring x swarms x resolutions
  }
}

TEST(LaneRunner, EndsByStallAndByCapInTheSameBatch) {
  // Lanes end at different iterations and for different reasons, and are refilled: the runs of
  // one batch must still each equal their single run.
  const field::FieldPtr grid = field::default_map();
  pso::Params params = pso::Params::inertia_weight(2.0);
  params.stall_iterations = 5;
  params.max_iterations = 12;
  RunWorkspace ws(params, *grid, nullptr, 1.0);
  std::vector<RunResult> batch(64);
  ws.run_batch(3, 0, 64, batch.data());
  int stalled = 0, capped = 0;
  std::vector<int> iterations;
  for (int r = 0; r < 64; ++r) {
    const RunResult single = ws.run(pso::run_seed(3, static_cast<std::uint64_t>(r)));
    expect_same_run(batch[static_cast<std::size_t>(r)], single);
    stalled += single.stop == pso::StopReason::kStalled ? 1 : 0;
    capped += single.stop == pso::StopReason::kIterationCap ? 1 : 0;
    iterations.push_back(single.iterations);
  }
  EXPECT_GT(stalled, 0);
  EXPECT_GT(capped, 0);
  EXPECT_NE(*std::min_element(iterations.begin(), iterations.end()),
            *std::max_element(iterations.begin(), iterations.end()));
}

TEST(LaneRunner, StopsAfterOneMoveWhenTheCapIsOne) {
  const field::FieldPtr grid = field::default_map();
  pso::Params params = pso::Params::constriction_factor();
  params.max_iterations = 1;
  RunWorkspace ws(params, *grid, nullptr);
  std::vector<RunResult> batch(6);
  ws.run_batch(1, 0, 6, batch.data());
  for (int r = 0; r < 6; ++r) {
    const RunResult single = ws.run(pso::run_seed(1, static_cast<std::uint64_t>(r)));
    expect_same_run(batch[static_cast<std::size_t>(r)], single);
    EXPECT_EQ(batch[static_cast<std::size_t>(r)].iterations, 1);
    EXPECT_EQ(batch[static_cast<std::size_t>(r)].samples, 2 * params.swarm_size);
  }
}

TEST(LaneRunner, ThePaperSetsRunByTheToolEqualTheirRunsOneByOne) {
  // Tables I-III (sets 1-17: inertia, constriction, SPSO 2011 with 12 robots; 1000 runs each) as
  // swarm-experiment runs them (run_many on two threads: chunks of lanes, or the scalar path for
  // the adaptive random topology) against one scalar run per seed.
  const std::string dir = std::string(SWARM_SOURCE_DIR) + "/deploy/experiments/";
  int sets = 0;
  for (const char* name : {"paper-table1.json", "paper-table2.json", "paper-table3.json"}) {
    const ExperimentFile f = load_experiment(dir + name);
    for (const auto& s : f.sets) {
      RunOptions options;
      options.threads = 2;
      const std::vector<RunResult> tool = run_many(s.params, *f.field, s.seed, s.runs, options);
      RunWorkspace ws(s.params, *f.field, nullptr);
      ASSERT_EQ(tool.size(), static_cast<std::size_t>(s.runs));
      int differing = 0;
      for (int r = 0; r < s.runs; ++r) {
        const RunResult single = ws.run(pso::run_seed(s.seed, static_cast<std::uint64_t>(r)));
        const RunResult& t = tool[static_cast<std::size_t>(r)];
        differing += t.gbest_db != single.gbest_db || t.gbest_mm != single.gbest_mm ||
                             t.iterations != single.iterations ||
                             t.total_distance_mm != single.total_distance_mm ||
                             t.samples != single.samples || t.stop != single.stop
                         ? 1
                         : 0;
      }
      EXPECT_EQ(differing, 0) << "set " << s.id;
      ++sets;
    }
  }
  EXPECT_EQ(sets, 17);
}

TEST(LaneRunner, MeasuredSurveysOfEveryShapeGiveTheSameRuns) {
  // The shared surveys become grids of other sizes than the default map's (not square, another
  // step), so the lanes' gather indices are checked on rows of another length.
  for (const char* name : {"flat-ble-a1.csv", "flat-ble-a2.csv"}) {
    const field::FieldPtr survey =
        field::load_survey(std::filesystem::path(SWARM_SHARED_DIR) / "data" / "surveys" / name);
    for (pso::Params params :
         {pso::Params::inertia_weight(3.0), pso::Params::constriction_factor()}) {
      for (double resolution : {0.0, 1.0}) {
        RunWorkspace ws(params, *survey, nullptr, resolution);
        EXPECT_EQ(ws.uses_lanes(), cpu_has_avx2()) << name;
        std::vector<RunResult> batch(40);
        ws.run_batch(5, 0, 40, batch.data());
        for (int r = 0; r < 40; ++r) {
          SCOPED_TRACE(std::string(name) + " " + pso::describe(params) + " run " +
                       std::to_string(r));
          expect_same_run(batch[static_cast<std::size_t>(r)],
                          ws.run(pso::run_seed(5, static_cast<std::uint64_t>(r))));
        }
      }
    }
  }
}

TEST(LaneRunner, FieldsThatAreNotGridsTakeTheScalarPath) {
  const field::FieldPtr theory = field::make_theoretical(field::TheoreticalParams{});
  RunWorkspace ws(pso::Params::constriction_factor(), *theory, nullptr);
  EXPECT_FALSE(ws.uses_lanes());
  std::vector<RunResult> batch(5);
  ws.run_batch(2, 0, 5, batch.data());
  for (int r = 0; r < 5; ++r) {
    expect_same_run(batch[static_cast<std::size_t>(r)],
                    ws.run(pso::run_seed(2, static_cast<std::uint64_t>(r))));
  }
}

}  // namespace
}  // namespace swarm::experiment
