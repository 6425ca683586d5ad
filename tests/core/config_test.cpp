#include "swarm/core/config.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "swarm/core/error.hpp"

namespace {

using swarm::ConfigNode;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const swarm::InputError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(Config, ReadsTypedValuesWithDefaults) {
  auto c = ConfigNode::parse(R"({"rate": 20.5, "n": 3, "on": true, "name": "sim"})", "t.json");
  EXPECT_DOUBLE_EQ(c.number("rate", 1.0, 0, 100), 20.5);
  EXPECT_DOUBLE_EQ(c.number("missing", 7.0, 0, 100), 7.0);
  EXPECT_EQ(c.integer("n", 0, 0, 10), 3);
  EXPECT_TRUE(c.boolean("on", false));
  EXPECT_EQ(c.string("name", std::string("x"), {"sim", "vicon"}), "sim");
}

TEST(Config, CommentsAreAllowed) {
  auto c = ConfigNode::parse("{\n // why\n \"a\": 1 /* inline */\n}", "t.json");
  EXPECT_EQ(c.integer("a", 0, 0, 5), 1);
}

TEST(Config, OutOfRangeNamesFileFieldAndValue) {
  auto c = ConfigNode::parse(R"({"sim": {"robots": [{"rate_hz": -5}]}})", "lab.json");
  const auto robot = c.child("sim").elements("robots")[0];
  EXPECT_EQ(error_of([&] { robot.number("rate_hz", 1.0, 0.1, 1000); }),
            "lab.json: sim.robots[0].rate_hz: must be in [0.1, 1000] (got -5)");
}

TEST(Config, WrongTypeIsAnError) {
  auto c = ConfigNode::parse(R"({"n": "three", "f": 1.5})", "t.json");
  EXPECT_EQ(error_of([&] { c.integer("n", 0, 0, 10); }),
            "t.json: n: must be a whole number (got \"three\")");
  EXPECT_EQ(error_of([&] { c.integer("f", 0, 0, 10); }),
            "t.json: f: must be a whole number (got 1.5)");
}

TEST(Config, RequiredFieldMissing) {
  auto c = ConfigNode::parse("{}", "t.json");
  EXPECT_EQ(error_of([&] { c.number("x", std::nullopt, 0, 1); }), "t.json: x: is required");
}

TEST(Config, UnknownKeysAreRejectedWithTheKnownOnes) {
  auto c = ConfigNode::parse(R"({"rate": 1})", "t.json");
  EXPECT_EQ(error_of([&] {
              c.reject_unknown_keys({"rate_hz", "backend"});
            }),
            "t.json: rate: unknown field (known: rate_hz, backend)");
}

TEST(Config, StringNotInAllowedSet) {
  auto c = ConfigNode::parse(R"({"backend": "gps"})", "t.json");
  EXPECT_EQ(error_of([&] {
              c.string("backend", std::nullopt, {"sim", "vicon"});
            }),
            "t.json: backend: must be one of: sim, vicon (got \"gps\")");
}

TEST(Config, InvalidJsonNamesTheFileAndPosition) {
  const std::string e = error_of([] { ConfigNode::parse("{\"a\": 1,", "broken.json"); });
  EXPECT_EQ(e.rfind("broken.json: invalid JSON: ", 0), 0u) << e;
  EXPECT_NE(e.find("line 1"), std::string::npos) << e;
}

TEST(Config, MissingFileIsAnError) {
  EXPECT_EQ(error_of([] { ConfigNode::load_file("/nonexistent/x.json"); }),
            "/nonexistent/x.json: configuration file does not exist");
}

TEST(Config, NumbersArrayCheckedElementByElement) {
  auto c = ConfigNode::parse(R"({"v": [1, 2, 99]})", "t.json");
  EXPECT_EQ(error_of([&] { c.numbers("v", 0, 10); }), "t.json: v[2]: must be in [0, 10] (got 99)");
}

TEST(Config, NonFiniteAndHugeValuesAreRejected) {
  EXPECT_EQ(error_of([] {
              ConfigNode::parse(R"({"x": 1e400})", "t.json");
            }).rfind("t.json: invalid JSON", 0),
            0u);
  auto c = ConfigNode::parse(R"({"n": 18446744073709551615})", "t.json");
  EXPECT_EQ(error_of([&] { c.integer("n", 0, 0, 10); }),
            "t.json: n: must be in [0, 10] (got 18446744073709551615)");
}

TEST(ErrorText, PartsAreJoinedAndEmptyOnesSkipped) {
  EXPECT_EQ(swarm::describe_input_problem("f.csv:3", "rssi_dbm", "not a number", "\"abc\""),
            "f.csv:3: rssi_dbm: not a number (got \"abc\")");
  EXPECT_EQ(swarm::describe_input_problem("", "", "bad"), "bad");
}

}  // namespace
