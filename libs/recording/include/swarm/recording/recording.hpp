#pragma once
// A recording: one SQLite file (WAL mode while recording) holding runs, topics (with each type's
// IDL text, so the file describes itself) and every message with its source and receive stamps,
// the payload as JSON (queryable with sqlite3's json functions) and as CDR (byte-exact replay).
// Schema in docs/recording.md.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace swarm::recording {

/// A floor map a run named, as its files (swarm/map/map_file.hpp reads them back).
struct MapRow {
  std::string digest;     ///< fnv1a64 over both files, as the run's world names it
  std::string yaml_name;  ///< the YAML file's name (no folder)
  std::vector<std::uint8_t> yaml;
  std::string image_name;  ///< the image's name as the YAML names it
  std::vector<std::uint8_t> image;
};

/// Thrown on SQLite failures (disk full, corrupt file); bad paths are InputErrors.
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MessageRow {
  std::int64_t id = 0;
  std::string topic;
  std::string type_name;
  std::string run_id;
  std::optional<std::int64_t> robot_id;
  std::int64_t source_stamp_ns = 0;
  std::int64_t receive_stamp_ns = 0;
  std::string writer_guid;
  std::string payload_json;
  std::vector<std::uint8_t> payload_cdr;
};

struct TopicRow {
  std::string name;
  std::string type_name;
  std::string idl;  ///< the type's IDL text ("" in recordings made before schema version 2)
};

struct RunRow {
  std::string run_id;
  std::int64_t started_ns = 0;
  std::optional<std::int64_t> ended_ns;
  std::optional<std::uint64_t> seed;
  std::string software_version;
  std::string git_commit;
  std::string host;
  std::string config_json;
};

/// Samples a recorder's reader never got from one writer of a topic (table drops).
struct DropRow {
  std::string topic;
  std::string writer_guid;
  std::uint64_t received = 0;
  std::uint64_t lost = 0;                ///< sequence numbers the writer skipped for this reader
  std::uint64_t reader_sample_lost = 0;  ///< the topic reader's Fast DDS sample-lost count
};

class Recording {
 public:
  enum class Mode { kCreate, kAppend, kReadOnly };
  /// Create: a new file (an existing file is an InputError, nothing is overwritten);
  /// Append: open or create; ReadOnly: an existing file.
  Recording(const std::filesystem::path& file, Mode mode);
  ~Recording();
  Recording(const Recording&) = delete;
  Recording& operator=(const Recording&) = delete;

  const std::filesystem::path& path() const { return path_; }

  /// The id of a topic, inserted on first use (with its type's IDL text, when given).
  std::int64_t topic_id(const std::string& name, const std::string& type_name,
                        const std::string& idl = "");
  /// Inserts or updates a run (fields that are empty/nullopt in `run` are kept as stored).
  /// Keeps a floor map's files (once per digest).
  void store_map(const MapRow& map);
  /// The maps kept, by digest (none in recordings made before maps were kept).
  std::vector<MapRow> maps() const;
  void upsert_run(const RunRow& run);
  void end_run(const std::string& run_id, std::int64_t ended_ns);
  /// Writes messages in one transaction (the recorder batches: a crash loses at most one batch).
  void insert(const std::vector<MessageRow>& rows);
  /// Sets the drop counts of a run (one transaction; rows of other writers are kept).
  void upsert_drops(const std::string& run_id, const std::vector<DropRow>& rows,
                    std::int64_t now_ns);
  /// The drop counts of a run (every run when empty); none in a recording made before them.
  std::vector<DropRow> drops(const std::string& run_id = "") const;

  std::vector<RunRow> runs() const;
  std::map<std::string, std::int64_t> counts_by_topic(const std::string& run_id = "") const;
  /// Visits messages in receive order; empty filters match all.
  void for_each_message(const std::string& run_id, const std::vector<std::string>& topics,
                        const std::function<void(const MessageRow&)>& visit) const;
  /// Every topic of the recording, in the order they were first recorded.
  std::vector<TopicRow> topics() const;
  std::int64_t message_count() const;
  /// Result of PRAGMA integrity_check ("ok" when the file is sound).
  std::string integrity_check() const;

 private:
  void exec(const char* sql) const;
  bool has_topic_idl() const;
  std::filesystem::path path_;
  bool writable_ = false;
  bool topic_idl_ = false;  // topics.idl exists (schema version 2)
  sqlite3* db_ = nullptr;
  std::map<std::string, std::int64_t> topic_ids_;
};

}  // namespace swarm::recording
