// The MCAP writer against the specification (https://mcap.dev/spec): the byte layout of a small
// file, read back here with a parser of the test's own, every offset and every CRC.
#include "swarm/recording/mcap_writer.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

namespace {

using swarm::recording::crc32;
using swarm::recording::McapOptions;
using swarm::recording::McapWriter;
using Buffer = std::vector<std::uint8_t>;

const Buffer kMagic = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

struct Record {
  std::uint8_t opcode;
  std::size_t offset;  // of the opcode byte, in the buffer parsed
  Buffer body;
};

/// Reads little-endian fields of a record body in order.
struct Fields {
  const Buffer& b;
  std::size_t pos = 0;
  /// An n-byte unsigned field (n <= 8).
  std::uint64_t uint(std::size_t n) {
    EXPECT_LE(n, 8u);
    EXPECT_LE(pos + n, b.size());
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(b.at(pos + i)) << (8 * i);
    pos += n;
    return v;
  }
  std::string str() {
    const auto n = uint(4);
    std::string s(b.begin() + static_cast<long>(pos), b.begin() + static_cast<long>(pos + n));
    pos += n;
    return s;
  }
  void skip(std::size_t n) { pos += n; }
  Buffer rest() { return Buffer(b.begin() + static_cast<long>(pos), b.end()); }
};

std::vector<Record> records(const Buffer& b, std::size_t from, std::size_t to) {
  std::vector<Record> out;
  std::size_t pos = from;
  while (pos < to) {
    Fields f{b, pos + 1};
    const auto length = f.uint(8);
    out.push_back({b[pos], pos,
                   Buffer(b.begin() + static_cast<long>(pos + 9),
                          b.begin() + static_cast<long>(pos + 9 + length))});
    pos += 9 + length;
  }
  EXPECT_EQ(pos, to);
  return out;
}

Buffer small_file(std::size_t chunk_size = 1 << 20, int messages = 2) {
  std::ostringstream out;
  McapOptions options;
  options.library = "test-lib";
  options.chunk_size = chunk_size;
  McapWriter w(out, options);
  const auto schema =
      w.add_schema("swarm::msg::ClockTick", "omgidl", "struct ClockTick { int64 t; };");
  EXPECT_EQ(schema, 1);
  const auto channel = w.add_channel(schema, "rt/swarm/clock", "cdr", {{"k", "v"}});
  EXPECT_EQ(channel, 0);
  for (int i = 0; i < messages; ++i) {
    const Buffer payload = {0, 1, 0, 0, static_cast<std::uint8_t>(i)};
    w.write_message(channel, 1000 + 10 * static_cast<std::uint64_t>(messages - i), 500,
                    payload.data(), payload.size());
  }
  w.write_metadata("run", {{"run_id", "r1"}, {"seed", "42"}});
  w.close();
  const auto s = out.str();
  return Buffer(s.begin(), s.end());
}

TEST(Crc32, MatchesTheIeeeCheckValueAndChains) {
  const std::string check = "123456789";
  const auto* data = reinterpret_cast<const std::uint8_t*>(check.data());
  EXPECT_EQ(crc32(data, check.size()), 0xCBF43926u);
  EXPECT_EQ(crc32(data + 4, 5, crc32(data, 4)), 0xCBF43926u);
  EXPECT_EQ(crc32(data, 0), 0u);
}

TEST(McapWriter, SmallFileHasTheSpecifiedRecordsInOrder) {
  const auto b = small_file();
  ASSERT_GT(b.size(), 16u);
  EXPECT_TRUE(std::equal(kMagic.begin(), kMagic.end(), b.begin()));
  EXPECT_TRUE(std::equal(kMagic.begin(), kMagic.end(), b.end() - 8));
  const auto all = records(b, 8, b.size() - 8);
  std::vector<int> opcodes;
  for (const auto& r : all) opcodes.push_back(r.opcode);
  // Header, Schema, Channel, Metadata (written at once; the chunk is still open), Chunk, Message
  // Index, Data End; summary: Schema, Channel, Statistics, Chunk Index, Metadata Index; five
  // Summary Offsets; Footer.
  EXPECT_EQ(opcodes, (std::vector<int>{0x01, 0x03, 0x04, 0x0C, 0x06, 0x07, 0x0F, 0x03, 0x04, 0x0B,
                                       0x08, 0x0D, 0x0E, 0x0E, 0x0E, 0x0E, 0x0E, 0x02}));
  // Header: profile "" and library, exact bytes.
  EXPECT_EQ(all[0].body, (Buffer{0, 0, 0, 0, 8, 0, 0, 0, 't', 'e', 's', 't', '-', 'l', 'i', 'b'}));
  Fields schema{all[1].body};
  EXPECT_EQ(schema.uint(2), 1u);
  EXPECT_EQ(schema.str(), "swarm::msg::ClockTick");
  EXPECT_EQ(schema.str(), "omgidl");
  EXPECT_EQ(schema.str(), "struct ClockTick { int64 t; };");
  Fields channel{all[2].body};
  EXPECT_EQ(channel.uint(2), 0u);
  EXPECT_EQ(channel.uint(2), 1u);
  EXPECT_EQ(channel.str(), "rt/swarm/clock");
  EXPECT_EQ(channel.str(), "cdr");
  EXPECT_EQ(channel.uint(4), 10u);  // map byte length: "k" and "v" with their lengths
  EXPECT_EQ(channel.str(), "k");
  EXPECT_EQ(channel.str(), "v");
  // The summary repeats the schema and channel records byte for byte.
  EXPECT_EQ(all[7].body, all[1].body);
  EXPECT_EQ(all[8].body, all[2].body);
  Fields metadata{all[3].body};
  EXPECT_EQ(metadata.str(), "run");
  metadata.uint(4);
  EXPECT_EQ(metadata.str(), "run_id");
  EXPECT_EQ(metadata.str(), "r1");
}

TEST(McapWriter, ChunkMessageIndexAndChunkIndexPointAtEachOther) {
  const auto b = small_file();
  const auto all = records(b, 8, b.size() - 8);
  const auto& chunk = all[4];
  Fields c{chunk.body};
  EXPECT_EQ(c.uint(8), 1010u);  // message_start_time
  EXPECT_EQ(c.uint(8), 1020u);  // message_end_time
  const auto uncompressed_size = c.uint(8);
  const auto uncompressed_crc = c.uint(4);
  EXPECT_EQ(c.str(), "");  // compression: none
  EXPECT_EQ(c.uint(8), uncompressed_size);
  const Buffer inner = c.rest();
  ASSERT_EQ(inner.size(), uncompressed_size);
  EXPECT_EQ(crc32(inner.data(), inner.size()), uncompressed_crc);
  const auto messages = records(inner, 0, inner.size());
  ASSERT_EQ(messages.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    Fields m{messages[i].body};
    EXPECT_EQ(m.uint(2), 0u);
    EXPECT_EQ(m.uint(4), i);               // sequence
    EXPECT_EQ(m.uint(8), 1020u - 10 * i);  // log time
    EXPECT_EQ(m.uint(8), 500u);            // publish time
    EXPECT_EQ(m.rest(), (Buffer{0, 1, 0, 0, static_cast<std::uint8_t>(i)}));
  }
  // Message Index: entries sorted by log time, offsets into the chunk's records.
  Fields index{all[5].body};
  EXPECT_EQ(index.uint(2), 0u);
  EXPECT_EQ(index.uint(4), 32u);
  EXPECT_EQ(index.uint(8), 1010u);
  EXPECT_EQ(index.uint(8), messages[1].offset);
  EXPECT_EQ(index.uint(8), 1020u);
  EXPECT_EQ(index.uint(8), messages[0].offset);
  // Chunk Index: where the chunk and its message indexes are in the file.
  Fields ci{all[10].body};
  EXPECT_EQ(ci.uint(8), 1010u);
  EXPECT_EQ(ci.uint(8), 1020u);
  EXPECT_EQ(ci.uint(8), chunk.offset);
  EXPECT_EQ(ci.uint(8), 9 + chunk.body.size());
  EXPECT_EQ(ci.uint(4), 10u);
  EXPECT_EQ(ci.uint(2), 0u);
  EXPECT_EQ(ci.uint(8), all[5].offset);
  EXPECT_EQ(ci.uint(8), 9 + all[5].body.size());  // message_index_length
  EXPECT_EQ(ci.str(), "");
  EXPECT_EQ(ci.uint(8), uncompressed_size);  // compressed size = uncompressed: no compression
  EXPECT_EQ(ci.uint(8), uncompressed_size);
  // Metadata Index points at the Metadata record.
  Fields mi{all[11].body};
  EXPECT_EQ(mi.uint(8), all[3].offset);
  EXPECT_EQ(mi.uint(8), 9 + all[3].body.size());
  EXPECT_EQ(mi.str(), "run");
}

TEST(McapWriter, DataEndSummaryOffsetsAndFooterCarryTheRightOffsetsAndCrcs) {
  const auto b = small_file();
  const auto all = records(b, 8, b.size() - 8);
  const auto& data_end = all[6];
  EXPECT_EQ(Fields{data_end.body}.uint(4), crc32(b.data(), data_end.offset));
  Fields stats{all[9].body};
  EXPECT_EQ(stats.uint(8), 2u);  // messages
  EXPECT_EQ(stats.uint(2), 1u);  // schemas
  EXPECT_EQ(stats.uint(4), 1u);  // channels
  EXPECT_EQ(stats.uint(4), 0u);  // attachments
  EXPECT_EQ(stats.uint(4), 1u);  // metadata
  EXPECT_EQ(stats.uint(4), 1u);  // chunks
  EXPECT_EQ(stats.uint(8), 1010u);
  EXPECT_EQ(stats.uint(8), 1020u);
  EXPECT_EQ(stats.uint(4), 10u);
  EXPECT_EQ(stats.uint(2), 0u);
  EXPECT_EQ(stats.uint(8), 2u);
  const auto& footer = all.back();
  Fields f{footer.body};
  const auto summary_start = f.uint(8);
  const auto summary_offset_start = f.uint(8);
  const auto summary_crc = f.uint(4);
  EXPECT_EQ(summary_start, all[7].offset);
  EXPECT_EQ(summary_offset_start, all[12].offset);
  EXPECT_EQ(summary_crc,
            crc32(b.data() + summary_start, footer.offset + 1 + 8 + 16 - summary_start));
  // Each Summary Offset names its group's opcode, start and length.
  const std::vector<std::pair<int, std::size_t>> groups = {
      {0x03, 7}, {0x04, 8}, {0x0B, 9}, {0x08, 10}, {0x0D, 11}};
  for (std::size_t g = 0; g < groups.size(); ++g) {
    Fields so{all[12 + g].body};
    EXPECT_EQ(so.uint(1), static_cast<std::uint64_t>(groups[g].first));
    const auto& first = all[groups[g].second];
    EXPECT_EQ(so.uint(8), first.offset);
    EXPECT_EQ(so.uint(8), 9 + first.body.size());
  }
}

TEST(McapWriter, ChunksCloseAtTheirSizeAndEveryMessageIsIndexedOnce) {
  const auto b = small_file(/*chunk_size=*/100, /*messages=*/50);
  const auto all = records(b, 8, b.size() - 8);
  std::size_t chunks = 0, chunk_indexes = 0, indexed = 0, messages = 0;
  for (const auto& r : all) {
    if (r.opcode == 0x06) {
      ++chunks;
      Fields c{r.body};
      c.skip(8 * 3 + 4);  // start and end time, uncompressed size and crc
      c.str();
      c.uint(8);
      const auto inner = c.rest();
      messages += records(inner, 0, inner.size()).size();
    }
    if (r.opcode == 0x08) ++chunk_indexes;
    if (r.opcode == 0x07) indexed += Fields{r.body, 2}.uint(4) / 16;
  }
  EXPECT_GT(chunks, 10u);
  EXPECT_EQ(chunk_indexes, chunks);
  EXPECT_EQ(messages, 50u);
  EXPECT_EQ(indexed, 50u);
}

TEST(McapWriter, AFileWithoutMessagesIsStillComplete) {
  std::ostringstream out;
  { McapWriter w(out); }  // closed by the destructor
  const auto s = out.str();
  const Buffer b(s.begin(), s.end());
  const auto all = records(b, 8, b.size() - 8);
  EXPECT_EQ(all.front().opcode, 0x01);
  EXPECT_EQ(all[1].opcode, 0x0F);
  EXPECT_EQ(all.back().opcode, 0x02);
}

}  // namespace
