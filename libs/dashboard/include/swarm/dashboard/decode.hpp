#pragma once
// Serialized samples (CDR with the encapsulation header, as RawReader hands them out) to the
// generated message types, on the dashboard's own thread and only for the samples it keeps.
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "swarm/dds/endpoints.hpp"

namespace swarm::dashboard {

/// nullopt when the bytes are not a `Msg` (truncated or foreign): counted by the caller.
template <typename Msg>
std::optional<Msg> decode_cdr(const std::vector<std::uint8_t>& cdr) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(cdr.size()));
  if (!cdr.empty()) std::memcpy(payload.data, cdr.data(), cdr.size());
  payload.length = static_cast<std::uint32_t>(cdr.size());
  Msg msg;
  typename swarm::dds::PubSubTypeOf<Msg>::type type;
  try {
    if (!type.deserialize(&payload, &msg)) return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
  return msg;
}

}  // namespace swarm::dashboard
