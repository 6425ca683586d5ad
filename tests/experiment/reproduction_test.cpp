// The paper's findings on the default map, each asserted, for the experiment files' seed (1) and
// two more (2, 3): docs/experiments.md has the side-by-side table. 3 x 17 x 1000 runs: about
// 0.6 s of CPU time.
#include <gtest/gtest.h>

#include <map>

#include "swarm/experiment/experiment_file.hpp"
#include "swarm/experiment/runner.hpp"

namespace swarm::experiment {
namespace {

std::map<int, SetSummary> run_paper_sets(std::uint64_t seed) {
  std::map<int, SetSummary> out;
  const std::string dir = std::string(SWARM_SOURCE_DIR) + "/deploy/experiments/";
  for (const char* name : {"paper-table1.json", "paper-table2.json", "paper-table3.json"}) {
    const ExperimentFile f = load_experiment(dir + name);
    for (const auto& s : f.sets) {
      out[s.id] = summarise(run_many(s.params, *f.field, seed, s.runs), *f.field,
                            s.success_tolerance_db, 0.0);
    }
  }
  return out;
}

class Reproduction : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(Reproduction, PaperFindingsOnTheDefaultMap) {
  const auto r = run_paper_sets(GetParam());
  ASSERT_EQ(r.size(), 17u);
  for (const auto& [id, s] : r) ASSERT_EQ(s.runs, 1000) << id;
  // Table I: as w1 rises from 2 to 5 (sets 1-4), avgGbest and stdGbest fall and avgTotalD rises.
  for (int s = 1; s < 4; ++s) {
    EXPECT_GT(r.at(s).avg_gbest_db, r.at(s + 1).avg_gbest_db) << "set " << s;
    EXPECT_GT(r.at(s).std_gbest_db, r.at(s + 1).std_gbest_db) << "set " << s;
    EXPECT_LT(r.at(s).avg_total_distance_mm, r.at(s + 1).avg_total_distance_mm) << "set " << s;
  }
  // Doubling v_max raises avgTotalD (sets 5, 6 against 1, 2; and 11, 12 against 8, 9).
  EXPECT_GT(r.at(5).avg_total_distance_mm, 1.5 * r.at(1).avg_total_distance_mm);
  EXPECT_GT(r.at(6).avg_total_distance_mm, 1.5 * r.at(2).avg_total_distance_mm);
  EXPECT_GT(r.at(11).avg_total_distance_mm, 1.4 * r.at(8).avg_total_distance_mm);
  EXPECT_GT(r.at(12).avg_total_distance_mm, 1.4 * r.at(9).avg_total_distance_mm);
  // Table II: constriction at v_max 500 (sets 7-10) does worse than every inertia weight set
  // (1-6), and improves as K rises (K = 0.5, 0.73, 0.8, 0.9): avgGbest and stdGbest fall.
  for (int c = 7; c <= 10; ++c) {
    for (int i = 1; i <= 6; ++i)
      EXPECT_GT(r.at(c).avg_gbest_db, r.at(i).avg_gbest_db) << c << " " << i;
  }
  for (int c = 7; c < 10; ++c) {
    EXPECT_GT(r.at(c).avg_gbest_db, r.at(c + 1).avg_gbest_db) << "set " << c;
    EXPECT_GT(r.at(c).std_gbest_db, r.at(c + 1).std_gbest_db) << "set " << c;
    EXPECT_LT(r.at(c).avg_total_distance_mm, r.at(c + 1).avg_total_distance_mm) << "set " << c;
  }
  // Doubling v_max improves constriction (sets 11, 12 against 8, 9).
  EXPECT_LT(r.at(11).avg_gbest_db, r.at(8).avg_gbest_db);
  EXPECT_LT(r.at(12).avg_gbest_db, r.at(9).avg_gbest_db);
  // Table III: SPSO with 12 seekers finds the maximum (final Gbest within 0.5 dB of it) in at
  // least 99 % of runs with every topology.
  for (int s = 13; s <= 17; ++s) EXPECT_GE(r.at(s).success_rate, 0.99) << "set " << s;
}

INSTANTIATE_TEST_SUITE_P(Seeds, Reproduction, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace swarm::experiment
