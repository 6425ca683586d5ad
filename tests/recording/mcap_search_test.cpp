// A real simulated search recorded as SQLite and MCAP at once (a launch file asking for "both"),
// and exported from SQLite to MCAP afterwards; both MCAP files are read by the field's own readers
// (tests/js/mcap_check.cjs: @mcap/core and @foxglove/omgidl-serialization), which must find per
// topic the counts and every decoded message of the SQLite recording.
#include <gtest/gtest.h>

#include "swarm/dds/idl_schema.hpp"
#include "system/system_support.hpp"

namespace {

using namespace swarm::test;

/// Runs the JavaScript check on `mcap` against the SQLite export `jsonl`; returns its summary.
nlohmann::json check_with_field_readers(const TempDir& dir, const std::string& mcap,
                                        const std::string& jsonl, const std::string& name) {
  ChildProcess node({"/usr/bin/env", "node",
                     std::string(SWARM_SOURCE_DIR) + "/tests/js/mcap_check.cjs", mcap, jsonl},
                    {std::string("NODE_PATH=") + SWARM_JS_DIR + "/node_modules"}, dir.file(name));
  EXPECT_EQ(node.wait(std::chrono::seconds(120)), 0) << name << ":\n" << node.err();
  const auto out = node.out();
  return out.empty() ? nlohmann::json() : nlohmann::json::parse(out);
}

TEST(McapRecording, ARealSearchReadsBackThroughTheFieldsReadersAsInSqlite) {
  TempDir dir;
  auto launch = default_launch();
  service(launch, "recorder")["config"]["format"] = "both";
  const auto run = run_launch(dir, launch, 170);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string sqlite = run.result["recording"];
  const std::string live_mcap = sqlite.substr(0, sqlite.size() - 7) + ".mcap";
  ASSERT_TRUE(std::ifstream(live_mcap).good()) << live_mcap;

  // The SQLite recording as JSON lines: what both MCAP files must hold.
  ChildProcess json({bin("swarm-recorder"), "export", sqlite, "--out", dir.file("expected.jsonl")},
                    {}, dir.file("export-json"));
  ASSERT_EQ(json.wait(std::chrono::seconds(60)), 0) << json.err();
  ChildProcess mcap({bin("swarm-recorder"), "export", sqlite, "--format", "mcap", "-o",
                     dir.file("exported.mcap")},
                    {}, dir.file("export-mcap"));
  ASSERT_EQ(mcap.wait(std::chrono::seconds(60)), 0) << mcap.err();

  swarm::recording::Recording rec(sqlite, swarm::recording::Recording::Mode::kReadOnly);
  const auto counts = rec.counts_by_topic();
  for (const auto& file : {live_mcap, dir.file("exported.mcap")}) {
    const auto summary = check_with_field_readers(dir, file, dir.file("expected.jsonl"),
                                                  file == live_mcap ? "node-live" : "node-export");
    ASSERT_TRUE(summary.is_object()) << file;
    std::printf("%s: %s\n", file.c_str(), summary.dump().c_str());
    EXPECT_EQ(summary["messages"].get<std::int64_t>(), rec.message_count()) << file;
    EXPECT_EQ(summary["decoded"].get<std::int64_t>(), rec.message_count()) << file;
    for (const auto& [topic, n] : counts)
      EXPECT_EQ(summary["topics"][topic], n) << file << " " << topic;
    for (const char* topic :
         {"rt/swarm/rssi", "rt/swarm/plans", "rt/swarm/swarm_state", "rt/swarm/poses"}) {
      EXPECT_GT(summary["topics"][topic].get<int>(), 0) << topic;
    }
    EXPECT_GT(summary["chunks"].get<int>(), 0);
    bool run_found = false;
    for (std::size_t i = 0; i < summary["runs"].size(); ++i) {
      if (summary["runs"][i] == run.result["run_id"]) {
        run_found = true;
        EXPECT_EQ(summary["seeds"][i], "1");
      }
    }
    EXPECT_TRUE(run_found) << summary["runs"].dump();
  }
  // Self-describing SQLite: every topic carries the IDL text its MCAP schema was made from.
  for (const auto& t : rec.topics()) {
    EXPECT_EQ(t.idl, swarm::dds::idl_schema(t.type_name).text) << t.name;
    EXPECT_FALSE(t.idl.empty()) << t.name;
  }
}

}  // namespace
