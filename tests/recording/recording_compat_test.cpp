// Schema version 2 of the SQLite recording (topics.idl): files of version 1, made before topics
// carried their IDL, are still read, and a version-1 file opened for appending is upgraded. The
// maps table (floor maps' files).
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <nlohmann/json.hpp>

#include "support/process.hpp"
#include "swarm/recording/floor_map_row.hpp"
#include "swarm/recording/recording.hpp"

namespace {

using swarm::recording::Recording;

// The schema as it was at version 1 (libs/recording before the idl column).
constexpr const char* kVersion1 = R"sql(
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE runs (run_id TEXT PRIMARY KEY, started_ns INTEGER NOT NULL, ended_ns INTEGER,
  seed INTEGER, software_version TEXT NOT NULL DEFAULT '', git_commit TEXT NOT NULL DEFAULT '',
  host TEXT NOT NULL DEFAULT '', config_json TEXT NOT NULL DEFAULT '');
CREATE TABLE topics (topic_id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, type_name TEXT NOT NULL);
CREATE TABLE messages (id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL REFERENCES topics(topic_id),
  run_id TEXT NOT NULL DEFAULT '', robot_id INTEGER, source_stamp_ns INTEGER NOT NULL,
  receive_stamp_ns INTEGER NOT NULL, writer_guid TEXT NOT NULL DEFAULT '', payload_json TEXT NOT NULL,
  payload_cdr BLOB);
INSERT INTO meta VALUES ('schema_version', '1');
INSERT INTO topics VALUES (1, 'rt/swarm/clock', 'swarm::msg::dds_::ClockTick_');
INSERT INTO messages VALUES (1, 1, 'r', NULL, 5, 6, 'g', '{"sim_time_ns":1}', x'00010000');
)sql";

std::string make_version1(const swarm::test::TempDir& dir) {
  const auto file = dir.file("v1.sqlite");
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(db, kVersion1, nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  return file;
}

TEST(RecordingSchema, AVersion1FileIsReadWithEmptyIdl) {
  swarm::test::TempDir dir;
  const auto file = make_version1(dir);
  Recording rec(file, Recording::Mode::kReadOnly);
  const auto topics = rec.topics();
  ASSERT_EQ(topics.size(), 1u);
  EXPECT_EQ(topics[0].name, "rt/swarm/clock");
  EXPECT_EQ(topics[0].idl, "");
  int n = 0;
  rec.for_each_message("", {}, [&](const swarm::recording::MessageRow& r) {
    ++n;
    EXPECT_EQ(r.payload_cdr.size(), 4u);
  });
  EXPECT_EQ(n, 1);
}

TEST(RecordingSchema, AVersion1FileOpenedForAppendingGainsTheIdlColumn) {
  swarm::test::TempDir dir;
  const auto file = make_version1(dir);
  {
    Recording rec(file, Recording::Mode::kAppend);
    rec.topic_id("rt/swarm/clock", "swarm::msg::dds_::ClockTick_", "struct ClockTick {};");
    rec.topic_id("rt/swarm/poses", "swarm::msg::dds_::RobotPose_", "struct RobotPose {};");
  }
  Recording rec(file, Recording::Mode::kReadOnly);
  const auto topics = rec.topics();
  ASSERT_EQ(topics.size(), 2u);
  EXPECT_EQ(topics[0].idl, "struct ClockTick {};");
  EXPECT_EQ(topics[1].idl, "struct RobotPose {};");
  EXPECT_EQ(rec.message_count(), 1);
}

TEST(RecordingSchema, ANewFileStoresEachTopicsIdl) {
  swarm::test::TempDir dir;
  const auto file = dir.file("v2.sqlite");
  {
    Recording rec(file, Recording::Mode::kCreate);
    rec.topic_id("rt/swarm/rssi", "swarm::msg::dds_::RssiSample_", "struct RssiSample {};");
  }
  Recording rec(file, Recording::Mode::kReadOnly);
  ASSERT_EQ(rec.topics().size(), 1u);
  EXPECT_EQ(rec.topics()[0].idl, "struct RssiSample {};");
}

// Floor maps: a recording keeps each map's files once per digest; a file made before maps were
// kept reads as having none. floor_map_of_run() reads the map a run's configuration names, and
// refuses files that are no longer the ones the run named.
TEST(RecordingSchema, MapsAreKeptOncePerDigestAndOldFilesHaveNone) {
  swarm::test::TempDir dir;
  EXPECT_TRUE(Recording(make_version1(dir), Recording::Mode::kReadOnly).maps().empty());
  const auto file = dir.file("maps.sqlite");
  {
    Recording rec(file, Recording::Mode::kCreate);
    swarm::recording::MapRow m{"fnv1a64:1", "a.yaml", {'y', 0, 'z'}, "a.pgm", {1, 2, 3, 0, 255}};
    rec.store_map(m);
    m.yaml_name = "again.yaml";
    rec.store_map(m);  // the same digest: kept once
    rec.store_map({"fnv1a64:2", "b.yaml", {'b'}, "b.pgm", {9}});
  }
  const auto maps = Recording(file, Recording::Mode::kReadOnly).maps();
  ASSERT_EQ(maps.size(), 2u);
  EXPECT_EQ(maps[0].yaml_name, "a.yaml");
  EXPECT_EQ(maps[0].yaml, (std::vector<std::uint8_t>{'y', 0, 'z'}));
  EXPECT_EQ(maps[0].image, (std::vector<std::uint8_t>{1, 2, 3, 0, 255}));
  EXPECT_EQ(maps[1].digest, "fnv1a64:2");
}

TEST(RecordingSchema, TheRunsFloorMapIsReadFromItsFilesWhenTheyAreStillTheSame) {
  const std::string flat = std::string(SWARM_SHARED_DIR) + "/data/maps/flat.yaml";
  auto config = [&](const std::string& digest) {
    return nlohmann::json{{"resolved_world", {{"obstacles", {{"map", flat}, {"digest", digest}}}}}}
        .dump();
  };
  std::string why;
  EXPECT_FALSE(swarm::recording::floor_map_of_run("{}", why));
  EXPECT_TRUE(why.empty());
  EXPECT_FALSE(swarm::recording::floor_map_of_run(config("fnv1a64:0000000000000000"), why));
  EXPECT_NE(why.find("is not the map the run named"), std::string::npos) << why;
  const auto row = swarm::recording::floor_map_of_run(config(""), why);
  ASSERT_TRUE(row) << why;
  EXPECT_EQ(row->yaml_name, "flat.yaml");
  EXPECT_EQ(row->image_name, "flat.pgm");
  EXPECT_GT(row->image.size(), 37000u);  // 212 x 177 cells
  EXPECT_TRUE(swarm::recording::floor_map_of_run(config(row->digest), why)) << why;
  EXPECT_FALSE(swarm::recording::floor_map_of_run(
      nlohmann::json{{"resolved_world", {{"obstacles", {{"map", "/no/such.yaml"}}}}}}.dump(), why));
  EXPECT_NE(why.find("/no/such.yaml"), std::string::npos) << why;
}

}  // namespace
