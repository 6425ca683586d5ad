#include "swarm/recording/mcap_writer.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace swarm::recording {
namespace {

constexpr std::uint8_t kMagic[] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}

/// Little-endian field encoders of the specification's primitive types.
struct Bytes {
  std::vector<std::uint8_t> b;
  template <typename T>
  Bytes& le(T value) {
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      b.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(value) >> (8 * i)));
    }
    return *this;
  }
  Bytes& u8(std::uint8_t v) { return le(v); }
  Bytes& u16(std::uint16_t v) { return le(v); }
  Bytes& u32(std::uint32_t v) { return le(v); }
  Bytes& u64(std::uint64_t v) { return le(v); }
  Bytes& raw(const std::uint8_t* data, std::size_t n) {
    b.insert(b.end(), data, data + n);
    return *this;
  }
  Bytes& raw(const std::vector<std::uint8_t>& v) { return raw(v.data(), v.size()); }
  Bytes& str(const std::string& s) {  // String: uint32 length, then UTF-8 bytes
    u32(static_cast<std::uint32_t>(s.size()));
    return raw(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  }
  Bytes& map(
      const std::map<std::string, std::string>& m) {  // Map<string,string>: byte length first
    Bytes entries;
    for (const auto& [k, v] : m) entries.str(k).str(v);
    u32(static_cast<std::uint32_t>(entries.b.size()));
    return raw(entries.b);
  }
};

/// opcode, uint64 content length, content.
std::vector<std::uint8_t> record(Opcode op, const Bytes& content) {
  Bytes r;
  r.u8(op).u64(content.b.size()).raw(content.b);
  return r.b;
}

}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
  static const auto table = make_crc_table();
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

McapWriter::McapWriter(std::ostream& out, McapOptions options)
    : out_(out), options_(std::move(options)) {
  emit(std::vector<std::uint8_t>(std::begin(kMagic), std::end(kMagic)));
  emit(record(kHeader, Bytes().str(options_.profile).str(options_.library)));
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (...) {  // a destructor must not throw; the stream's state tells the owner
  }
}

void McapWriter::emit(const std::vector<std::uint8_t>& bytes) {
  out_.write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw std::runtime_error("MCAP: write failed");
  data_crc_ = crc32(bytes.data(), bytes.size(), data_crc_);
  offset_ += bytes.size();
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     const std::string& data) {
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);  // 0 = no schema
  Bytes content;
  content.u16(id).str(name).str(encoding).str(data);  // data: uint32-length-prefixed bytes
  schema_records_.push_back(record(kSchema, content));
  emit(schema_records_.back());
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  const auto id = static_cast<std::uint16_t>(channel_records_.size());
  Bytes content;
  content.u16(id).u16(schema_id).str(topic).str(message_encoding).map(metadata);
  channel_records_.push_back(record(kChannel, content));
  emit(channel_records_.back());
  return id;
}

