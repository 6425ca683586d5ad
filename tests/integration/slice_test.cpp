// The foundation slice: swarm-localization and swarm-recorder as separate processes on a domain of
// their own; the SQLite file must hold the expected samples per robot with increasing stamps.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "support/process.hpp"
#include "swarm/recording/recording.hpp"

namespace {

using namespace std::chrono_literals;
using swarm::test::bin;
using swarm::test::ChildProcess;

std::string journal_mode(const std::string& db) {
  sqlite3* raw = nullptr;
  if (sqlite3_open_v2(db.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(raw);
    return "cannot open";
  }
  sqlite3_stmt* s = nullptr;
  std::string mode = "?";
  if (sqlite3_prepare_v2(raw, "PRAGMA journal_mode", -1, &s, nullptr) == SQLITE_OK &&
      sqlite3_step(s) == SQLITE_ROW) {
    mode = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
  }
  sqlite3_finalize(s);
  sqlite3_close(raw);
  return mode;
}

TEST(Slice, LocalizationPosesLandInTheRecordingPerRobotWithIncreasingStamps) {
  swarm::test::TempDir dir;
  const int domain = swarm::test::test_domain();
  const std::string env = "SWARM_DOMAIN=" + std::to_string(domain);
  const double rate_hz = 50.0, seconds = 3.0;
  const int robots = 4;
  const auto config = dir.write("loc.json", R"({"rate_hz": 50, "sim": {"robot_count": 4}})");
  const auto db = dir.file("run.sqlite");

  ChildProcess recorder(
      {bin("swarm-recorder"), "--output", db, "--duration", "6", "--run-id", "slice-test"}, {env},
      dir.file("recorder"));
  // Wait for the recorder's readers to be up (the file exists once DDS is ready).
  for (int i = 0; i < 500 && !std::ifstream(db).good(); ++i) std::this_thread::sleep_for(10ms);
  ChildProcess localization({bin("swarm-localization"), "--config", config, "--duration", "3"},
                            {env}, dir.file("localization"));
  ASSERT_EQ(localization.wait(15s), 0) << localization.err();
  // While recording, the file is in WAL mode: readers (export, a sqlite3 shell) never block it.
  EXPECT_EQ(journal_mode(db), "wal");
  recorder.signal(SIGINT);  // stop before its own --duration: must stop cleanly too
  ASSERT_EQ(recorder.wait(15s), 0) << recorder.err();

  // A cleanly stopped recorder leaves one file, without -wal and -shm beside it.
  EXPECT_FALSE(std::filesystem::exists(db + "-wal"));
  EXPECT_FALSE(std::filesystem::exists(db + "-shm"));
  swarm::recording::Recording rec(db, swarm::recording::Recording::Mode::kReadOnly);
  EXPECT_EQ(rec.integrity_check(), "ok");
  std::map<std::int64_t, std::vector<std::pair<std::int64_t, std::int64_t>>>
      by_robot;  // frame, stamp
  rec.for_each_message("", {"rt/swarm/poses"}, [&](const swarm::recording::MessageRow& r) {
    ASSERT_TRUE(r.robot_id.has_value());
    auto j = nlohmann::json::parse(r.payload_json);
    EXPECT_EQ(j["robot_id"].get<std::int64_t>(), *r.robot_id);
    EXPECT_GT(r.receive_stamp_ns, 0);
    by_robot[*r.robot_id].emplace_back(j["frame_number"].get<std::int64_t>(), r.source_stamp_ns);
  });
  ASSERT_EQ(by_robot.size(), static_cast<size_t>(robots));
  const double expected = rate_hz * seconds;
  for (const auto& [id, samples] : by_robot) {
    // Discovery takes a few tens of ms before the first sample can be delivered.
    EXPECT_GE(static_cast<double>(samples.size()), 0.9 * expected) << "robot " << id;
    EXPECT_LE(static_cast<double>(samples.size()), expected + 2) << "robot " << id;
    for (size_t i = 1; i < samples.size(); ++i) {
      EXPECT_GT(samples[i].first, samples[i - 1].first) << "robot " << id << " frame order";
      EXPECT_GT(samples[i].second, samples[i - 1].second) << "robot " << id << " stamp order";
    }
  }
  const auto runs = rec.runs();
  ASSERT_FALSE(runs.empty());
  EXPECT_EQ(runs[0].run_id, "slice-test");
  EXPECT_TRUE(runs[0].ended_ns.has_value());
  EXPECT_FALSE(runs[0].software_version.empty());
  // Stopped cleanly, the recording is one file in rollback-journal mode (WAL only while recording).
  EXPECT_EQ(journal_mode(db), "delete");
}

TEST(Slice, MonitorEchoesPosesAsJsonLines) {
  swarm::test::TempDir dir;
  const int domain = swarm::test::test_domain();
  const std::string env = "SWARM_DOMAIN=" + std::to_string(domain);
  ChildProcess localization({bin("swarm-localization"), "--duration", "10"}, {env},
                            dir.file("localization"));
  ChildProcess monitor({bin("swarm-monitor"), "echo", "poses", "--count", "5", "--duration", "8"},
                       {env}, dir.file("monitor"));
  ASSERT_EQ(monitor.wait(15s), 0) << monitor.err();
  std::istringstream lines(monitor.out());
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    auto j = nlohmann::json::parse(line);
    EXPECT_TRUE(j.contains("robot_id"));
    EXPECT_TRUE(j.contains("x_mm"));
    EXPECT_EQ(j["source"], "sim");
    ++n;
  }
  EXPECT_EQ(n, 5);
  localization.signal(SIGTERM);
  EXPECT_EQ(localization.wait(10s), 0) << localization.err();
}

TEST(Slice, RecordingExportsAsJsonLinesAndCsv) {
  swarm::test::TempDir dir;
  const std::string env = "SWARM_DOMAIN=" + std::to_string(swarm::test::test_domain());
  const auto db = dir.file("r.sqlite");
  // Poses are best effort and discovery takes its time (over a second in a sanitizer build on a
  // busy machine), so the poses publish all through the recording rather than for a fixed
  // second after it starts.
  ChildProcess localization({bin("swarm-localization"), "--duration", "20"}, {env},
                            dir.file("loc"));
  ChildProcess recorder({bin("swarm-recorder"), "-o", db, "--duration", "3"}, {env},
                        dir.file("rec"));
  ASSERT_EQ(recorder.wait(10s), 0) << recorder.err();
  localization.signal(SIGTERM);
  ASSERT_EQ(localization.wait(10s), 0) << localization.err();

  ChildProcess json_export({bin("swarm-recorder"), "export", db, "--topic", "poses"}, {},
                           dir.file("export-json"));
  ASSERT_EQ(json_export.wait(10s), 0) << json_export.err();
  std::istringstream lines(json_export.out());
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["topic"], "rt/swarm/poses");
    EXPECT_TRUE(j["data"].contains("heading_rad"));
    ++n;
  }
  EXPECT_GT(n, 100) << "recorder: " << recorder.err() << "\nlocalization: " << localization.err()
                    << "\nexport: " << json_export.err();
  ChildProcess csv_export({bin("swarm-recorder"), "export", db, "--format", "csv"}, {},
                          dir.file("export-csv"));
  ASSERT_EQ(csv_export.wait(10s), 0) << csv_export.err();
  EXPECT_EQ(csv_export.out().rfind(
                "id,topic,run_id,robot_id,source_stamp_ns,receive_stamp_ns,payload_json\n", 0),
            0u);
}

}  // namespace
