// swarm-recorder export --format survey: a run's RSSI samples as a survey CSV (repeated
// positions kept, run id and source in the header) that swarm-experiment --field accepts; a
// recording without RSSI samples is refused with one line and exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/process.hpp"
#include "swarm/recording/recording.hpp"

namespace {

using namespace swarm::test;
using swarm::recording::MessageRow;
using swarm::recording::Recording;

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

MessageRow rssi_row(int robot, int iteration, double x, double y, double dbm) {
  MessageRow r;
  r.topic = "rt/swarm/rssi";
  r.type_name = "swarm::msg::dds_::RssiSample_";
  r.run_id = "run-7";
  r.robot_id = robot;
  r.source_stamp_ns = r.receive_stamp_ns = 1000 + iteration;
  r.payload_json = nlohmann::json{
      {"robot_id", robot},
      {"iteration", iteration},
      {"position", {{"x_mm", x}, {"y_mm", y}}},
      {"rssi_dbm", dbm},
      {"source",
       "sim"}}.dump();
  return r;
}

void make_recording(const std::string& file, const std::vector<MessageRow>& rows) {
  Recording rec(file, Recording::Mode::kCreate);
  swarm::recording::RunRow run;
  run.run_id = "run-7";
  run.started_ns = 1;
  rec.upsert_run(run);
  if (!rows.empty()) rec.insert(rows);
}

TEST(SurveyExport, EverySampleBecomesARowAndTheExperimentToolReadsIt) {
  TempDir dir;
  std::vector<MessageRow> rows;
  for (int i = 0; i < 6; ++i) {
    for (int k = 1; k <= 3; ++k)
      rows.push_back(rssi_row(k, i, 500.0 * k + 100 * i, 300.0 * k, -40.0 - k - 0.5 * i));
  }
  rows.push_back(rssi_row(1, 6, 500.0, 300.0, -39.25));  // a repeated position
  make_recording(dir.file("rec.sqlite"), rows);
  ChildProcess p({bin("swarm-recorder"), "export", dir.file("rec.sqlite"), "--format", "survey",
                  "-o", dir.file("out.csv")},
                 {}, dir.file("export"));
  ASSERT_EQ(p.wait(std::chrono::seconds(30)), 0) << p.err();
  const std::string csv = slurp(dir.file("out.csv"));
  EXPECT_NE(csv.find("# RSSI samples of run run-7"), std::string::npos) << csv;
  EXPECT_NE(csv.find("rssi backend sim"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nx_mm,y_mm,rssi_dbm\n"), std::string::npos);
  EXPECT_NE(csv.find("\n500,300,-39.25\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n500,300,-41\n"), std::string::npos) << csv;
  const auto lines = std::count(csv.begin(), csv.end(), '\n');
  EXPECT_EQ(lines, 3 + 19);  // two comments, the header, every sample

  ChildProcess e({bin("swarm-experiment"),
                  std::string(SWARM_SOURCE_DIR) + "/deploy/experiments/surrogate.json", "--field",
                  dir.file("out.csv"), "--runs", "4", "--threads", "1"},
                 {}, dir.file("experiment"));
  ASSERT_EQ(e.wait(std::chrono::seconds(60)), 0) << e.err();
  EXPECT_NE(e.out().find("out.csv"), std::string::npos) << e.out();
}

TEST(SurveyExport, ARecordingWithoutRssiSamplesIsRefused) {
  TempDir dir;
  make_recording(dir.file("empty.sqlite"), {});
  ChildProcess p({bin("swarm-recorder"), "export", dir.file("empty.sqlite"), "--format", "survey",
                  "-o", dir.file("out.csv")},
                 {}, dir.file("export"));
  EXPECT_EQ(p.wait(std::chrono::seconds(30)), 2);
  const std::string err = p.err();
  EXPECT_NE(err.find("empty.sqlite"), std::string::npos) << err;
  EXPECT_NE(err.find("no RSSI samples"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

}  // namespace
