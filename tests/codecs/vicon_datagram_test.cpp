#include "swarm/codecs/vicon_datagram.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace swarm::codecs {
namespace {

using Bytes = std::vector<std::uint8_t>;

ViconObject robot1() {
  ViconObject o;
  o.name = "robot1";
  o.translation_mm = {1000.0, 2000.0, 0.0};
  return o;
}

TEST(ViconDatagram, EncodesProtocolsTestVectorByteForByte) {
  const auto enc = encode_vicon_datagram(1234, {robot1()});
  ASSERT_TRUE(enc.ok());
  const Bytes& b = enc.value;
  ASSERT_EQ(b.size(), 80u);
  const Bytes head = {0xd2, 0x04, 0x00, 0x00, 0x01, 0x00, 0x48, 0x00};
  const Bytes x = {0x00, 0x00, 0x00, 0x00, 0x00, 0x40, 0x8f, 0x40};
  EXPECT_EQ(Bytes(b.begin(), b.begin() + 8), head);
  EXPECT_EQ(Bytes(b.begin() + 32, b.begin() + 40), x);
  EXPECT_EQ(std::memcmp(b.data() + 8, "robot1\0\0", 8), 0);
  // y = 2000.0 = 0x409F400000000000 at b+35 = 40.
  const Bytes y = {0x00, 0x00, 0x00, 0x00, 0x00, 0x40, 0x9f, 0x40};
  EXPECT_EQ(Bytes(b.begin() + 40, b.begin() + 48), y);
}

TEST(ViconDatagram, DecodesTestVector) {
  // Built by hand from protocols.md, not by the encoder.
  Bytes b(80, 0);
  const std::uint8_t head[] = {0xd2, 0x04, 0x00, 0x00, 0x01, 0x00, 0x48, 0x00};
  std::memcpy(b.data(), head, 8);
  std::memcpy(b.data() + 8, "robot1", 6);
  const std::uint8_t x[] = {0, 0, 0, 0, 0, 0x40, 0x8f, 0x40};
  const std::uint8_t y[] = {0, 0, 0, 0, 0, 0x40, 0x9f, 0x40};
  std::memcpy(b.data() + 32, x, 8);
  std::memcpy(b.data() + 40, y, 8);
  const auto d = decode_vicon_datagram(b.data(), b.size());
  ASSERT_TRUE(d.ok()) << decode_error_name(d.error);
  EXPECT_EQ(d.value.frame_number, 1234u);
  ASSERT_EQ(d.value.objects.size(), 1u);
  EXPECT_EQ(d.value.objects[0].name, "robot1");
  EXPECT_EQ(d.value.objects[0].translation_mm[0], 1000.0);
  EXPECT_EQ(d.value.objects[0].translation_mm[1], 2000.0);
  EXPECT_EQ(d.value.objects[0].translation_mm[2], 0.0);
}

TEST(ViconDatagram, RoundTripsSeveralObjectsExactly) {
  std::vector<ViconObject> objs;
  for (int i = 0; i < 12; ++i) {
    ViconObject o;
    o.name = "robot" + std::to_string(i);
    o.translation_mm = {i * 101.25, -i * 7.5e-3, 3.0};
    o.rotation_rad = {0.0, 1e-9 * i, -3.14159 + i * 0.5};
    objs.push_back(o);
  }
  objs[3].name = std::string(24, 'n');  // full-width name without a NUL
  const auto enc = encode_vicon_datagram(0xFFFFFFFFu, objs);
  ASSERT_TRUE(enc.ok());
  const auto dec = decode_vicon_datagram(enc.value.data(), enc.value.size());
  ASSERT_TRUE(dec.ok());
  EXPECT_EQ(dec.value.frame_number, 0xFFFFFFFFu);
  ASSERT_EQ(dec.value.objects.size(), objs.size());
  for (std::size_t i = 0; i < objs.size(); ++i) {
    EXPECT_EQ(dec.value.objects[i].name, objs[i].name);
    EXPECT_EQ(dec.value.objects[i].translation_mm, objs[i].translation_mm);
    EXPECT_EQ(dec.value.objects[i].rotation_rad, objs[i].rotation_rad);
  }
}

TEST(ViconDatagram, ZeroObjectsIsAValidFrame) {
  const auto enc = encode_vicon_datagram(7, {});
  ASSERT_TRUE(enc.ok());
  EXPECT_EQ(enc.value.size(), 5u);
  const auto dec = decode_vicon_datagram(enc.value.data(), enc.value.size());
  ASSERT_TRUE(dec.ok());
  EXPECT_EQ(dec.value.frame_number, 7u);
  EXPECT_TRUE(dec.value.objects.empty());
}

TEST(ViconDatagram, RejectsEveryTruncation) {
  const auto enc = encode_vicon_datagram(1234, {robot1(), robot1()});
  ASSERT_TRUE(enc.ok());
  EXPECT_EQ(decode_vicon_datagram(enc.value.data(), 0).error, DecodeError::kEmpty);
  for (std::size_t n = 1; n < enc.value.size(); ++n) {
    const auto d = decode_vicon_datagram(enc.value.data(), n);
    EXPECT_EQ(d.error, DecodeError::kTruncated) << "length " << n;
    EXPECT_TRUE(d.value.objects.empty());
  }
}

TEST(ViconDatagram, RejectsTrailingAndOversized) {
  auto b = encode_vicon_datagram(1, {robot1()}).value;
  b.push_back(0);
  EXPECT_EQ(decode_vicon_datagram(b.data(), b.size()).error, DecodeError::kTrailingBytes);
  Bytes huge(kViconMaxDatagramBytes + 1, 0);
  EXPECT_EQ(decode_vicon_datagram(huge.data(), huge.size()).error, DecodeError::kOversized);
}

TEST(ViconDatagram, RejectsObjectItemOfWrongSize) {
  auto b = encode_vicon_datagram(1, {robot1()}).value;
  b[5 + 1] = 71;  // declared object size 71 instead of 72
  EXPECT_EQ(decode_vicon_datagram(b.data(), b.size() - 1).error, DecodeError::kBadLength);
}

TEST(ViconDatagram, SkipsUnknownItemIds) {
  auto b = encode_vicon_datagram(9, {robot1()}).value;
  // Append an unknown item (id 5, 4 bytes of data) and bump the item count.
  b[4] = 2;
  const std::uint8_t extra[] = {5, 4, 0, 1, 2, 3, 4};
  b.insert(b.end(), extra, extra + sizeof(extra));
  const auto d = decode_vicon_datagram(b.data(), b.size());
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.value.skipped_items, 1u);
  ASSERT_EQ(d.value.objects.size(), 1u);
  EXPECT_EQ(d.value.objects[0].name, "robot1");
}

