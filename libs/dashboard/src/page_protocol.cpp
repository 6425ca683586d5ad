#include "swarm/dashboard/page_protocol.hpp"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

namespace swarm::dashboard {

std::string page_json(const nlohmann::json& message) {
  return message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

ReplayRequest parse_replay_request(const nlohmann::json& j) {
  static const std::map<std::string, swarm::msg::ReplayCommandKind> kinds{
      {"pause", swarm::msg::REPLAY_PAUSE},         {"resume", swarm::msg::REPLAY_RESUME},
      {"toggle", swarm::msg::REPLAY_TOGGLE},       {"rate", swarm::msg::REPLAY_RATE},
      {"seek", swarm::msg::REPLAY_SEEK_ITERATION}, {"step", swarm::msg::REPLAY_STEP_ITERATION},
      {"time_base", swarm::msg::REPLAY_TIME_BASE}};
  if (!j.contains("command") || !j["command"].is_string()) {
    throw ClientError("replay: no string \"command\"");
  }
  const auto it = kinds.find(j["command"].get<std::string>());
  if (it == kinds.end()) {
    throw ClientError("replay: unknown command \"" + j["command"].get<std::string>().substr(0, 32) +
                      "\"");
  }
  double value = 0;
  if (j.contains("value")) {
    if (!j["value"].is_number() || !std::isfinite(j["value"].get<double>())) {
      throw ClientError("replay: \"value\" must be a finite number");
    }
    value = j["value"].get<double>();
  }
  return {it->second, value};
}

std::vector<Outgoing> PageProtocol::on_text(std::string_view text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("t") || !j["t"].is_string()) {
    throw ClientError("not a JSON object with a string \"t\"");
  }
  const auto type = j["t"].get<std::string>();
  if (type == "hello") return {};
  if (type == "ping") return {text_message(R"({"t":"pong"})")};
  if (type == "replay") {
    const auto request = parse_replay_request(j);
    if (!replay_) throw ClientError("replay: this server steers no replay");
    replay_(request);
    return {text_message(R"({"t":"replay_sent"})")};
  }
  throw ClientError("unknown message type \"" + type + "\"");
}

void PageProtocol::on_binary(const std::uint8_t*, std::size_t size) {
  throw ClientError("binary frame of " + std::to_string(size) +
                    " bytes (the page sends JSON only)");
}

}  // namespace swarm::dashboard