void McapWriter::write_message(std::uint16_t channel_id, std::uint64_t log_time,
                               std::uint64_t publish_time, const std::uint8_t* data,
                               std::size_t size) {
  if (closed_) throw std::logic_error("MCAP: message after close");
  if (channel_id >= channel_records_.size()) throw std::logic_error("MCAP: unknown channel");
  if (chunk_.empty()) chunk_start_ = chunk_end_ = log_time;
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_indexes_[channel_id].push_back({log_time, chunk_.size()});
  Bytes content;
  content.u16(channel_id)
      .u32(sequence_[channel_id]++)
      .u64(log_time)
      .u64(publish_time)
      .raw(data, size);
  const auto r = record(kMessage, content);
  chunk_.insert(chunk_.end(), r.begin(), r.end());
  if (message_count_ == 0) first_time_ = last_time_ = log_time;
  first_time_ = std::min(first_time_, log_time);
  last_time_ = std::max(last_time_, log_time);
  ++message_count_;
  ++channel_counts_[channel_id];
  if (chunk_.size() >= options_.chunk_size) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  const std::uint64_t chunk_offset = offset_;
  Bytes content;
  content.u64(chunk_start_).u64(chunk_end_).u64(chunk_.size());
  content.u32(crc32(chunk_.data(), chunk_.size())).str("");  // compression "": none
  content.u64(chunk_.size()).raw(chunk_);
  const auto chunk_record = record(kChunk, content);
  emit(chunk_record);

  // One Message Index per channel of the chunk, entries in log-time order.
  const std::uint64_t indexes_offset = offset_;
  Bytes offsets;
  for (auto& [channel, entries] : chunk_indexes_) {
    std::stable_sort(entries.begin(), entries.end(),
                     [](const Index& a, const Index& b) { return a.log_time < b.log_time; });
    Bytes tuples;
    for (const auto& e : entries) tuples.u64(e.log_time).u64(e.offset);
    Bytes index;
    index.u16(channel).u32(static_cast<std::uint32_t>(tuples.b.size())).raw(tuples.b);
    offsets.u16(channel).u64(offset_);
    emit(record(kMessageIndex, index));
  }
  Bytes chunk_index;
  chunk_index.u64(chunk_start_).u64(chunk_end_).u64(chunk_offset).u64(chunk_record.size());
  chunk_index.u32(static_cast<std::uint32_t>(offsets.b.size())).raw(offsets.b);
  chunk_index.u64(offset_ - indexes_offset).str("").u64(chunk_.size()).u64(chunk_.size());
  chunk_index_records_.push_back(record(kChunkIndex, chunk_index));
  ++chunk_count_;
  chunk_.clear();
  chunk_indexes_.clear();
}

void McapWriter::write_metadata(const std::string& name,
                                const std::map<std::string, std::string>& values) {
  if (closed_) throw std::logic_error("MCAP: metadata after close");
  const auto r = record(kMetadata, Bytes().str(name).map(values));
  Bytes index;
  index.u64(offset_).u64(r.size()).str(name);
  metadata_index_records_.push_back(record(kMetadataIndex, index));
  ++metadata_count_;
  emit(r);
}

void McapWriter::close() {
  if (closed_) return;
  closed_ = true;
  flush_chunk();
  emit(record(kDataEnd, Bytes().u32(data_crc_)));
  write_summary();
  out_.flush();
}

void McapWriter::write_summary() {
  const std::uint64_t summary_start = offset_;
  std::vector<std::uint8_t> summary;
  std::vector<std::vector<std::uint8_t>> offsets;
  auto group = [&](Opcode op, const std::vector<std::vector<std::uint8_t>>& records) {
    if (records.empty()) return;
    const std::uint64_t start = summary_start + summary.size();
    for (const auto& r : records) summary.insert(summary.end(), r.begin(), r.end());
    offsets.push_back(record(
        kSummaryOffset, Bytes().u8(op).u64(start).u64(summary_start + summary.size() - start)));
  };
  Bytes counts;
  for (const auto& [channel, n] : channel_counts_) counts.u16(channel).u64(n);
  Bytes stats;
  stats.u64(message_count_).u16(static_cast<std::uint16_t>(schema_records_.size()));
  stats.u32(static_cast<std::uint32_t>(channel_records_.size())).u32(0);  // no attachments
  stats.u32(static_cast<std::uint32_t>(metadata_count_))
      .u32(static_cast<std::uint32_t>(chunk_count_));
  stats.u64(first_time_).u64(last_time_);
  stats.u32(static_cast<std::uint32_t>(counts.b.size())).raw(counts.b);

  group(kSchema, schema_records_);
  group(kChannel, channel_records_);
  group(kStatistics, {record(kStatistics, stats)});
  group(kChunkIndex, chunk_index_records_);
  group(kMetadataIndex, metadata_index_records_);
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& r : offsets) summary.insert(summary.end(), r.begin(), r.end());

  // The footer's CRC covers the summary and the footer up to (not including) the CRC itself.
  Bytes footer_head;
  footer_head.u8(kFooter).u64(8 + 8 + 4).u64(summary_start).u64(summary_offset_start);
  std::uint32_t crc = crc32(summary.data(), summary.size());
  crc = crc32(footer_head.b.data(), footer_head.b.size(), crc);
  emit(summary);
  emit(footer_head.u32(crc).b);
  emit(std::vector<std::uint8_t>(std::begin(kMagic), std::end(kMagic)));
}

}  // namespace swarm::recording
