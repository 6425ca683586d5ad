#pragma once
// The dashboard page's WebSocket protocol (JSON text frames).
// Server -> page: {"t":"world"} (arena, obstacles, field grid), {"t":"snapshot"} (the run so
// far), then {"t":"frame"} at the frame rate (15 Hz) (what changed, every age), {"t":"drops"} after
// the page's queue overflowed (a snapshot precedes it). Page -> server: {"t":"hello"},
// {"t":"ping"} (answered with {"t":"pong"}), or {"t":"replay","command":C,"value":V} (C one of
// pause, resume, toggle, rate, seek, step, time_base; V a finite number) for the replay being
// watched, answered with {"t":"replay_sent"}; anything else is bad input and closes the connection.
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <utility>

#include "swarm/dashboard/client_protocol.hpp"
#include "swarm/msg/types.hpp"

namespace swarm::dashboard {

/// A message for the page as JSON text. Strings from the bus may hold any bytes: invalid UTF-8 is
/// replaced (U+FFFD) instead of making the dump throw.
std::string page_json(const nlohmann::json& message);

/// A page's replay command as the bus carries it: (command kind, value).
using ReplayRequest = std::pair<swarm::msg::ReplayCommandKind, double>;

/// The page's {"t":"replay"} message as a command; throws ClientError naming what is wrong.
ReplayRequest parse_replay_request(const nlohmann::json& message);

class PageProtocol : public ClientProtocol {
 public:
  /// `greeting` gives the current world and snapshot messages (called on the server's thread);
  /// `replay` sends a page's replay command on to the bus.
  explicit PageProtocol(std::function<std::vector<Outgoing>()> greeting,
                        std::function<void(const ReplayRequest&)> replay = {})
      : greeting_(std::move(greeting)), replay_(std::move(replay)) {}
  std::string name() const override { return "dashboard"; }
  std::vector<Outgoing> opening() override { return greeting_(); }
  bool resync_on_overflow() const override { return true; }
  std::vector<Outgoing> on_text(std::string_view text) override;
  void on_binary(const std::uint8_t* data, std::size_t size) override;
  std::vector<Outgoing> on_samples(const BusBatch&) override { return {}; }
  bool wants_samples() const override { return false; }

 private:
  std::function<std::vector<Outgoing>()> greeting_;
  std::function<void(const ReplayRequest&)> replay_;
};

}  // namespace swarm::dashboard
