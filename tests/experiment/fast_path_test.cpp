// RunWorkspace's fast path (ideal robots, no trace: Engine::run_ideal with the grid lookup
// inline) against its general loop (the same IdealMover driven through Mover::move and tell(),
// taken when a trace is recorded): every variant, confinement and topology, exact and rounded
// readings, a grid field and a non-grid one; every figure of a run equal bit for bit.
#include <gtest/gtest.h>

#include "run_comparison.hpp"
#include "swarm/experiment/runner.hpp"
#include "swarm/field/synthetic.hpp"
#include "swarm/field/theoretical.hpp"

namespace swarm::experiment {
namespace {

using testing::expect_same_run;

std::vector<pso::Params> every_configuration() {
  std::vector<pso::Params> all;
  using pso::Variant;
  for (Variant v : {Variant::kOriginal, Variant::kInertia, Variant::kConstriction,
                    Variant::kSpso2006, Variant::kSpso2011}) {
    for (pso::Topology t :
         {pso::Topology::kFull, pso::Topology::kRing, pso::Topology::kAdaptiveRandom}) {
      for (pso::Confinement c : {pso::Confinement::kPaper, pso::Confinement::kSpso}) {
        const bool spso = v == Variant::kSpso2006 || v == Variant::kSpso2011;
        if (c == pso::Confinement::kSpso && !spso) continue;  // the SPSO variants' own rule only
        all.push_back(testing::variant_params(v, t, c));
      }
    }
  }
  return all;
}

TEST(RunnerFastPath, SameResultsAsTheGeneralLoop) {
  const field::FieldPtr grid = field::default_map();
  // Eq. (1) is not a grid: the fast path reads it through the Field interface.
  const field::FieldPtr theory = field::make_theoretical(field::TheoreticalParams{});
  int compared = 0;
  for (const field::Field* f : {grid.get(), theory.get()}) {
    for (const pso::Params& params : every_configuration()) {
      for (double resolution : {0.0, 1.0}) {
        RunWorkspace ws(params, *f, nullptr, resolution);
        for (std::uint64_t run = 0; run < 4; ++run) {
          SCOPED_TRACE(pso::describe(params) + " " + std::string(pso::to_string(params.topology)) +
                       " " + std::string(pso::to_string(params.confinement)) + " resolution " +
                       std::to_string(resolution) + " run " + std::to_string(run) + " on " +
                       f->describe());
          const std::uint64_t seed = pso::run_seed(42, run);
          RunTrace trace;
          const RunResult general = ws.run(seed, &trace);
          const RunResult fast = ws.run(seed);
          expect_same_run(fast, general);
          EXPECT_EQ(trace.gbest_db.back(), fast.gbest_db);
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 2 * 21 * 2 * 4);
}

}  // namespace
}  // namespace swarm::experiment
