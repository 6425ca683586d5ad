#pragma once
// `swarm-experiment --advise FIELD`: which settings to use on one floor. Runs the paper's sets
// (Tables I-III), the surrogate search and a small sweep (swarm size 3-12, each variant's main
// parameter) on the field with the same seeds, then ranks them by success rate (within the
// tolerance of the field's maximum; Wilson 95 % interval), with avgI, the average distance
// driven and the Pareto front of success against distance.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "swarm/experiment/runner.hpp"

namespace swarm::experiment {

struct AdviceCandidate {
  std::string name;  ///< "set 2", "surrogate", "sweep"
  std::string label;
  pso::Params params;
};

struct AdviceRow {
  AdviceCandidate candidate;
  SetSummary summary;
  double ci_low = 0.0, ci_high = 0.0;  ///< Wilson 95 % interval of the success rate
  bool pareto = false;                 ///< no other row has at least its success with less distance
};

/// Wilson score interval of a success rate (z = 1.96: 95 %).
void wilson_interval(int successes, int runs, double& low, double& high, double z = 1.96);

/// The candidates: the sets of `paper_files` (Tables I-III) with their parameters, the surrogate
/// (both acquisitions) and the sweep. `box` checks every sweep set.
std::vector<AdviceCandidate> advice_candidates(
    const std::vector<std::filesystem::path>& paper_files, const field::FieldPtr& field);

/// Runs every candidate `runs` times (seeds pso::run_seed(seed, r), the same for all) and
/// returns the rows ranked (success rate, then distance), the Pareto front marked.
/// progress(done, total) counts runs over all candidates.
std::vector<AdviceRow> advise(const std::vector<AdviceCandidate>& candidates,
                              const field::Field& field, int runs, std::uint64_t seed,
                              double tolerance_db, int threads,
                              const std::function<void(int, int)>& progress);

/// Marks the rows on the Pareto front of success rate (higher is better) against average
/// distance (lower is better).
void mark_pareto(std::vector<AdviceRow>& rows);

void print_advice(std::ostream& out, const std::vector<AdviceRow>& rows, const field::Field& field,
                  int runs, double tolerance_db);

/// Success rate against average distance, every row a point, the front joined by a line.
void save_advice_svg(const std::vector<AdviceRow>& rows, const std::string& title,
                     const std::filesystem::path& file);

}  // namespace swarm::experiment
