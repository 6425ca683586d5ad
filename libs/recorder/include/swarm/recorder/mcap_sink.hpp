#pragma once
// The recorder's MCAP output (live recording and `export --format mcap`): one channel per topic
// with message encoding "cdr" (the payload as it came off the wire, encapsulation header included),
// one schema per type with encoding "omgidl" holding its IDL text, log time = receive stamp,
// publish time = source stamp, and one "run" metadata record per run.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include "swarm/recording/mcap_writer.hpp"
#include "swarm/recording/recording.hpp"

namespace swarm::recorder {

class McapSink {
 public:
  /// Creates `file`; an existing file or one that cannot be written is an InputError naming it.
  explicit McapSink(const std::filesystem::path& file);
  ~McapSink();
  McapSink(const McapSink&) = delete;
  McapSink& operator=(const McapSink&) = delete;

  /// The channel of a topic, added on first use. `idl` = the IDL text ("" = this build's schema).
  std::uint16_t channel(const std::string& topic, const std::string& type_name,
                        const std::string& idl = "");
  void write(std::uint16_t channel, const std::vector<std::uint8_t>& cdr, std::int64_t receive_ns,
             std::int64_t source_ns);
  /// Written as "run" metadata at close (run_id, seed, software version, configuration, ...).
  void note_run(const swarm::recording::RunRow& run);
  void close();
  const std::filesystem::path& path() const { return path_; }
  std::uint64_t messages() const { return writer_->message_count(); }

 private:
  std::filesystem::path path_;
  std::ofstream file_;
  std::unique_ptr<swarm::recording::McapWriter> writer_;
  std::map<std::string, std::uint16_t> schemas_;   // by IDL type name
  std::map<std::string, std::uint16_t> channels_;  // by topic
  std::map<std::string, swarm::recording::RunRow> runs_;
  bool closed_ = false;
};

/// `recording.sqlite` -> `recording.mcap` (the MCAP file written beside a SQLite recording).
std::filesystem::path mcap_beside(const std::filesystem::path& sqlite_file);

/// Merges a run's fields into `into` (fields empty in `run` keep their value), as upsert_run does.
void merge_run(swarm::recording::RunRow& into, const swarm::recording::RunRow& run);

}  // namespace swarm::recorder
