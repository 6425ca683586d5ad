#include "swarm/recording/recording.hpp"

#include <sqlite3.h>

#include "swarm/core/error.hpp"

namespace swarm::recording {
namespace {

constexpr const char* kSchemaSql = R"sql(
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs (
  run_id TEXT PRIMARY KEY,
  started_ns INTEGER NOT NULL,
  ended_ns INTEGER,
  seed INTEGER,
  software_version TEXT NOT NULL DEFAULT '',
  git_commit TEXT NOT NULL DEFAULT '',
  host TEXT NOT NULL DEFAULT '',
  config_json TEXT NOT NULL DEFAULT ''
);
CREATE TABLE IF NOT EXISTS topics (
  topic_id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  type_name TEXT NOT NULL,
  idl TEXT NOT NULL DEFAULT ''
);
CREATE TABLE IF NOT EXISTS messages (
  id INTEGER PRIMARY KEY,
  topic_id INTEGER NOT NULL REFERENCES topics(topic_id),
  run_id TEXT NOT NULL DEFAULT '',
  robot_id INTEGER,
  source_stamp_ns INTEGER NOT NULL,
  receive_stamp_ns INTEGER NOT NULL,
  writer_guid TEXT NOT NULL DEFAULT '',
  payload_json TEXT NOT NULL,
  payload_cdr BLOB
);
-- Samples the recorder's readers never got, per run, topic and writer: sequence numbers a writer
-- skipped (swarm/dds/drop_counter.hpp) and the reader's Fast DDS sample-lost count (the same on
-- every writer row of a topic). Kept current while recording (once a second), so a crash loses
-- at most a second of it.
CREATE TABLE IF NOT EXISTS drops (
  run_id TEXT NOT NULL,
  topic TEXT NOT NULL,
  writer_guid TEXT NOT NULL,
  received INTEGER NOT NULL,
  lost INTEGER NOT NULL,
  reader_sample_lost INTEGER NOT NULL DEFAULT 0,
  updated_ns INTEGER NOT NULL,
  PRIMARY KEY (run_id, topic, writer_guid)
);
-- The floor maps the runs named (world.obstacles.map), as their files: the map_server YAML and its
-- image, byte for byte, keyed by the digest the run's world names (swarm/map/map_file.hpp). A
-- recording then shows where the walls were even where the map's files are gone.
CREATE TABLE IF NOT EXISTS maps (
  digest TEXT PRIMARY KEY,
  yaml_name TEXT NOT NULL,
  yaml BLOB NOT NULL,
  image_name TEXT NOT NULL,
  image BLOB NOT NULL
);
CREATE INDEX IF NOT EXISTS messages_by_topic ON messages(topic_id, receive_stamp_ns);
CREATE INDEX IF NOT EXISTS messages_by_run ON messages(run_id, receive_stamp_ns);
INSERT OR IGNORE INTO meta(key, value) VALUES ('schema_version', '2');
)sql";

// Schema version 2 added topics.idl (each topic type's IDL text: a recording describes itself).
// A version 1 file opened for writing gains the column; read-only, its topics read as IDL "".
constexpr const char* kUpgradeTo2 = R"sql(
ALTER TABLE topics ADD COLUMN idl TEXT NOT NULL DEFAULT '';
UPDATE meta SET value = '2' WHERE key = 'schema_version';
)sql";

struct Statement {
  Statement(sqlite3* db, const char* sql) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt, nullptr) != SQLITE_OK) {
      throw RecordingError(std::string("sqlite prepare failed: ") + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt); }
  sqlite3_stmt* stmt = nullptr;
};

std::string text(sqlite3_stmt* s, int col) {
  const unsigned char* t = sqlite3_column_text(s, col);
  return t ? reinterpret_cast<const char*>(t) : "";
}

void bind_text(sqlite3_stmt* s, int i, const std::string& v) {
  sqlite3_bind_text(s, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
}

}  // namespace

