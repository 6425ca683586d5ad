// libs/recorder without DDS: the recorder's configuration (formats, topics by short or full name,
// ranges) and the topic names export and replay take on their command lines.
#include "swarm/recorder/config.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "swarm/core/error.hpp"
#include "swarm/recorder/topic_names.hpp"

namespace {

swarm::recorder::RecorderConfig parsed(const nlohmann::json& j) {
  return swarm::recorder::parse_config(swarm::ConfigNode::from_json(j, "recorder.json"));
}

std::string refusal(const nlohmann::json& j) {
  try {
    parsed(j);
  } catch (const swarm::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RecorderConfig, DefaultsAndTheSharedServiceKeys) {
  const auto c = parsed({{"domain", 7}, {"run_id", "r1"}, {"world", nlohmann::json::object()}});
  EXPECT_EQ(c.format, "sqlite");
  EXPECT_EQ(c.batch_ms, 50);
  EXPECT_DOUBLE_EQ(c.clock_hz, 1.0);
  EXPECT_TRUE(c.topics.empty());
  EXPECT_EQ(c.domain, 7);
  EXPECT_EQ(c.run_id, "r1");
}

TEST(RecorderConfig, TopicsAreCheckedAndStoredByTheirDdsNames) {
  const auto c = parsed({{"topics", {"rt/swarm/poses", "rssi"}}, {"format", "both"}});
  EXPECT_EQ(c.format, "both");
  EXPECT_EQ(c.topics, (std::vector<std::string>{"rt/swarm/poses", "rt/swarm/rssi"}));
  const auto why = refusal({{"topics", {"poses", "nonsense"}}});
  EXPECT_NE(why.find("recorder.json"), std::string::npos) << why;
  EXPECT_NE(why.find("topics[1]"), std::string::npos) << why;
}

TEST(RecorderConfig, BadValuesNameTheFileAndField) {
  for (const auto& [j, field] :
       std::vector<std::pair<nlohmann::json, std::string>>{{{{"format", "csv"}}, "format"},
                                                           {{{"batch_ms", 0}}, "batch_ms"},
                                                           {{{"queue_mb", 0}}, "queue_mb"},
                                                           {{{"clock_hz", -1}}, "clock_hz"},
                                                           {{{"domain", 233}}, "domain"},
                                                           {{{"ouptut", "x.sqlite"}}, "ouptut"}}) {
    const auto why = refusal(j);
    EXPECT_NE(why.find("recorder.json"), std::string::npos) << j.dump() << ": " << why;
    EXPECT_NE(why.find(field), std::string::npos) << j.dump() << ": " << why;
  }
  EXPECT_THROW(swarm::recorder::check_format("parquet", "--format"), swarm::InputError);
  EXPECT_NO_THROW(swarm::recorder::check_format("mcap", "--format"));
}

TEST(RecorderTopicNames, ShortNamesBecomeDdsNamesAndUnknownOnesAreRefused) {
  EXPECT_EQ(swarm::recorder::full_topic_names({"poses", "rt/swarm/plans"}),
            (std::vector<std::string>{"rt/swarm/poses", "rt/swarm/plans"}));
  EXPECT_THROW(swarm::recorder::full_topic_names({"nonsense"}), swarm::InputError);
}

}  // namespace
