#pragma once
// swarm-recorder: record every topic of the system into a SQLite file; export a run as CSV or JSON
// lines; replay a run back onto the topics.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "swarm/core/config.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::recorder {

struct RecorderConfig {
  std::filesystem::path output;        ///< the SQLite file to create ("" = recordings/<run-id>.sqlite)
  std::vector<std::string> topics;     ///< topic names to record (empty = every topic of idl/)
  int batch_ms = 50;                   ///< commit interval: a crash loses at most this much
  int domain = 0;
  std::string run_id;
};

RecorderConfig parse_config(const swarm::ConfigNode& root);

struct RecordSummary {
  std::filesystem::path file;
  std::map<std::string, std::int64_t> counts;  ///< messages per topic
};

/// Records until SIGINT/SIGTERM or --duration.
RecordSummary record(const RecorderConfig& config, const swarm::service::CommonOptions& options);

struct ExportOptions {
  std::filesystem::path recording;
  std::string run_id;               ///< "" = all runs
  std::vector<std::string> topics;  ///< "" = all topics
  std::string format = "json";      ///< "json" (JSON lines) or "csv"
  std::filesystem::path out;        ///< "" = stdout
};
/// Returns the number of messages written.
std::int64_t export_run(const ExportOptions& options);

struct ReplayOptions {
  std::filesystem::path recording;
  std::string run_id;
  std::vector<std::string> topics;
  double speed = 1.0;  ///< 1 = recorded timing, 0 = as fast as possible
  double wait_for_subscribers_s = 2.0;
};
/// Returns the number of messages replayed.
std::int64_t replay(const ReplayOptions& options, const swarm::service::CommonOptions& common);

}  // namespace swarm::recorder
