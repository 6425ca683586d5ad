#include "swarm/devices/rssi_sampler.hpp"

#include <gtest/gtest.h>

#include "fake_port.hpp"
#include "swarm/core/config.hpp"
#include "swarm/core/error.hpp"

namespace swarm::devices {
namespace {
using testing::frame_data;
using testing::RecordingPort;

constexpr std::uint64_t kSource = 0x0013A20040AD142Eull;
constexpr long long kMs = 1'000'000;

codecs::Bytes from(std::uint64_t addr) {
  codecs::ReceivePacket p;
  p.source64 = addr;
  p.data = {1};
  return frame_data(p);
}

codecs::Bytes db_reply(std::uint8_t id, std::uint8_t minus_dbm, std::uint8_t status = 0) {
  codecs::AtCommandResponse r;
  r.frame_id = id;
  r.status = status;
  if (status == 0) r.data = {minus_dbm};
  return frame_data(r);
}

RssiConfig config(int n = 3) {
  RssiConfig c;
  c.source_address64 = kSource;
  c.samples_per_request = n;
  c.db_timeout_s = 0.1;
  c.request_timeout_s = 1.0;
  return c;
}

// Answers the last DB query with the given reading; returns the query's frame id.
std::uint8_t answer(RssiSampler& s, RecordingPort& port, std::uint8_t minus_dbm, long long t) {
  const auto q = std::get<codecs::AtCommand>(port.last());
  s.on_frame(db_reply(q.frame_id, minus_dbm), t);
  return q.frame_id;
}

TEST(RssiSummary, MedianAbsoluteDeviationRejectsOutliers) {
  const auto s = summarize_rssi({-50, -51, -49, -50, -80}, 3.0, 3.0);
  EXPECT_EQ(s.median_dbm, -50);
  EXPECT_EQ(s.kept, 4);
  EXPECT_EQ(s.rejected, 1);
  EXPECT_DOUBLE_EQ(s.mean_dbm, -50.0);
  const auto all = summarize_rssi({-60, -62}, 3.0, 3.0);  // within min_db: nothing rejected
  EXPECT_EQ(all.kept, 2);
  EXPECT_DOUBLE_EQ(all.mean_dbm, -61.0);
}

TEST(RssiSampler, QueriesDbAfterEachSourcePacketAndAveragesNReadings) {
  RecordingPort port;
  RssiSampler s(config(3), port);
  s.on_frame(from(kSource), 0);
  EXPECT_TRUE(port.sent.empty());  // no request: no query
  std::optional<RssiResult> result;
  s.request(0, 0, [&](const RssiResult& r) { result = r; });
  for (int i = 0; i < 3; ++i) {
    s.on_frame(from(kSource), (10 * i + 1) * kMs);
    ASSERT_EQ(port.sent.size(), static_cast<std::size_t>(i + 1));
    const auto q = std::get<codecs::AtCommand>(port.last());
    EXPECT_EQ(q.command[0], 'D');
    EXPECT_EQ(q.command[1], 'B');
    EXPECT_NE(q.frame_id, 0);
    answer(s, port, static_cast<std::uint8_t>(40 + i), (10 * i + 2) * kMs);
  }
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->status, RssiStatus::kOk);
  EXPECT_EQ(result->sample_count, 3);
  EXPECT_DOUBLE_EQ(result->dbm, -41.0);
  EXPECT_EQ(result->readings_dbm, (std::vector<double>{-40, -41, -42}));
  EXPECT_FALSE(s.busy());
}

TEST(RssiSampler, TheProtocolsTestVectorReplyReadsMinus40) {
  RecordingPort port;
  RssiSampler s(config(1), port);
  std::optional<RssiResult> result;
  s.request(1, 0, [&](const RssiResult& r) { result = r; });
  s.on_frame(from(kSource), 0);
  // The query the sampler sent is the protocols.md DB query when it is frame id 1.
  EXPECT_EQ(codecs::encode_frame(port.sent[0], codecs::ApiMode::kUnescaped),
            (codecs::Bytes{0x7E, 0x00, 0x04, 0x08, 0x01, 0x44, 0x42, 0x70}));
  const codecs::Bytes reply = {0x7E, 0x00, 0x06, 0x88, 0x01, 0x44, 0x42, 0x00, 0x28, 0xC8};
  s.on_frame(codecs::decode_frame(reply, codecs::ApiMode::kUnescaped).value, kMs);
  ASSERT_TRUE(result);
  EXPECT_EQ(result->dbm, -40.0);
}

TEST(RssiSampler, OtherTrafficBetweenSourceAndReplyDiscardsTheReading) {
  RecordingPort port;
  RssiSampler s(config(1), port);
  std::optional<RssiResult> result;
  s.request(1, 0, [&](const RssiResult& r) { result = r; });
  s.on_frame(from(kSource), 0);
  s.on_frame(from(0x1111), kMs);  // a foreign packet lands before the reply
  answer(s, port, 90, 2 * kMs);
  EXPECT_FALSE(result);
  EXPECT_EQ(s.stats().overwritten, 1u);
  codecs::TransmitStatus ack;  // an acknowledgement overwrites too
  s.on_frame(from(kSource), 3 * kMs);
  s.on_frame(frame_data(ack), 4 * kMs);
  answer(s, port, 90, 5 * kMs);
  EXPECT_EQ(s.stats().overwritten, 2u);
  s.on_frame(from(kSource), 6 * kMs);
  answer(s, port, 55, 7 * kMs);
  ASSERT_TRUE(result);
  EXPECT_EQ(result->dbm, -55.0);
  EXPECT_EQ(result->overwritten, 2);
}

TEST(RssiSampler, DbTimeoutAndRequestTimeoutAreReported) {
  RecordingPort port;
  RssiSampler s(config(3), port);
  std::optional<RssiResult> result;
  s.request(3, 0, [&](const RssiResult& r) { result = r; });
  s.on_frame(from(kSource), 0);
  s.on_frame(from(kSource), 10 * kMs);  // query outstanding: no second query
  EXPECT_EQ(port.sent.size(), 1u);
  s.poll(101 * kMs);
  EXPECT_EQ(s.stats().db_timeouts, 1u);
  const auto late_id = std::get<codecs::AtCommand>(port.last()).frame_id;
  s.on_frame(from(kSource), 110 * kMs);  // a new query after the timeout
  EXPECT_EQ(port.sent.size(), 2u);
  s.on_frame(db_reply(late_id, 60), 111 * kMs);  // the late reply to the first query is ignored
  EXPECT_EQ(s.stats().late_replies, 1u);
  answer(s, port, 45, 112 * kMs);
  s.poll(999 * kMs);
  EXPECT_FALSE(result);
  s.poll(1001 * kMs);
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status, RssiStatus::kPartial);
  EXPECT_EQ(result->sample_count, 1);
  EXPECT_EQ(result->dbm, -45.0);
  EXPECT_EQ(result->db_timeouts, 1);

