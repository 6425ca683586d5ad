#pragma once
// An MCAP writer (https://mcap.dev/spec, major version 0), written from the public specification:
// there is no MCAP package in Debian. Messages go into uncompressed chunks, each followed by one
// Message Index per channel; the file ends with a summary (schemas, channels, statistics, metadata
// and chunk indexes, summary offsets) so that readers can seek, and every CRC the format has is
// filled in (data section, chunks, summary). Layout in docs/recording.md.
#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace swarm::recording {

/// CRC-32 (IEEE 802.3, as zlib's crc32): pass the previous value to continue over more bytes.
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

struct McapOptions {
  std::string profile;                     ///< Header profile ("" = none of the well-known ones)
  std::string library = "swarm-recorder";  ///< Header library
  std::size_t chunk_size = 1u << 20;       ///< a chunk is closed once its records reach this size
};

/// Writes one MCAP file to a stream, sequentially (no seeking). Not thread-safe. Schemas, channels
/// and metadata are written outside chunks; close() writes the last chunk and the summary. A
/// writer destroyed without close() leaves a file without summary (readable by streaming readers).
class McapWriter {
 public:
  McapWriter(std::ostream& out, McapOptions options = {});
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Returns the new schema's id (from 1).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& data);
  /// Returns the new channel's id (from 0).
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  /// Appends a message to the current chunk (sequence numbers count per channel from 0).
  void write_message(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
                     const std::uint8_t* data, std::size_t size);
  void write_metadata(const std::string& name, const std::map<std::string, std::string>& values);
  /// Flushes the open chunk and writes Data End, the summary and the footer. Idempotent.
  void close();

  std::uint64_t message_count() const { return message_count_; }
  std::uint64_t bytes_written() const { return offset_; }

 private:
  struct Index {
    std::uint64_t log_time;
    std::uint64_t offset;  // within the chunk's records
  };
  void emit(const std::vector<std::uint8_t>& bytes);
  void flush_chunk();
  void write_summary();

  std::ostream& out_;
  McapOptions options_;
  bool closed_ = false;
  std::uint64_t offset_ = 0;    // bytes written so far
  std::uint32_t data_crc_ = 0;  // CRC of every byte written before Data End
  std::vector<std::vector<std::uint8_t>> schema_records_, channel_records_;
  std::vector<std::vector<std::uint8_t>> chunk_index_records_, metadata_index_records_;
  std::map<std::uint16_t, std::uint32_t> sequence_;        // next sequence number per channel
  std::map<std::uint16_t, std::uint64_t> channel_counts_;  // messages per channel
  std::uint64_t message_count_ = 0, chunk_count_ = 0, metadata_count_ = 0;
  std::uint64_t first_time_ = 0, last_time_ = 0;
  // The open chunk.
  std::vector<std::uint8_t> chunk_;
  std::map<std::uint16_t, std::vector<Index>> chunk_indexes_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
};

}  // namespace swarm::recording