TEST(ViconDatagram, DropsNonFiniteObjectsAndCountsThem) {
  auto nan_obj = robot1();
  nan_obj.name = "ghost";
  nan_obj.rotation_rad[2] = std::numeric_limits<double>::quiet_NaN();
  const auto enc = encode_vicon_datagram(2, {nan_obj, robot1()});
  const auto d = decode_vicon_datagram(enc.value.data(), enc.value.size());
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.value.non_finite_objects, 1u);
  ASSERT_EQ(d.value.objects.size(), 1u);
  EXPECT_EQ(d.value.objects[0].name, "robot1");
}

TEST(ViconDatagram, EncoderRejectsBadNamesAndTooManyObjects) {
  auto o = robot1();
  o.name = std::string(25, 'x');
  EXPECT_EQ(encode_vicon_datagram(1, {o}).error, DecodeError::kBadValue);
  o.name = std::string("a\0b", 3);
  EXPECT_EQ(encode_vicon_datagram(1, {o}).error, DecodeError::kBadValue);
  EXPECT_EQ(encode_vicon_datagram(1, std::vector<ViconObject>(256, robot1())).error,
            DecodeError::kBadValue);
  EXPECT_TRUE(encode_vicon_datagram(1, std::vector<ViconObject>(255, robot1())).ok());
}

TEST(ViconDatagram, GarbageNeverDecodesAsFrameWithBogusObjects) {
  // Deterministic pseudo-random garbage: whatever decodes must be self-consistent.
  std::uint64_t s = 0x9E3779B97F4A7C15ull;
  int decoded = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Bytes b(static_cast<std::size_t>(trial % 200));
    for (auto& c : b) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      c = static_cast<std::uint8_t>(s >> 56);
    }
    const auto d = decode_vicon_datagram(b.data(), b.size());
    if (d.ok()) {
      ++decoded;
      EXPECT_LE(d.value.objects.size() + d.value.non_finite_objects + d.value.skipped_items, 255u);
    } else {
      EXPECT_TRUE(d.value.objects.empty());
    }
  }
  EXPECT_LT(decoded, 2000);
}

}  // namespace
}  // namespace swarm::codecs
