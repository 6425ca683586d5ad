#pragma once
// swarm-experiment --noise-sweep: the same sets run at several noise levels (sensor.noise_db), so
// a lab sees where a variant breaks: a table of the truth-judged success per set and level, and
// the picture of success against noise.
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "swarm/experiment/runner.hpp"

namespace swarm::experiment {

/// One set across the noise levels, in the order they were given.
struct SweepSeries {
  int set_id = 0;
  std::string label;
  std::vector<double> noise_db;     ///< the level of each point (the sensor's resolved figure)
  std::vector<SetSummary> summary;  ///< the set's statistics at that level
};

/// "set  parameters  0 dB  2 dB ..." with the success rate (and the estimate's error) per level.
void print_sweep_table(std::ostream& out, const std::vector<SweepSeries>& series,
                       double tolerance_db);

/// Success (judged by the truth) against noise, one line per set.
void save_sweep_svg(const std::vector<SweepSeries>& series, const std::string& title,
                    const std::filesystem::path& file);

}  // namespace swarm::experiment
