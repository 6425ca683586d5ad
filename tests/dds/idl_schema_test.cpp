// The self-contained IDL schemas handed to Foxglove and written into MCAP and SQLite recordings.
#include "swarm/dds/idl_schema.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <stdexcept>

namespace {

using swarm::dds::idl_schema;

TEST(IdlSchema, EveryTopicHasASelfContainedSchemaDefiningItsType) {
  for (const auto& topic : swarm::dds::all_topics()) {
    const auto& schema = idl_schema(topic);
    const std::string short_name = schema.name.substr(schema.name.rfind("::") + 2);
    // The system's own types, and Foxglove's Grid under the name Foxglove recognises.
    const bool foxglove = schema.name == "foxglove::Grid";
    EXPECT_TRUE(schema.name.rfind("swarm::msg::", 0) == 0u || foxglove) << topic.name;
    EXPECT_EQ(schema.name.find("dds_"), std::string::npos) << topic.name;
    EXPECT_TRUE(std::regex_search(schema.text, std::regex("struct\\s+" + short_name + "\\s*\\{")))
        << topic.name;
    // Common.idl's building blocks travel with every schema that uses them: no reader resolves
    // #include. Foxglove's Grid stands alone.
    EXPECT_EQ(schema.text.find("struct RunHeader") != std::string::npos, !foxglove) << topic.name;
    EXPECT_FALSE(std::regex_search(schema.text, std::regex("(^|\\n)\\s*#"))) << topic.name;
  }
}

TEST(IdlSchema, CommonIsNotRepeatedAndOtherFilesAreLeftOut) {
  const auto& pose = idl_schema("swarm::msg::dds_::RobotPose_");
  EXPECT_EQ(pose.name, "swarm::msg::RobotPose");
  std::size_t count = 0;
  for (auto at = pose.text.find("struct RunHeader"); at != std::string::npos;
       at = pose.text.find("struct RunHeader", at + 1)) {
    ++count;
  }
  EXPECT_EQ(count, 1u);
  EXPECT_NE(pose.text.find("enum PoseQuality"), std::string::npos);
  EXPECT_EQ(pose.text.find("struct IterationPlan"), std::string::npos);
  EXPECT_EQ(&idl_schema("swarm::msg::RobotPose"), &pose);  // both spellings, one cached schema
}

TEST(IdlSchema, AnUnknownTypeIsNamedInTheError) {
  try {
    idl_schema("swarm::msg::dds_::NoSuchType_");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("swarm::msg::NoSuchType"), std::string::npos);
  }
}

}  // namespace
