#pragma once
// What a WebSocket client speaks, seen from the server: the dashboard page's JSON messages or the
// Foxglove WebSocket protocol. The server owns the sockets and the queues; a protocol only turns
// client messages into replies and the bus's samples into frames, and throws ClientError on bad
// input (the server then closes that connection and counts it).
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::dashboard {

/// One message to a client, shared between the queues of every client that gets it.
struct Outgoing {
  std::shared_ptr<const std::string> data;
  bool binary = false;
};

/// A sample as it came off the bus, for protocols that forward every topic (Foxglove).
struct BusSample {
  std::uint32_t channel_id = 0;   ///< the topic's index in the topic table, from 1
  std::uint64_t log_time_ns = 0;  ///< receive stamp
  std::vector<std::uint8_t> cdr;  ///< serialized, with the encapsulation header
};
using BusBatch = std::vector<std::shared_ptr<const BusSample>>;

/// Bad input from a client: the connection is closed and counted.
struct ClientError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ClientProtocol {
 public:
  virtual ~ClientProtocol() = default;
  /// "dashboard" or the Foxglove subprotocol: for logs and /stats.
  virtual std::string name() const = 0;
  /// The first messages after the handshake, and again after the client's queue overflowed when
  /// resync_on_overflow() (the page's frames carry deltas, so a gap needs a fresh snapshot).
  virtual std::vector<Outgoing> opening() = 0;
  virtual bool resync_on_overflow() const = 0;
  virtual std::vector<Outgoing> on_text(std::string_view text) = 0;
  virtual void on_binary(const std::uint8_t* data, std::size_t size) = 0;
  /// Frames for the bus samples this client subscribed to (none for the page).
  virtual std::vector<Outgoing> on_samples(const BusBatch& batch) = 0;
  /// Whether on_samples() is worth calling (the server skips forwarding when no client wants it).
  virtual bool wants_samples() const = 0;
};

inline Outgoing text_message(std::string text) {
  return {std::make_shared<const std::string>(std::move(text)), false};
}

}  // namespace swarm::dashboard
