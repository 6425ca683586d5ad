#include "swarm/dashboard/page_protocol.hpp"

#include <nlohmann/json.hpp>

namespace swarm::dashboard {

std::string page_json(const nlohmann::json& message) {
  return message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::vector<Outgoing> PageProtocol::on_text(std::string_view text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("t") || !j["t"].is_string()) {
    throw ClientError("not a JSON object with a string \"t\"");
  }
  const auto type = j["t"].get<std::string>();
  if (type == "hello") return {};
  if (type == "ping") return {text_message(R"({"t":"pong"})")};
  throw ClientError("unknown message type \"" + type + "\"");
}

void PageProtocol::on_binary(const std::uint8_t*, std::size_t size) {
  throw ClientError("binary frame of " + std::to_string(size) +
                    " bytes (the page sends JSON only)");
}

}  // namespace swarm::dashboard
