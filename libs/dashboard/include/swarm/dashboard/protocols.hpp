#pragma once
// The WebSocket protocols the dashboard's server speaks: the page's and Foxglove's.
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "swarm/dashboard/client_protocol.hpp"
#include "swarm/dashboard/page_protocol.hpp"
#include "swarm/dashboard/server.hpp"

namespace swarm::dashboard {

/// Makes the protocol factory of the server: the page's protocol and Foxglove's.
ProtocolFactory make_protocol_factory(std::function<std::vector<Outgoing>()> greeting,
                                      std::function<nlohmann::json()> extra_stats,
                                      std::function<void(const ReplayRequest&)> replay = {});

}  // namespace swarm::dashboard
