#pragma once
// `swarm-recorder export`: a recording (or one run of it) as JSON lines, CSV, MCAP or a survey
// CSV (export_survey.hpp), read from the SQLite file alone: no DDS.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace swarm::recorder {

struct ExportOptions {
  std::filesystem::path recording;
  std::string run_id;               ///< "" = all runs
  std::vector<std::string> topics;  ///< "" = all topics
  std::string format = "json";      ///< "json" (JSON lines), "csv", "mcap" or "survey"
  std::filesystem::path out;        ///< "" = stdout (required for mcap and survey)
};
/// Returns the number of messages written.
std::int64_t export_run(const ExportOptions& options);
/// export_run for format "mcap" (export_mcap.cpp).
std::int64_t export_mcap(const ExportOptions& options);

}  // namespace swarm::recorder
