#pragma once
// Readers that only copy bytes: the DDS listener takes each serialized sample as it arrived (CDR
// with its encapsulation header) and hands it on; conversion to JSON (CdrDecoder) happens later, on
// the consumer's own thread. The recorder and the monitor read this way so a slow consumer never
// holds up a DDS thread (DynamicReader converts inside the listener, about 230 us a sample).
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "swarm/dds/drop_counter.hpp"
#include "swarm/dds/participant.hpp"

namespace swarm::dds {

/// One received sample, still serialized.
struct RawSample {
  const TopicSpec* topic = nullptr;
  std::vector<std::uint8_t> cdr;      ///< serialized payload, with its 4-byte encapsulation header
  std::int64_t source_stamp_ns = 0;   ///< writer's source timestamp
  std::int64_t receive_stamp_ns = 0;  ///< when this process took it
  std::string writer_guid;
};

/// A sample's JSON as one line of text. Strings from the bus may hold any bytes: invalid UTF-8 is
/// replaced (U+FFFD) instead of making the dump throw (a recorder or monitor that printed a
/// hostile string would otherwise die on it).
inline std::string json_line(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// Reads a topic of idl/ without deserializing it. Keep-all observer QoS like DynamicReader; the
/// callback runs on the DDS listener thread and must be cheap (queue the sample, nothing more).
class RawReader {
 public:
  using Callback = std::function<void(RawSample&&)>;
  RawReader(Participant& participant, const TopicSpec& spec, Callback callback);
  ~RawReader();
  RawReader(const RawReader&) = delete;
  RawReader& operator=(const RawReader&) = delete;
  std::uint64_t received() const;
  std::size_t matched() const;
  /// Samples this reader never got, per writer (swarm/dds/drop_counter.hpp), as they stand now.
  DropCounter drops() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// CDR -> the JSON DynamicReader gives (members by name, enums by their IDL name, sequences as
/// arrays), decoded straight from the bytes with a plan built once from the type's TypeObject.
/// Not thread-safe: one per thread and topic.
class CdrDecoder {
 public:
  explicit CdrDecoder(const TopicSpec& spec);
  ~CdrDecoder();
  CdrDecoder(CdrDecoder&&) noexcept;
  CdrDecoder& operator=(CdrDecoder&&) noexcept;
  /// Throws DdsError naming the topic on bytes that do not decode (truncated, foreign, too long).
  nlohmann::json to_json(const std::vector<std::uint8_t>& cdr);
  const TopicSpec& spec() const;

  struct Plan;  // the type's layout, one node per member (defined in cdr_decoder.cpp)

 private:
  const TopicSpec* spec_;
  std::unique_ptr<Plan> plan_;
};

}  // namespace swarm::dds
