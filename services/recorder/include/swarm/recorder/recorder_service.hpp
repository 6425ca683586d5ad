#pragma once
// swarm-recorder as a service: every topic of the system (or the configured ones) read raw and
// written into a SQLite file, an MCAP file or both, in batches, until stop(), SIGINT/SIGTERM or
// --duration. Its health goes out as every service's does (ServiceContext).
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "swarm/recorder/config.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::recorder {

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

class RecorderService {
 public:
  /// Joins the domain, then creates the output files (a bad start leaves no file behind) and
  /// starts reading. A bad format or an existing output file is an InputError.
  RecorderService(const RecorderConfig& config, const swarm::service::CommonOptions& options);
  ~RecorderService();
  RecorderService(const RecorderService&) = delete;
  RecorderService& operator=(const RecorderService&) = delete;

  /// Records until stop(), SIGINT/SIGTERM or --duration; closes the files and says what it wrote.
  RecordSummary run();
  /// From any thread.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::recorder
