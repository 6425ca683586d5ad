#pragma once
// swarm-dashboard's HTTP and WebSocket server (Boost.Beast over Asio, one I/O thread).
//   GET /, /dashboard.js, /dashboard.css  the page (embedded at build time, works offline)
//   GET /stats                            the server's counters as JSON
//   WebSocket /ws                         the page's updates (JSON)
//   WebSocket offering a Foxglove subprotocol (any path): a Foxglove session
// With a token (access.hpp) the page, /stats and the WebSockets need it: 401 otherwise. Every
// response carries a strict Content-Security-Policy, nosniff and no-referrer. Anything else is 404.
// A WebSocket upgrade whose Origin is neither this server nor one of
// --allow-origin is refused with 403. Oversized or malformed client frames close that connection
// and are counted. Each client has a bounded queue that drops its oldest messages.
#include <spdlog/spdlog.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "swarm/dashboard/client_protocol.hpp"

namespace swarm::dashboard {

struct ServerOptions {
  std::string bind = "127.0.0.1";
  std::uint16_t port = 8080;                 ///< 0: any free port (see Server::port())
  std::vector<std::string> allowed_origins;  ///< extra Origins allowed to open a WebSocket
  std::size_t queue_messages = 64;           ///< per page client, then the oldest are dropped
  /// Per Foxglove client: one WebSocket message per bus sample, and an as-fast-as-possible
  /// search publishes thousands a second in bursts (clock and ground truth), so a queue the size
  /// of a page client's would drop the state topics' samples behind them.
  std::size_t sample_queue_messages = 65536;
  std::size_t max_client_message_bytes = 4096;
  std::size_t max_clients = 32;
  /// Not empty: the page, /stats and every WebSocket require it (access.hpp); a wrong or missing
  /// one is answered 401.
  std::string token;
};

/// Counters, readable from any thread.
struct ServerStats {
  std::atomic<std::uint64_t> http_requests{0}, not_found{0}, refused_origin{0}, refused_full{0},
      rejected_frames{0}, dropped_messages{0}, clients_total{0}, unauthorized{0};
  std::atomic<std::uint32_t> clients{0}, foxglove_clients{0};
  nlohmann::json to_json() const;
};

/// How the server makes a protocol for a new WebSocket client.
struct ProtocolFactory {
  /// The page's protocol (path /ws).
  std::function<std::unique_ptr<ClientProtocol>()> dashboard;
  /// The subprotocol to answer from a Sec-WebSocket-Protocol header, "" when none applies.
  std::function<std::string(const std::string& offered)> choose_subprotocol;
  /// The protocol for a chosen subprotocol.
  std::function<std::unique_ptr<ClientProtocol>(const std::string& subprotocol)> make;
  /// Extra fields for /stats (the bus's counters).
  std::function<nlohmann::json()> extra_stats;
};

class Server {
 public:
  /// Binds and listens. A bad --bind address or a port that cannot be bound (in use, not this
  /// host's address) is an InputError naming the option and the value.
  Server(ServerOptions options, ProtocolFactory factory, std::shared_ptr<spdlog::logger> log);
  ~Server();  ///< stops the I/O thread, closes every connection
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Starts the I/O thread.
  void start();
  void stop();
  std::uint16_t port() const { return port_; }
  std::string url() const;

  /// Thread-safe: queue a text message for every page client.
  void broadcast(std::shared_ptr<const std::string> text);
  /// Thread-safe: hand bus samples to every client whose protocol wants them.
  void forward(BusBatch batch);
  /// True when some connected client wants bus samples (cheap: an atomic).
  bool forwarding() const { return stats_.foxglove_clients.load() > 0; }
  const ServerStats& stats() const { return stats_; }

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  ServerStats stats_;
  std::uint16_t port_ = 0;
  std::thread thread_;
};

}  // namespace swarm::dashboard
