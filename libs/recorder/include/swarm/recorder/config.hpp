#pragma once
// swarm-recorder's configuration (--config FILE, see services/recorder/recorder.example.json);
// the command line's --output, --format and --clock-hz go on top of it.
#include <filesystem>
#include <string>
#include <vector>

#include "swarm/core/config.hpp"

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

}  // namespace swarm::recorder
