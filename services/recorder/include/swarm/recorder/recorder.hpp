#pragma once
// swarm-recorder: record every topic of the system into a SQLite file, an MCAP file or both; export
// a run as CSV, JSON lines or MCAP; replay a run back onto the topics.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "swarm/core/config.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::recorder {

struct RecorderConfig {
  std::filesystem::path output;     ///< the file to create ("" = recordings/<run-id>.sqlite)
  std::string format = "sqlite";    ///< "sqlite", "mcap" or "both" (MCAP beside the SQLite file)
  std::vector<std::string> topics;  ///< topic names to record (empty = every topic of idl/)
  int batch_ms = 50;                ///< commit interval: a crash loses at most this much
  double clock_hz = 1.0;            ///< clock ticks recorded per second at most (0 = none)
  int queue_mb = 256;               ///< memory for samples not yet written; beyond it, dropped
  int domain = 0;
  std::string run_id;
};

/// Checks a --format value; an unknown one is an InputError naming `where`.
void check_format(const std::string& format, const std::string& where);

RecorderConfig parse_config(const swarm::ConfigNode& root);

struct RecordSummary {
  std::filesystem::path file;                  ///< the SQLite recording ("" when format is mcap)
  std::filesystem::path mcap_file;             ///< the MCAP recording ("" when format is sqlite)
  std::map<std::string, std::int64_t> counts;  ///< messages written per topic
  std::uint64_t dropped = 0;        ///< samples lost because the queue was full (should be 0)
  std::uint64_t undecodable = 0;    ///< samples whose bytes did not decode (not written)
  std::uint64_t clock_skipped = 0;  ///< clock ticks left out by clock_hz (by design)
  /// Samples the readers never got, per topic (writers' sequence gaps: table drops).
  std::map<std::string, std::uint64_t> lost;
};

/// Records until SIGINT/SIGTERM or --duration.
RecordSummary record(const RecorderConfig& config, const swarm::service::CommonOptions& options);

struct ExportOptions {
  std::filesystem::path recording;
  std::string run_id;               ///< "" = all runs
  std::vector<std::string> topics;  ///< "" = all topics
  std::string format = "json";      ///< "json" (JSON lines), "csv" or "mcap"
  std::filesystem::path out;        ///< "" = stdout (required for mcap)
};
/// Returns the number of messages written.
std::int64_t export_run(const ExportOptions& options);
/// export_run for format "mcap" (export_mcap.cpp).
std::int64_t export_mcap(const ExportOptions& options);

struct ReplayOptions {
  std::filesystem::path recording;
  std::string run_id;
  std::vector<std::string> topics;
  double speed = 1.0;                   ///< 1 = recorded timing, 0 = as fast as possible
  double wait_for_subscribers_s = 5.0;  ///< at most this long for every topic's first reader
  std::string time_base = "receive";    ///< pace by "receive" or "source" stamps
  bool hold = false;  ///< stay at the end (steerable) until q or SIGINT instead of exiting
};
/// Returns the number of messages replayed.
std::int64_t replay(const ReplayOptions& options, const swarm::service::CommonOptions& common);

}  // namespace swarm::recorder
