#include "swarm/foxglove/session.hpp"

namespace swarm::foxglove {
namespace {

std::string_view trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

}  // namespace

std::string choose_subprotocol(std::string_view offered_header) {
  // RFC 6455: the header lists the client's subprotocols in order of preference; the server
  // answers with one of them, verbatim. Tokens are case-sensitive.
  while (!offered_header.empty()) {
    const auto comma = offered_header.find(',');
    const auto token = trimmed(offered_header.substr(0, comma));
    if (token == kSubprotocolV1 || token == kSubprotocolSdkV1) return std::string(token);
    if (comma == std::string_view::npos) break;
    offered_header.remove_prefix(comma + 1);
  }
  return {};
}

}  // namespace swarm::foxglove
