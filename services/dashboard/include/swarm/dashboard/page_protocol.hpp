#pragma once
// The dashboard page's WebSocket protocol (JSON text frames).
// Server -> page: {"t":"world"} (arena, obstacles, field grid), {"t":"snapshot"} (the run so
// far), then {"t":"frame"} at the frame rate (15 Hz) (what changed, every age), {"t":"drops"} after
// the page's queue overflowed (a snapshot precedes it). Page -> server: {"t":"hello"} or
// {"t":"ping"} (answered with {"t":"pong"}); anything else is bad input and closes the connection.
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "swarm/dashboard/client_protocol.hpp"

namespace swarm::dashboard {

/// A message for the page as JSON text. Strings from the bus may hold any bytes: invalid UTF-8 is
/// replaced (U+FFFD) instead of making the dump throw.
std::string page_json(const nlohmann::json& message);

class PageProtocol : public ClientProtocol {
 public:
  /// `greeting` gives the current world and snapshot messages (called on the server's thread).
  explicit PageProtocol(std::function<std::vector<Outgoing>()> greeting)
      : greeting_(std::move(greeting)) {}
  std::string name() const override { return "dashboard"; }
  std::vector<Outgoing> opening() override { return greeting_(); }
  bool resync_on_overflow() const override { return true; }
  std::vector<Outgoing> on_text(std::string_view text) override;
  void on_binary(const std::uint8_t* data, std::size_t size) override;
  std::vector<Outgoing> on_samples(const BusBatch&) override { return {}; }
  bool wants_samples() const override { return false; }

 private:
  std::function<std::vector<Outgoing>()> greeting_;
};

}  // namespace swarm::dashboard
