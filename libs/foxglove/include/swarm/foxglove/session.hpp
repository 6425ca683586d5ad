#pragma once
// The Foxglove WebSocket protocol v1 (github.com/foxglove/ws-protocol, docs/spec.md), server side,
// as pure functions of the frames: the caller owns the socket and hands text and binary frames in
// and out. Foxglove and Lichtblick, pointed at ws://host:port, see every topic as a channel with
// CDR payloads and an omgidl schema, and decode and plot it without a plug-in.
//
// This server only streams: it declares no capability (no client publishing, parameters,
// services, time, connection graph or assets); a client that asks for one gets a status message.
#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::foxglove {

/// The subprotocols this server speaks; the same protocol under its old and new names.
inline constexpr std::string_view kSubprotocolV1 = "foxglove.websocket.v1";
inline constexpr std::string_view kSubprotocolSdkV1 = "foxglove.sdk.v1";

struct Channel {
  std::uint32_t id;
  std::string topic;
  std::string encoding;  ///< message encoding of the payloads: "cdr"
  std::string schema_name;
  std::string schema;           ///< IDL text
  std::string schema_encoding;  ///< "omgidl"
};

/// Chooses the subprotocol to answer from the client's Sec-WebSocket-Protocol header value (a
/// comma-separated list): the first offered of "foxglove.websocket.v1" and "foxglove.sdk.v1";
/// empty when neither is offered (the server then refuses the upgrade).
std::string choose_subprotocol(std::string_view offered_header);

/// A frame the client must not send or a text that is not a well-formed protocol message; the
/// server closes that client's connection and counts it.
struct ProtocolError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One per connected Foxglove client; pure, no I/O, not thread-safe.
class Session {
 public:
  /// Throws std::invalid_argument when two channels share an id.
  Session(std::string server_name, std::vector<Channel> channels);

  /// serverInfo then advertise: the JSON text frames to send first, in this order.
  std::vector<std::string> opening_messages() const;

  /// Handles a client text frame: subscribe and unsubscribe; every other client operation of the
  /// protocol is answered with an error status, since this server declares no capability.
  /// Returns the text frames to send back (status messages). Throws ProtocolError on malformed
  /// JSON or fields.
  std::vector<std::string> on_client_text(std::string_view text);

  /// Client binary frames (message data, service calls) need capabilities this server does not
  /// declare: always throws ProtocolError.
  void on_client_binary(const std::uint8_t* data, std::size_t size);

  /// Binary messageData frames (opcode 0x01, subscription id u32 LE, log time u64 LE ns, payload)
  /// for every subscription of this channel; empty when not subscribed (or no such channel).
  std::vector<std::vector<std::uint8_t>> message_frames(std::uint32_t channel_id,
                                                        std::uint64_t log_time_ns,
                                                        const std::vector<std::uint8_t>& cdr) const;

  /// The channel of each active subscription, by subscription id.
  const std::map<std::uint32_t, std::uint32_t>& subscriptions() const { return subscriptions_; }

 private:
  std::string server_name_;
  std::vector<Channel> channels_;
  std::map<std::uint32_t, std::size_t> channel_index_;    // channel id -> index in channels_
  std::map<std::uint32_t, std::uint32_t> subscriptions_;  // subscription id -> channel id
};

/// Channels for every topic of swarm::dds::all_topics(), ids 1.. in the table's order: topic = the
/// DDS topic name, encoding "cdr", schema encoding "omgidl", schema name and text from
/// swarm::dds::idl_schema().
std::vector<Channel> system_channels();

}  // namespace swarm::foxglove