Recording::Recording(const std::filesystem::path& file, Mode mode)
    : path_(file), writable_(mode != Mode::kReadOnly) {
  std::error_code ec;
  const bool exists = std::filesystem::exists(file, ec);
  if (mode == Mode::kCreate && exists) {
    throw_input_error(file.string(), "", "recording already exists (choose another --output)");
  }
  if (mode == Mode::kReadOnly && !exists) throw_input_error(file.string(), "", "no such recording");
  if (mode != Mode::kReadOnly && file.has_parent_path() &&
      !std::filesystem::is_directory(file.parent_path(), ec)) {
    throw_input_error(file.string(), "", "folder does not exist");
  }
  const int flags =
      mode == Mode::kReadOnly ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(file.c_str(), &db_, flags | SQLITE_OPEN_FULLMUTEX, nullptr) != SQLITE_OK) {
    std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw_input_error(file.string(), "", "cannot open recording: " + why);
  }
  sqlite3_busy_timeout(db_, 2000);
  try {
    if (mode != Mode::kReadOnly) {
      // WAL: readers (export, a live sqlite3 shell) never block the recorder, and a killed
      // recorder leaves a consistent file holding every committed batch.
      exec("PRAGMA journal_mode=WAL;");
      exec("PRAGMA synchronous=NORMAL;");
      exec(kSchemaSql);
      if (!has_topic_idl()) exec(kUpgradeTo2);
    } else {
      Statement s(db_, "SELECT value FROM meta WHERE key='schema_version'");
      if (sqlite3_step(s.stmt) != SQLITE_ROW) {
        throw_input_error(file.string(), "", "not a swarm recording (no schema_version)");
      }
    }
    topic_idl_ = has_topic_idl();
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

Recording::~Recording() {
  if (!db_) return;
  // A clean close leaves one self-contained file: the WAL is checkpointed into it and the file
  // goes back to a rollback journal, so copying recording.sqlite alone copies everything, and
  // read-only openers (export, the launcher's pictures) leave no -wal/-shm files behind. Best
  // effort: with another connection open the switch fails, and WAL mode stays, still consistent.
  if (writable_) sqlite3_exec(db_, "PRAGMA journal_mode=DELETE;", nullptr, nullptr, nullptr);
  sqlite3_close(db_);
}

void Recording::exec(const char* sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    std::string why = err ? err : "unknown";
    sqlite3_free(err);
    if (why.find("file is not a database") != std::string::npos) {
      throw_input_error(path_.string(), "", "not an SQLite database");
    }
    throw RecordingError(path_.string() + ": " + why);
  }
}

bool Recording::has_topic_idl() const {
  Statement s(db_, "SELECT COUNT(*) FROM pragma_table_info('topics') WHERE name = 'idl'");
  return sqlite3_step(s.stmt) == SQLITE_ROW && sqlite3_column_int64(s.stmt, 0) > 0;
}

std::int64_t Recording::topic_id(const std::string& name, const std::string& type_name,
                                 const std::string& idl) {
  if (auto it = topic_ids_.find(name); it != topic_ids_.end()) return it->second;
  {
    Statement ins(db_, "INSERT OR IGNORE INTO topics(name, type_name, idl) VALUES (?, ?, ?)");
    bind_text(ins.stmt, 1, name);
    bind_text(ins.stmt, 2, type_name);
    bind_text(ins.stmt, 3, idl);
    sqlite3_step(ins.stmt);
  }
  if (!idl.empty()) {  // a topic first seen without its IDL (an upgraded file) gets it now
    Statement upd(db_, "UPDATE topics SET idl = ?2 WHERE name = ?1 AND idl = ''");
    bind_text(upd.stmt, 1, name);
    bind_text(upd.stmt, 2, idl);
    sqlite3_step(upd.stmt);
  }
  Statement sel(db_, "SELECT topic_id FROM topics WHERE name = ?");
  bind_text(sel.stmt, 1, name);
  if (sqlite3_step(sel.stmt) != SQLITE_ROW) throw RecordingError("cannot insert topic " + name);
  const std::int64_t id = sqlite3_column_int64(sel.stmt, 0);
  topic_ids_[name] = id;
  return id;
}

