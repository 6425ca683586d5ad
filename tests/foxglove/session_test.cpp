// The Foxglove WebSocket protocol session: subprotocol choice, the opening messages, subscribe and
// unsubscribe, the messageData byte layout, and what a misbehaving client gets.
#include "swarm/foxglove/session.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "swarm/dds/idl_schema.hpp"
#include "swarm/dds/topics.hpp"

namespace fx = swarm::foxglove;
using nlohmann::json;

namespace {

std::vector<fx::Channel> two_channels() {
  return {{7, "rt/a", "cdr", "m::A", "module m { struct A { long x; }; };", "omgidl"},
          {9, "rt/b", "cdr", "m::B", "module m { struct B { double y; }; };", "omgidl"}};
}

json only_status(const std::vector<std::string>& replies) {
  EXPECT_EQ(replies.size(), 1u);
  if (replies.empty()) return json();
  auto j = json::parse(replies.front());
  EXPECT_EQ(j["op"], "status");
  return j;
}

}  // namespace

TEST(FoxgloveSubprotocol, AnswersTheFirstOfferedFoxgloveProtocol) {
  EXPECT_EQ(fx::choose_subprotocol("foxglove.websocket.v1"), "foxglove.websocket.v1");
  EXPECT_EQ(fx::choose_subprotocol("foxglove.sdk.v1"), "foxglove.sdk.v1");
  EXPECT_EQ(fx::choose_subprotocol("foxglove.sdk.v1, foxglove.websocket.v1"), "foxglove.sdk.v1");
  EXPECT_EQ(fx::choose_subprotocol("foxglove.websocket.v1,foxglove.sdk.v1"),
            "foxglove.websocket.v1");
  EXPECT_EQ(fx::choose_subprotocol("chat, superchat ,  foxglove.sdk.v1 "), "foxglove.sdk.v1");
}

TEST(FoxgloveSubprotocol, EmptyWhenNeitherIsOffered) {
  EXPECT_EQ(fx::choose_subprotocol(""), "");
  EXPECT_EQ(fx::choose_subprotocol("chat"), "");
  EXPECT_EQ(fx::choose_subprotocol("foxglove.websocket.v2, Foxglove.websocket.v1"), "");
  EXPECT_EQ(fx::choose_subprotocol("foxglove.websocket.v1x"), "");
  EXPECT_EQ(fx::choose_subprotocol(" , ,"), "");
}

TEST(FoxgloveSession, OpeningMessagesAreServerInfoThenAdvertise) {
  fx::Session session("swarm-dashboard", two_channels());
  const auto messages = session.opening_messages();
  ASSERT_EQ(messages.size(), 2u);
  const auto info = json::parse(messages[0]);
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["name"], "swarm-dashboard");
  EXPECT_EQ(info["capabilities"], json::array());
  EXPECT_FALSE(info.contains("supportedEncodings"));  // only with clientPublish or services
  const auto advertise = json::parse(messages[1]);
  EXPECT_EQ(advertise["op"], "advertise");
  ASSERT_EQ(advertise["channels"].size(), 2u);
  const auto& b = advertise["channels"][1];
  EXPECT_EQ(b["id"], 9);
  EXPECT_EQ(b["topic"], "rt/b");
  EXPECT_EQ(b["encoding"], "cdr");
  EXPECT_EQ(b["schemaName"], "m::B");
  EXPECT_EQ(b["schema"], "module m { struct B { double y; }; };");
  EXPECT_EQ(b["schemaEncoding"], "omgidl");
}

TEST(FoxgloveSession, DuplicateChannelIdsAreRefused) {
  auto channels = two_channels();
  channels[1].id = channels[0].id;
  EXPECT_THROW(fx::Session("s", channels), std::invalid_argument);
}

TEST(FoxgloveSession, FramesOnlyForSubscribedChannels) {
  fx::Session session("s", two_channels());
  const std::vector<std::uint8_t> cdr{0x00, 0x01, 0x00, 0x00, 0x2a, 0, 0, 0};
  EXPECT_TRUE(session.message_frames(7, 1, cdr).empty());
  EXPECT_TRUE(
      session.on_client_text(R"({"op":"subscribe","subscriptions":[{"id":3,"channelId":7}]})")
          .empty());
  EXPECT_EQ(session.message_frames(7, 1, cdr).size(), 1u);
  EXPECT_TRUE(session.message_frames(9, 1, cdr).empty());
  EXPECT_TRUE(session.message_frames(12345, 1, cdr).empty());
  EXPECT_TRUE(session.on_client_text(R"({"op":"unsubscribe","subscriptionIds":[3]})").empty());
  EXPECT_TRUE(session.message_frames(7, 1, cdr).empty());
  EXPECT_TRUE(session.subscriptions().empty());
}

