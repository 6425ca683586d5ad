// The paper's findings that the default map reproduces (docs/experiments.md lists the ones it
// does not, and why). 17 x 1000 runs: well under a second.
#include <gtest/gtest.h>

#include <map>

#include "swarm/experiment/experiment_file.hpp"
#include "swarm/experiment/runner.hpp"

namespace swarm::experiment {
namespace {

std::map<int, SetSummary> run_paper_sets() {
  std::map<int, SetSummary> out;
  const std::string dir = std::string(SWARM_SOURCE_DIR) + "/deploy/experiments/";
  for (const char* name : {"paper-table1.json", "paper-table2.json", "paper-table3.json"}) {
    const ExperimentFile f = load_experiment(dir + name);
    for (const auto& s : f.sets) {
      out[s.id] = summarise(run_many(s.params, *f.field, s.seed, s.runs), *f.field,
                            s.success_tolerance_db, 0.0);
    }
  }
  return out;
}

TEST(Reproduction, PaperFindingsOnTheDefaultMap) {
  const auto r = run_paper_sets();
  ASSERT_EQ(r.size(), 17u);
  // Table I: exploration costs distance: avgTotalD rises with w1 (sets 1-4) ...
  for (int s = 1; s < 4; ++s) {
    EXPECT_LT(r.at(s).avg_total_distance_mm, r.at(s + 1).avg_total_distance_mm) << s;
  }
  // ... and buys quality from w1 = 2 to 4 (set 4, w1 = 5, does not improve further here).
  EXPECT_GT(r.at(1).avg_gbest_db, r.at(2).avg_gbest_db);
  EXPECT_GT(r.at(2).avg_gbest_db, r.at(3).avg_gbest_db);
  EXPECT_GT(r.at(1).std_gbest_db, r.at(2).std_gbest_db);
  EXPECT_GT(r.at(2).std_gbest_db, r.at(3).std_gbest_db);
  // Doubling v_max raises avgTotalD (sets 5, 6 against 1, 2; and 11, 12 against 8, 9).
  EXPECT_GT(r.at(5).avg_total_distance_mm, 1.5 * r.at(1).avg_total_distance_mm);
  EXPECT_GT(r.at(6).avg_total_distance_mm, 1.5 * r.at(2).avg_total_distance_mm);
  EXPECT_GT(r.at(11).avg_total_distance_mm, 1.4 * r.at(8).avg_total_distance_mm);
  EXPECT_GT(r.at(12).avg_total_distance_mm, 1.4 * r.at(9).avg_total_distance_mm);
  // Table II: constriction at v_max 500 is worse than inertia weight, and improves as K rises.
  for (int c = 7; c <= 10; ++c) {
    for (int i = 1; i <= 4; ++i) EXPECT_GT(r.at(c).avg_gbest_db, r.at(i).avg_gbest_db) << c << i;
  }
  for (int c = 7; c < 10; ++c) {
    EXPECT_GT(r.at(c).avg_gbest_db, r.at(c + 1).avg_gbest_db) << c;
    EXPECT_GT(r.at(c).std_gbest_db, r.at(c + 1).std_gbest_db) << c;
    EXPECT_LT(r.at(c).avg_total_distance_mm, r.at(c + 1).avg_total_distance_mm) << c;
  }
  // Doubling v_max improves constriction markedly (sets 11, 12 against 8, 9).
  EXPECT_LT(r.at(11).avg_gbest_db, r.at(8).avg_gbest_db);
  EXPECT_LT(r.at(12).avg_gbest_db, r.at(9).avg_gbest_db);
  // Table III: SPSO with 12 seekers finds the maximum in at least 99 % of runs with the ring and
  // the adaptive random topologies (the fully connected one reaches 98.9 %: see the docs).
  for (int s : {13, 15, 16, 17}) EXPECT_GE(r.at(s).success_rate, 0.99) << s;
  EXPECT_GE(r.at(14).success_rate, 0.98);
}

}  // namespace
}  // namespace swarm::experiment