void Recording::store_map(const MapRow& map) {
  Statement s(db_,
              "INSERT OR IGNORE INTO maps(digest, yaml_name, yaml, image_name, image) "
              "VALUES (?, ?, ?, ?, ?)");
  bind_text(s.stmt, 1, map.digest);
  bind_text(s.stmt, 2, map.yaml_name);
  sqlite3_bind_blob(s.stmt, 3, map.yaml.data(), static_cast<int>(map.yaml.size()),
                    SQLITE_TRANSIENT);
  bind_text(s.stmt, 4, map.image_name);
  sqlite3_bind_blob(s.stmt, 5, map.image.data(), static_cast<int>(map.image.size()),
                    SQLITE_TRANSIENT);
  if (sqlite3_step(s.stmt) != SQLITE_DONE) {
    throw RecordingError(path_.string() + ": cannot store map " + map.digest + ": " +
                         sqlite3_errmsg(db_));
  }
}

std::vector<MapRow> Recording::maps() const {
  std::vector<MapRow> out;
  {  // a recording made before maps were kept has no table
    Statement t(db_, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = 'maps'");
    if (sqlite3_step(t.stmt) != SQLITE_ROW || sqlite3_column_int64(t.stmt, 0) == 0) return out;
  }
  Statement s(db_, "SELECT digest, yaml_name, yaml, image_name, image FROM maps ORDER BY digest");
  auto blob = [&](int col) {
    const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(s.stmt, col));
    return std::vector<std::uint8_t>(p, p + sqlite3_column_bytes(s.stmt, col));
  };
  while (sqlite3_step(s.stmt) == SQLITE_ROW) {
    MapRow m;
    m.digest = text(s.stmt, 0);
    m.yaml_name = text(s.stmt, 1);
    m.yaml = blob(2);
    m.image_name = text(s.stmt, 3);
    m.image = blob(4);
    out.push_back(std::move(m));
  }
  return out;
}

void Recording::upsert_run(const RunRow& run) {
  Statement s(db_, R"sql(
    INSERT INTO runs(run_id, started_ns, seed, software_version, git_commit, host, config_json)
    VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)
    ON CONFLICT(run_id) DO UPDATE SET
      seed = COALESCE(excluded.seed, runs.seed),
      software_version = CASE WHEN excluded.software_version = '' THEN runs.software_version
                              ELSE excluded.software_version END,
      git_commit = CASE WHEN excluded.git_commit = '' THEN runs.git_commit ELSE excluded.git_commit END,
      host = CASE WHEN excluded.host = '' THEN runs.host ELSE excluded.host END,
      config_json = CASE WHEN excluded.config_json = '' THEN runs.config_json
                         ELSE excluded.config_json END)sql");
  bind_text(s.stmt, 1, run.run_id);
  sqlite3_bind_int64(s.stmt, 2, run.started_ns);
  if (run.seed) {
    sqlite3_bind_int64(s.stmt, 3, static_cast<sqlite3_int64>(*run.seed));
  } else {
    sqlite3_bind_null(s.stmt, 3);
  }
  bind_text(s.stmt, 4, run.software_version);
  bind_text(s.stmt, 5, run.git_commit);
  bind_text(s.stmt, 6, run.host);
  bind_text(s.stmt, 7, run.config_json);
  if (sqlite3_step(s.stmt) != SQLITE_DONE) {
    throw RecordingError(std::string("cannot write run: ") + sqlite3_errmsg(db_));
  }
}

void Recording::end_run(const std::string& run_id, std::int64_t ended_ns) {
  Statement s(db_, "UPDATE runs SET ended_ns = ?2 WHERE run_id = ?1");
  bind_text(s.stmt, 1, run_id);
  sqlite3_bind_int64(s.stmt, 2, ended_ns);
  sqlite3_step(s.stmt);
}

