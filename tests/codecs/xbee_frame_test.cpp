#include "swarm/codecs/xbee_frame.hpp"

#include <gtest/gtest.h>

namespace swarm::codecs {
namespace {

// Test vectors from /work/shared/guides/protocols.md.
const Bytes kDbQuery = {0x7E, 0x00, 0x04, 0x08, 0x01, 0x44, 0x42, 0x70};
const Bytes kDbReplyMinus40 = {0x7E, 0x00, 0x06, 0x88, 0x01, 0x44, 0x42, 0x00, 0x28, 0xC8};
const Bytes kTxStatus = {0x7E, 0x00, 0x07, 0x8B, 0x01, 0x7D, 0x84, 0x00, 0x00, 0x01, 0x71};
const Bytes kTxStatusAp2 = {0x7E, 0x00, 0x07, 0x8B, 0x01, 0x7D, 0x5D, 0x84, 0x00, 0x00, 0x01, 0x71};
const Bytes kHi = {0x7E, 0x00, 0x10, 0x10, 0x01, 0x00, 0x13, 0xA2, 0x00, 0x40,
                   0xAD, 0x14, 0x2E, 0xFF, 0xFE, 0x00, 0x00, 0x48, 0x69, 0x5C};

TransmitRequest hi_request() {
  TransmitRequest t;
  t.frame_id = 1;
  t.destination64 = 0x0013A20040AD142Eull;
  t.destination16 = 0xFFFE;
  t.data = {'H', 'i'};
  return t;
}

TEST(XbeeFrame, DbQueryMatchesVector) {
  AtCommand q;
  q.frame_id = 1;
  q.command = {'D', 'B'};
  EXPECT_EQ(encode_frame(ApiFrame{q}, ApiMode::kUnescaped), kDbQuery);
  EXPECT_EQ(encode_frame(ApiFrame{q}, ApiMode::kEscaped), kDbQuery);  // nothing to escape
}

TEST(XbeeFrame, DbReplyDecodesToMinus40) {
  const auto fd = decode_frame(kDbReplyMinus40, ApiMode::kUnescaped);
  ASSERT_TRUE(fd.ok()) << decode_error_name(fd.error);
  const auto f = decode_frame_data(fd.value);
  ASSERT_TRUE(f.ok());
  const auto* r = std::get_if<AtCommandResponse>(&f.value);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->frame_id, 1);
  EXPECT_EQ(r->command[0], 'D');
  EXPECT_EQ(r->command[1], 'B');
  EXPECT_EQ(r->status, 0);
  ASSERT_EQ(r->data.size(), 1u);
  EXPECT_EQ(-static_cast<int>(r->data[0]), -40);
  EXPECT_EQ(encode_frame(f.value, ApiMode::kUnescaped), kDbReplyMinus40);
}

TEST(XbeeFrame, TransmitStatusBothModes) {
  TransmitStatus s;
  s.frame_id = 1;
  s.destination16 = 0x7D84;
  s.retries = 0;
  s.delivery_status = 0;
  s.discovery_status = 1;
  EXPECT_EQ(encode_frame(ApiFrame{s}, ApiMode::kUnescaped), kTxStatus);
  EXPECT_EQ(encode_frame(ApiFrame{s}, ApiMode::kEscaped), kTxStatusAp2);
  for (auto [bytes, mode] :
       {std::pair{kTxStatus, ApiMode::kUnescaped}, std::pair{kTxStatusAp2, ApiMode::kEscaped}}) {
    const auto fd = decode_frame(bytes, mode);
    ASSERT_TRUE(fd.ok()) << decode_error_name(fd.error);
    const auto f = decode_frame_data(fd.value);
    ASSERT_TRUE(f.ok());
    const auto& st = std::get<TransmitStatus>(f.value);
    EXPECT_EQ(st.frame_id, 1);
    EXPECT_EQ(st.destination16, 0x7D84);
    EXPECT_EQ(st.delivery_status, 0);
    EXPECT_EQ(st.discovery_status, 1);
  }
  // The unescaped form read as AP=2 is a bad escape (7D 84 does not unescape to a special byte).
  EXPECT_EQ(decode_frame(kTxStatus, ApiMode::kEscaped).error, DecodeError::kBadEscape);
}

TEST(XbeeFrame, HiTransmitRequestMatchesVectorAndEscapes0x13) {
  EXPECT_EQ(encode_frame(ApiFrame{hi_request()}, ApiMode::kUnescaped), kHi);
  const Bytes esc = encode_frame(ApiFrame{hi_request()}, ApiMode::kEscaped);
  Bytes expected = kHi;
  expected.erase(expected.begin() + 6);  // the 0x13 of 0013A200...
  const std::uint8_t pair[] = {0x7D, 0x33};
  expected.insert(expected.begin() + 6, pair, pair + 2);
  EXPECT_EQ(esc, expected);
  const auto fd = decode_frame(esc, ApiMode::kEscaped);
  ASSERT_TRUE(fd.ok());
  const auto f = decode_frame_data(fd.value);
  const auto& t = std::get<TransmitRequest>(f.value);
  EXPECT_EQ(t.destination64, 0x0013A20040AD142Eull);
  EXPECT_EQ(t.data, (Bytes{'H', 'i'}));
}

TEST(XbeeFrame, ReceivePacketRoundTripsWithEveryEscapedByte) {
  ReceivePacket p;
  p.source64 = 0x7E7D11137E7D1113ull;
  p.source16 = 0x7D7E;
  p.options = 0x11;
  p.data = {0x7E, 0x7D, 0x11, 0x13, 0x00, 0xFF};
  for (auto mode : {ApiMode::kUnescaped, ApiMode::kEscaped}) {
    const Bytes wire = encode_frame(ApiFrame{p}, mode);
    if (mode == ApiMode::kEscaped) {
      for (std::size_t i = 1; i < wire.size(); ++i) EXPECT_NE(wire[i], 0x7E) << i;
    }
    const auto fd = decode_frame(wire, mode);
    ASSERT_TRUE(fd.ok());
    const auto f = decode_frame_data(fd.value);
    ASSERT_TRUE(f.ok());
    const auto& q = std::get<ReceivePacket>(f.value);
    EXPECT_EQ(q.source64, p.source64);
    EXPECT_EQ(q.source16, p.source16);
    EXPECT_EQ(q.options, p.options);
    EXPECT_EQ(q.data, p.data);
  }
}

TEST(XbeeFrame, SingleFrameRejectionsHaveReasons) {
  EXPECT_EQ(decode_frame(Bytes{}, ApiMode::kUnescaped).error, DecodeError::kTruncated);
  for (std::size_t n = 1; n < kHi.size(); ++n) {
    EXPECT_EQ(decode_frame(kHi.data(), n, ApiMode::kUnescaped).error, DecodeError::kTruncated) << n;
  }
  Bytes bad = kDbQuery;
  bad.back() ^= 1;
  EXPECT_EQ(decode_frame(bad, ApiMode::kUnescaped).error, DecodeError::kBadChecksum);
  bad = kDbQuery;
  bad[0] = 0x7F;
  EXPECT_EQ(decode_frame(bad, ApiMode::kUnescaped).error, DecodeError::kBadStart);
  bad = kDbQuery;
  bad.push_back(0);
  EXPECT_EQ(decode_frame(bad, ApiMode::kUnescaped).error, DecodeError::kTrailingBytes);
  EXPECT_EQ(decode_frame(Bytes{0x7E, 0x00, 0x00, 0xFF}, ApiMode::kUnescaped).error,
            DecodeError::kEmpty);
  EXPECT_EQ(decode_frame(Bytes{0x7E, 0x02, 0x01, 0x00}, ApiMode::kUnescaped).error,
            DecodeError::kOversized);
  // AP=2: a raw 7E inside a frame means the frame was cut short.
  Bytes cut = kTxStatusAp2;
  cut[4] = 0x7E;
  EXPECT_EQ(decode_frame(cut, ApiMode::kEscaped).error, DecodeError::kTruncated);
}

TEST(XbeeFrame, FrameDataRejections) {
  EXPECT_EQ(decode_frame_data(Bytes{}).error, DecodeError::kEmpty);
  EXPECT_EQ(decode_frame_data(Bytes{0x42, 1, 2}).error, DecodeError::kUnknownType);
  EXPECT_EQ(decode_frame_data(Bytes{0x88, 1, 'D', 'B'}).error, DecodeError::kTruncated);
  EXPECT_EQ(decode_frame_data(Bytes{0x8B, 1, 0, 0, 0, 0}).error, DecodeError::kTruncated);
  EXPECT_EQ(decode_frame_data(Bytes{0x8B, 1, 0, 0, 0, 0, 0, 0}).error, DecodeError::kTrailingBytes);
  EXPECT_EQ(decode_frame_data(Bytes(11, 0x90)).error, DecodeError::kTruncated);
  EXPECT_EQ(decode_frame_data(Bytes(13, 0x10)).error, DecodeError::kTruncated);
}

TEST(XbeeFrame, EncoderRefusesEmptyAndOversized) {
  EXPECT_TRUE(encode_frame(Bytes{}, ApiMode::kUnescaped).empty());
  EXPECT_TRUE(encode_frame(Bytes(kXbeeMaxFrameData + 1, 1), ApiMode::kUnescaped).empty());
  EXPECT_FALSE(encode_frame(Bytes(kXbeeMaxFrameData, 1), ApiMode::kUnescaped).empty());
}

class StreamTest : public ::testing::TestWithParam<ApiMode> {};

TEST_P(StreamTest, ReaderFindsFramesInAnyChunkingAndCountsGarbage) {
  const ApiMode mode = GetParam();
  AtCommandResponse r;
  r.frame_id = 1;
  r.data = {0x28};
  Bytes stream = {0x00, 0x11, 0x55};  // garbage before the first frame
  const Bytes f1 = encode_frame(ApiFrame{r}, mode);
  const Bytes f2 = encode_frame(ApiFrame{hi_request()}, mode);
  stream.insert(stream.end(), f1.begin(), f1.end());
  stream.push_back(0x01);  // garbage between frames
  stream.insert(stream.end(), f2.begin(), f2.end());
  for (std::size_t chunk : {std::size_t{1}, std::size_t{3}, stream.size()}) {
    FrameReader reader(mode);
    std::vector<Bytes> got;
    for (std::size_t i = 0; i < stream.size(); i += chunk) {
      reader.feed(stream.data() + i, std::min(chunk, stream.size() - i),
                  [&](const Bytes& fd) { got.push_back(fd); });
    }
    ASSERT_EQ(got.size(), 2u) << "chunk " << chunk;
    EXPECT_EQ(got[0], encode_frame_data(ApiFrame{r}));
    EXPECT_EQ(got[1], encode_frame_data(ApiFrame{hi_request()}));
    EXPECT_EQ(reader.stats().frames, 2u);
    EXPECT_EQ(reader.stats().garbage_bytes, 4u);
    EXPECT_EQ(reader.stats().rejected(), 0u);
  }
}

TEST_P(StreamTest, ReaderDropsBadChecksumAndRecovers) {
  const ApiMode mode = GetParam();
  Bytes bad = encode_frame(ApiFrame{hi_request()}, mode);
  bad.back() ^= 0x01;
  const Bytes good = (mode == ApiMode::kEscaped) ? kTxStatusAp2 : kTxStatus;
  Bytes stream = bad;
  stream.insert(stream.end(), good.begin(), good.end());
  FrameReader reader(mode);
  int frames = 0;
  reader.feed(stream.data(), stream.size(), [&](const Bytes& fd) {
    ++frames;
    EXPECT_EQ(fd[0], 0x8B);
  });
  EXPECT_EQ(frames, 1);
  EXPECT_EQ(reader.stats().bad_checksum, 1u);
}

TEST_P(StreamTest, ReaderRejectsOversizedAndEmpty) {
  const ApiMode mode = GetParam();
  Bytes stream = {0x7E, 0x7F, 0xFF};  // length 0x7FFF > buffer
  stream.insert(stream.end(), kDbQuery.begin(), kDbQuery.end());
  const Bytes empty = {0x7E, 0x00, 0x00, 0xFF};
  stream.insert(stream.end(), empty.begin(), empty.end());
  stream.insert(stream.end(), kDbQuery.begin(), kDbQuery.end());
  FrameReader reader(mode);
  int frames = 0;
  reader.feed(stream.data(), stream.size(), [&](const Bytes&) { ++frames; });
  EXPECT_EQ(reader.stats().oversized, 1u);
  EXPECT_EQ(reader.stats().empty, 1u);
  // In AP=2 the 7E of the following frame resynchronises at once; in AP=1 the reader searches on.
  EXPECT_EQ(frames, 2);
}

INSTANTIATE_TEST_SUITE_P(BothModes, StreamTest,
                         ::testing::Values(ApiMode::kUnescaped, ApiMode::kEscaped),
                         [](const auto& param_info) {
                           return param_info.param == ApiMode::kEscaped ? "AP2" : "AP1";
                         });

TEST(XbeeStream, Ap2TruncatedFrameIsCountedAndNextFrameStillArrives) {
  Bytes stream(kHi.begin(), kHi.begin() + 9);  // a cut-off transmit request
  stream.insert(stream.end(), kDbQuery.begin(), kDbQuery.end());
  FrameReader reader(ApiMode::kEscaped);
  std::vector<Bytes> got;
  reader.feed(stream.data(), stream.size(), [&](const Bytes& fd) { got.push_back(fd); });
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0][0], 0x08);
  EXPECT_EQ(reader.stats().truncated, 1u);
}

TEST(XbeeStream, FlushCountsPartialFrame) {
  FrameReader reader(ApiMode::kUnescaped);
  reader.feed(kHi.data(), 5, {});
  reader.flush();
  EXPECT_EQ(reader.stats().truncated, 1u);
  reader.feed(kDbQuery.data(), kDbQuery.size(), {});
  EXPECT_EQ(reader.stats().frames, 1u);
}

TEST(XbeeStream, BadEscapeCounted) {
  const Bytes s = {0x7E, 0x00, 0x7D, 0x00, 0x01};
  FrameReader reader(ApiMode::kEscaped);
  reader.feed(s.data(), s.size(), {});
  EXPECT_EQ(reader.stats().bad_escape, 1u);
}

}  // namespace
}  // namespace swarm::codecs