TEST(FoxgloveSession, MessageDataByteLayout) {
  fx::Session session("s", two_channels());
  session.on_client_text(R"({"op":"subscribe","subscriptions":[{"id":4294967295,"channelId":9}]})");
  const std::vector<std::uint8_t> cdr{0x00, 0x01, 0x00, 0x00, 0xde, 0xad};
  const auto frames = session.message_frames(9, 0x0102030405060708ULL, cdr);
  ASSERT_EQ(frames.size(), 1u);
  const std::vector<std::uint8_t> expected{0x01,                    // opcode
                                           0xff, 0xff, 0xff, 0xff,  // sub id
                                           0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01,  // ns
                                           0x00, 0x01, 0x00, 0x00, 0xde, 0xad};  // CDR with header
  EXPECT_EQ(frames[0], expected);
}

TEST(FoxgloveSession, SeveralSubscriptionsInOneMessage) {
  fx::Session session("s", two_channels());
  EXPECT_TRUE(session
                  .on_client_text(R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":7},
                                                                       {"id":1,"channelId":9}]})")
                  .empty());
  EXPECT_EQ(session.subscriptions(), (std::map<std::uint32_t, std::uint32_t>{{0, 7}, {1, 9}}));
  const auto frames = session.message_frames(9, 5, {0, 1, 0, 0});
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0][1], 1);  // subscription id 1
  session.on_client_text(R"({"op":"unsubscribe","subscriptionIds":[0,1]})");
  EXPECT_TRUE(session.subscriptions().empty());
  // After unsubscribing, the client may reuse the id.
  EXPECT_TRUE(
      session.on_client_text(R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":9}]})")
          .empty());
  EXPECT_EQ(session.subscriptions(), (std::map<std::uint32_t, std::uint32_t>{{0, 9}}));
}

TEST(FoxgloveSession, UnknownChannelGetsAnErrorStatus) {
  fx::Session session("s", two_channels());
  const auto status = only_status(
      session.on_client_text(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":8}]})"));
  EXPECT_EQ(status["level"], 2);
  EXPECT_NE(status["message"].get<std::string>().find("unknown channel 8"), std::string::npos);
  EXPECT_TRUE(session.subscriptions().empty());
}

TEST(FoxgloveSession, ReusedIdOrSecondSubscriptionOfAChannelIsIgnoredWithAnError) {
  fx::Session session("s", two_channels());
  session.on_client_text(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":7}]})");
  auto status = only_status(
      session.on_client_text(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":9}]})"));
  EXPECT_EQ(status["level"], 2);
  status = only_status(
      session.on_client_text(R"({"op":"subscribe","subscriptions":[{"id":2,"channelId":7}]})"));
  EXPECT_EQ(status["level"], 2);
  EXPECT_EQ(session.subscriptions(), (std::map<std::uint32_t, std::uint32_t>{{1, 7}}));
  EXPECT_EQ(session.message_frames(7, 0, {}).size(), 1u);
}

TEST(FoxgloveSession, UnsubscribingAnUnknownIdIsAWarning) {
  fx::Session session("s", two_channels());
  const auto status =
      only_status(session.on_client_text(R"({"op":"unsubscribe","subscriptionIds":[5]})"));
  EXPECT_EQ(status["level"], 1);
}