void Recording::insert(const std::vector<MessageRow>& rows) {
  if (rows.empty()) return;
  exec("BEGIN");
  try {
    Statement s(db_, R"sql(INSERT INTO messages(topic_id, run_id, robot_id, source_stamp_ns,
        receive_stamp_ns, writer_guid, payload_json, payload_cdr) VALUES (?,?,?,?,?,?,?,?))sql");
    for (const auto& r : rows) {
      sqlite3_reset(s.stmt);
      sqlite3_bind_int64(s.stmt, 1, topic_id(r.topic, r.type_name));
      bind_text(s.stmt, 2, r.run_id);
      if (r.robot_id) {
        sqlite3_bind_int64(s.stmt, 3, *r.robot_id);
      } else {
        sqlite3_bind_null(s.stmt, 3);
      }
      sqlite3_bind_int64(s.stmt, 4, r.source_stamp_ns);
      sqlite3_bind_int64(s.stmt, 5, r.receive_stamp_ns);
      bind_text(s.stmt, 6, r.writer_guid);
      bind_text(s.stmt, 7, r.payload_json);
      if (r.payload_cdr.empty()) {
        sqlite3_bind_null(s.stmt, 8);
      } else {
        sqlite3_bind_blob(s.stmt, 8, r.payload_cdr.data(), static_cast<int>(r.payload_cdr.size()),
                          SQLITE_TRANSIENT);
      }
      if (sqlite3_step(s.stmt) != SQLITE_DONE) {
        throw RecordingError(std::string("cannot insert message: ") + sqlite3_errmsg(db_));
      }
    }
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<RunRow> Recording::runs() const {
  Statement s(db_,
              "SELECT run_id, started_ns, ended_ns, seed, software_version, git_commit, host, "
              "config_json FROM runs ORDER BY started_ns");
  std::vector<RunRow> out;
  while (sqlite3_step(s.stmt) == SQLITE_ROW) {
    RunRow r;
    r.run_id = text(s.stmt, 0);
    r.started_ns = sqlite3_column_int64(s.stmt, 1);
    if (sqlite3_column_type(s.stmt, 2) != SQLITE_NULL) r.ended_ns = sqlite3_column_int64(s.stmt, 2);
    if (sqlite3_column_type(s.stmt, 3) != SQLITE_NULL) {
      r.seed = static_cast<std::uint64_t>(sqlite3_column_int64(s.stmt, 3));
    }
    r.software_version = text(s.stmt, 4);
    r.git_commit = text(s.stmt, 5);
    r.host = text(s.stmt, 6);
    r.config_json = text(s.stmt, 7);
    out.push_back(std::move(r));
  }
  return out;
}

std::map<std::string, std::int64_t> Recording::counts_by_topic(const std::string& run_id) const {
  Statement s(db_,
              "SELECT t.name, COUNT(*) FROM messages m JOIN topics t USING(topic_id) "
              "WHERE (?1 = '' OR m.run_id = ?1) GROUP BY t.name");
  bind_text(s.stmt, 1, run_id);
  std::map<std::string, std::int64_t> out;
  while (sqlite3_step(s.stmt) == SQLITE_ROW) out[text(s.stmt, 0)] = sqlite3_column_int64(s.stmt, 1);
  return out;
}

void Recording::for_each_message(const std::string& run_id, const std::vector<std::string>& topics,
                                 const std::function<void(const MessageRow&)>& visit) const {
  Statement s(db_,
              "SELECT m.id, t.name, t.type_name, m.run_id, m.robot_id, m.source_stamp_ns, "
              "m.receive_stamp_ns, m.writer_guid, m.payload_json, m.payload_cdr "
              "FROM messages m JOIN topics t USING(topic_id) "
              "WHERE (?1 = '' OR m.run_id = ?1) ORDER BY m.receive_stamp_ns, m.id");
  bind_text(s.stmt, 1, run_id);
  while (sqlite3_step(s.stmt) == SQLITE_ROW) {
    MessageRow r;
    r.id = sqlite3_column_int64(s.stmt, 0);
    r.topic = text(s.stmt, 1);
    if (!topics.empty()) {
      bool wanted = false;
      for (const auto& t : topics) wanted = wanted || t == r.topic;
      if (!wanted) continue;
    }
    r.type_name = text(s.stmt, 2);
    r.run_id = text(s.stmt, 3);
    if (sqlite3_column_type(s.stmt, 4) != SQLITE_NULL) r.robot_id = sqlite3_column_int64(s.stmt, 4);
    r.source_stamp_ns = sqlite3_column_int64(s.stmt, 5);
    r.receive_stamp_ns = sqlite3_column_int64(s.stmt, 6);
    r.writer_guid = text(s.stmt, 7);
    r.payload_json = text(s.stmt, 8);
    if (const void* blob = sqlite3_column_blob(s.stmt, 9)) {
      const auto* bytes = static_cast<const std::uint8_t*>(blob);
      r.payload_cdr.assign(bytes, bytes + sqlite3_column_bytes(s.stmt, 9));
    }
    visit(r);
  }
}

std::vector<TopicRow> Recording::topics() const {
  Statement s(db_, topic_idl_ ? "SELECT name, type_name, idl FROM topics ORDER BY topic_id"
                              : "SELECT name, type_name, '' FROM topics ORDER BY topic_id");
  std::vector<TopicRow> out;
  while (sqlite3_step(s.stmt) == SQLITE_ROW) {
    out.push_back({text(s.stmt, 0), text(s.stmt, 1), text(s.stmt, 2)});
  }
  return out;
}

std::int64_t Recording::message_count() const {
  Statement s(db_, "SELECT COUNT(*) FROM messages");
  sqlite3_step(s.stmt);
  return sqlite3_column_int64(s.stmt, 0);
}

std::string Recording::integrity_check() const {
  Statement s(db_, "PRAGMA integrity_check");
  std::string result;
  while (sqlite3_step(s.stmt) == SQLITE_ROW) {
    if (!result.empty()) result += "; ";
    result += text(s.stmt, 0);
  }
  return result;
}

void Recording::upsert_drops(const std::string& run_id, const std::vector<DropRow>& rows,
                             std::int64_t now_ns) {
  if (rows.empty()) return;
  exec("BEGIN");
  try {
    Statement s(
        db_,
        "INSERT INTO drops(run_id, topic, writer_guid, received, lost, reader_sample_lost, "
        "updated_ns) VALUES (?, ?, ?, ?, ?, ?, ?) ON CONFLICT(run_id, topic, writer_guid) "
        "DO UPDATE SET received = excluded.received, lost = excluded.lost, "
        "reader_sample_lost = excluded.reader_sample_lost, updated_ns = excluded.updated_ns");
    for (const auto& r : rows) {
      sqlite3_reset(s.stmt);
      bind_text(s.stmt, 1, run_id);
      bind_text(s.stmt, 2, r.topic);
      bind_text(s.stmt, 3, r.writer_guid);
      sqlite3_bind_int64(s.stmt, 4, static_cast<sqlite3_int64>(r.received));
      sqlite3_bind_int64(s.stmt, 5, static_cast<sqlite3_int64>(r.lost));
      sqlite3_bind_int64(s.stmt, 6, static_cast<sqlite3_int64>(r.reader_sample_lost));
      sqlite3_bind_int64(s.stmt, 7, now_ns);
      if (sqlite3_step(s.stmt) != SQLITE_DONE) {
        throw RecordingError(std::string("sqlite drops upsert failed: ") + sqlite3_errmsg(db_));
      }
    }
  } catch (...) {
    exec("ROLLBACK");
    throw;
  }
  exec("COMMIT");
}

std::vector<DropRow> Recording::drops(const std::string& run_id) const {
  std::vector<DropRow> out;
  {
    Statement has(db_, "SELECT COUNT(*) FROM sqlite_master WHERE type='table' AND name='drops'");
    if (sqlite3_step(has.stmt) != SQLITE_ROW || sqlite3_column_int64(has.stmt, 0) == 0) return out;
  }
  Statement s(db_,
              "SELECT topic, writer_guid, received, lost, reader_sample_lost FROM drops WHERE "
              "?1 = '' OR run_id = ?1 ORDER BY topic, writer_guid");
  bind_text(s.stmt, 1, run_id);
  while (sqlite3_step(s.stmt) == SQLITE_ROW) {
    out.push_back(DropRow{text(s.stmt, 0), text(s.stmt, 1),
                          static_cast<std::uint64_t>(sqlite3_column_int64(s.stmt, 2)),
                          static_cast<std::uint64_t>(sqlite3_column_int64(s.stmt, 3)),
                          static_cast<std::uint64_t>(sqlite3_column_int64(s.stmt, 4))});
  }
  return out;
}

}  // namespace swarm::recording