  std::optional<RssiResult> none;
  s.request(2, 2000 * kMs, [&](const RssiResult& r) { none = r; });
  s.poll(3001 * kMs);
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, RssiStatus::kTimeout);
  EXPECT_EQ(none->sample_count, 0);
}

TEST(RssiSampler, ErrorsAndNewRequestCancelTheOld) {
  RecordingPort port;
  RssiSampler s(config(2), port);
  std::vector<RssiStatus> statuses;
  s.request(2, 0, [&](const RssiResult& r) { statuses.push_back(r.status); });
  s.on_frame(from(kSource), 0);
  s.on_frame(db_reply(std::get<codecs::AtCommand>(port.last()).frame_id, 0, 1), kMs);
  EXPECT_EQ(s.stats().db_errors, 1u);
  s.on_frame(codecs::Bytes{0x42}, kMs);
  EXPECT_EQ(s.stats().bad_frames, 1u);
  s.request(1, 2 * kMs, [&](const RssiResult& r) { statuses.push_back(r.status); });
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0], RssiStatus::kCancelled);
}

TEST(RssiConfigParse, ReadsAddressAndRejectsBadOnes) {
  const auto c = parse_rssi_config(ConfigNode::parse(
      R"({"source_address": "0013A20040AD142E", "samples": 7, "outlier": {"mad_k": 2.5}})",
      "r.json"));
  EXPECT_EQ(c.source_address64, kSource);
  EXPECT_EQ(c.samples_per_request, 7);
  EXPECT_EQ(c.outlier_mad_k, 2.5);
  EXPECT_THROW(parse_rssi_config(ConfigNode::parse(R"({"source_address": "xyz"})", "r.json")),
               InputError);
  EXPECT_THROW(parse_rssi_config(ConfigNode::parse(R"({"samples": 0})", "r.json")), InputError);
}

}  // namespace
}  // namespace swarm::devices
