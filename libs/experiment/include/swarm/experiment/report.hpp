#pragma once
// Results of experiment sets as the paper prints them (a table with avgGbest, stdGbest, avgI,
// avgTotalD, plus success rate and wall time, and the paper's values beside ours when the file
// has them) and as JSON, one object per set.
#include <iosfwd>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "swarm/experiment/experiment_file.hpp"
#include "swarm/experiment/runner.hpp"

namespace swarm::experiment {

struct SetOutcome {
  const ExperimentSet* set = nullptr;
  SetSummary summary;
};

struct FileOutcome {
  const ExperimentFile* file = nullptr;
  std::vector<SetOutcome> sets;
};

/// The table header, for a file, and one line per set.
void print_table(std::ostream& out, const FileOutcome& outcome);

/// {"set", "runs", "avg_gbest", "std_gbest", "avg_iterations", "avg_total_distance_mm",
///  "success_rate", "seconds"} (Gbest in positive dB, success_rate a fraction in [0, 1]), plus
///  "obstacle_strategy" (1 or 2) for sets run with obstacles.
nlohmann::json to_json(const SetOutcome& outcome);
/// All sets of all files, in order, as one array.
nlohmann::json to_json(const std::vector<FileOutcome>& outcomes);

}  // namespace swarm::experiment