TEST(FoxgloveSession, OperationsNeedingUndeclaredCapabilitiesGetAnErrorStatus) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"op":"advertise","channels":[{"id":1,"topic":"t","encoding":"cdr","schemaName":"x"}]})",
       "clientPublish"},
      {R"({"op":"unadvertise","channelIds":[1]})", "clientPublish"},
      {R"({"op":"getParameters","parameterNames":[]})", "parameters"},
      {R"({"op":"setParameters","parameters":[]})", "parameters"},
      {R"({"op":"subscribeParameterUpdates","parameterNames":[]})", "parametersSubscribe"},
      {R"({"op":"unsubscribeParameterUpdates","parameterNames":[]})", "parametersSubscribe"},
      {R"({"op":"subscribeConnectionGraph"})", "connectionGraph"},
      {R"({"op":"unsubscribeConnectionGraph"})", "connectionGraph"},
      {R"({"op":"fetchAsset","uri":"package://x","requestId":1})", "assets"},
  };
  for (const auto& [text, capability] : cases) {
    fx::Session session("s", two_channels());
    const auto status = only_status(session.on_client_text(text));
    EXPECT_EQ(status["level"], 2) << text;
    EXPECT_NE(status["message"].get<std::string>().find(capability), std::string::npos) << text;
  }
  fx::Session session("s", two_channels());
  const auto status = only_status(session.on_client_text(R"({"op":"dance"})"));
  EXPECT_EQ(status["level"], 2);
  EXPECT_NE(status["message"].get<std::string>().find("dance"), std::string::npos);
}

TEST(FoxgloveSession, MalformedTextThrowsProtocolErrorAndChangesNothing) {
  const char* cases[] = {
      "",
      "{",
      "not json",
      "[1,2]",
      R"("subscribe")",
      R"({"subscriptions":[]})",
      R"({"op":3})",
      R"({"op":"subscribe"})",
      R"({"op":"subscribe","subscriptions":{}})",
      R"({"op":"subscribe","subscriptions":[5]})",
      R"({"op":"subscribe","subscriptions":[{"id":1}]})",
      R"({"op":"subscribe","subscriptions":[{"channelId":7}]})",
      R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":7}]})",
      R"({"op":"subscribe","subscriptions":[{"id":1.5,"channelId":7}]})",
      R"({"op":"subscribe","subscriptions":[{"id":"1","channelId":7}]})",
      R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":7}]})",
      // the first entry is valid, the second not: neither is applied
      R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":7},{"id":2,"channelId":null}]})",
      R"({"op":"unsubscribe"})",
      R"({"op":"unsubscribe","subscriptionIds":3})",
      R"({"op":"unsubscribe","subscriptionIds":["a"]})",
  };
  for (const char* text : cases) {
    fx::Session session("s", two_channels());
    EXPECT_THROW(session.on_client_text(text), fx::ProtocolError) << text;
    EXPECT_TRUE(session.subscriptions().empty()) << text;
  }
}

TEST(FoxgloveSession, ClientBinaryFramesAreRefused) {
  fx::Session session("s", two_channels());
  const std::uint8_t publish[] = {0x01, 7, 0, 0, 0, 0x00, 0x01, 0x00, 0x00};
  const std::uint8_t service_call[] = {0x02, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0};
  const std::uint8_t unknown[] = {0x7f};
  EXPECT_THROW(session.on_client_binary(publish, sizeof publish), fx::ProtocolError);
  EXPECT_THROW(session.on_client_binary(service_call, sizeof service_call), fx::ProtocolError);
  EXPECT_THROW(session.on_client_binary(unknown, sizeof unknown), fx::ProtocolError);
  EXPECT_THROW(session.on_client_binary(nullptr, 0), fx::ProtocolError);
}

TEST(FoxgloveSystemChannels, EveryTopicOnceWithItsIdlSchema) {
  const auto channels = fx::system_channels();
  const auto& topics = swarm::dds::all_topics();
  ASSERT_EQ(channels.size(), topics.size());
  std::set<std::uint32_t> ids;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const auto& c = channels[i];
    EXPECT_TRUE(ids.insert(c.id).second);
    EXPECT_EQ(c.topic, topics[i].name);
    EXPECT_EQ(c.encoding, "cdr");
    EXPECT_EQ(c.schema_encoding, "omgidl");
    EXPECT_EQ(c.schema_name, swarm::dds::idl_schema(topics[i]).name);
    EXPECT_EQ(c.schema, swarm::dds::idl_schema(topics[i]).text);
    EXPECT_TRUE(c.schema_name.rfind("swarm::msg::", 0) == 0u || c.schema_name == "foxglove::Grid")
        << c.schema_name;
  }
  // A session accepts them (unique ids) and advertises them all.
  fx::Session session("s", channels);
  EXPECT_EQ(json::parse(session.opening_messages()[1])["channels"].size(), topics.size());
}
