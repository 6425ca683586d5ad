#include "swarm/foxglove/session.hpp"

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>
#include <utility>

namespace swarm::foxglove {
namespace {

// Ordered: "op" comes first in every message, as in the spec's examples (easier to read in logs).
using json = nlohmann::ordered_json;

enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

constexpr std::uint8_t kOpMessageData = 0x01;        // server -> client
constexpr std::uint8_t kOpClientMessageData = 0x01;  // client -> server
constexpr std::uint8_t kOpServiceCallRequest = 0x02;

// Client strings are echoed in replies: never let a byte sequence make dump() throw.
std::string text_of(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string status(StatusLevel level, const std::string& message) {
  return text_of(json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}});
}

const json& member(const json& message, const char* name, const std::string& op) {
  const auto it = message.find(name);
  if (it == message.end()) throw ProtocolError(op + ": missing field '" + name + "'");
  return *it;
}

const json& array_member(const json& message, const char* name, const std::string& op) {
  const json& value = member(message, name, op);
  if (!value.is_array()) {
    throw ProtocolError(op + ": field '" + name + "' is not an array (got " + text_of(value) + ")");
  }
  return value;
}

std::uint32_t u32(const json& value, const std::string& where) {
  if (!value.is_number_unsigned() ||
      value.get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max()) {
    throw ProtocolError(where + ": not an unsigned 32-bit integer (got " + text_of(value) + ")");
  }
  return static_cast<std::uint32_t>(value.get<std::uint64_t>());
}

// The capability a client operation needs; these ops are valid protocol messages, but this server
// declares none of these capabilities.
const char* capability_needed(const std::string& op) {
  static const std::pair<const char*, const char*> kOps[] = {
      {"advertise", "clientPublish"},
      {"unadvertise", "clientPublish"},
      {"getParameters", "parameters"},
      {"setParameters", "parameters"},
      {"subscribeParameterUpdates", "parametersSubscribe"},
      {"unsubscribeParameterUpdates", "parametersSubscribe"},
      {"subscribeConnectionGraph", "connectionGraph"},
      {"unsubscribeConnectionGraph", "connectionGraph"},
      {"fetchAsset", "assets"},
  };
  for (const auto& [name, capability] : kOps) {
    if (op == name) return capability;
  }
  return nullptr;
}

void put_le(std::vector<std::uint8_t>& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

json channel_json(const Channel& c) {
  return json{{"id", c.id},
              {"topic", c.topic},
              {"encoding", c.encoding},
              {"schemaName", c.schema_name},
              {"schema", c.schema},
              {"schemaEncoding", c.schema_encoding}};
}

struct Subscribe {
  std::uint32_t id;
  std::uint32_t channel_id;
};

// Every field is checked before any subscription changes, so a malformed message changes nothing.
std::vector<Subscribe> parse_subscribe(const json& message) {
  std::vector<Subscribe> out;
  const json& list = array_member(message, "subscriptions", "subscribe");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = "subscribe: subscriptions[" + std::to_string(i) + "]";
    if (!list[i].is_object()) throw ProtocolError(where + ": not an object");
    out.push_back({u32(member(list[i], "id", where), where + ".id"),
                   u32(member(list[i], "channelId", where), where + ".channelId")});
  }
  return out;
}

std::vector<std::uint32_t> parse_unsubscribe(const json& message) {
  std::vector<std::uint32_t> out;
  const json& list = array_member(message, "subscriptionIds", "unsubscribe");
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.push_back(u32(list[i], "unsubscribe: subscriptionIds[" + std::to_string(i) + "]"));
  }
  return out;
}

}  // namespace

Session::Session(std::string server_name, std::vector<Channel> channels)
    : server_name_(std::move(server_name)), channels_(std::move(channels)) {
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    if (!channel_index_.emplace(channels_[i].id, i).second) {
      throw std::invalid_argument("foxglove: channel id " + std::to_string(channels_[i].id) +
                                  " is used twice (topic " + channels_[i].topic + ")");
    }
  }
}

std::vector<std::string> Session::opening_messages() const {
  // No capabilities, hence (by the spec) no supportedEncodings: clients only subscribe.
  json info{{"op", "serverInfo"}, {"name", server_name_}, {"capabilities", json::array()}};
  json list = json::array();
  for (const auto& c : channels_) list.push_back(channel_json(c));
  return {text_of(info), text_of(json{{"op", "advertise"}, {"channels", list}})};
}

std::vector<std::string> Session::on_client_text(std::string_view text) {
  json message;
  try {
    message = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw ProtocolError(std::string("not JSON: ") + e.what());
  }
  if (!message.is_object()) throw ProtocolError("not a JSON object (got " + text_of(message) + ")");
  const auto op_it = message.find("op");
  if (op_it == message.end() || !op_it->is_string()) {
    throw ProtocolError("no string field 'op' in " + text_of(message));
  }
  const std::string op = op_it->get<std::string>();
  std::vector<std::string> replies;
  if (op == "subscribe") {
    for (const auto& s : parse_subscribe(message)) {
      const std::string sub = "subscription " + std::to_string(s.id);
      if (!channel_index_.count(s.channel_id)) {
        replies.push_back(
            status(StatusLevel::kError,
                   sub + ": unknown channel " + std::to_string(s.channel_id) + "; ignored"));
      } else if (subscriptions_.count(s.id)) {
        replies.push_back(status(StatusLevel::kError, sub + ": id already in use; ignored"));
      } else if (std::any_of(subscriptions_.begin(), subscriptions_.end(),
                             [&](const auto& kv) { return kv.second == s.channel_id; })) {
        // The spec allows one subscription per channel and client.
        replies.push_back(status(
            StatusLevel::kError,
            sub + ": channel " + std::to_string(s.channel_id) + " is already subscribed; ignored"));
      } else {
        subscriptions_.emplace(s.id, s.channel_id);
      }
    }
  } else if (op == "unsubscribe") {
    for (const auto id : parse_unsubscribe(message)) {
      if (subscriptions_.erase(id) == 0) {
        replies.push_back(status(StatusLevel::kWarning, "unsubscribe: no subscription " +
                                                            std::to_string(id) + "; ignored"));
      }
    }
  } else if (const char* capability = capability_needed(op)) {
    replies.push_back(status(StatusLevel::kError, "'" + op + "' is not supported: this server " +
                                                      "does not declare the capability '" +
                                                      capability + "'"));
  } else {
    replies.push_back(status(StatusLevel::kError, "unknown op '" + op + "'; ignored"));
  }
  return replies;
}

void Session::on_client_binary(const std::uint8_t* data, std::size_t size) {
  if (size == 0) throw ProtocolError("empty binary frame");
  switch (data[0]) {
    case kOpClientMessageData:
      throw ProtocolError("client message data: this server does not declare 'clientPublish'");
    case kOpServiceCallRequest:
      throw ProtocolError("service call request: this server does not declare 'services'");
    default:
      throw ProtocolError("unknown binary opcode " + std::to_string(data[0]));
  }
}

std::vector<std::vector<std::uint8_t>> Session::message_frames(
    std::uint32_t channel_id, std::uint64_t log_time_ns,
    const std::vector<std::uint8_t>& cdr) const {
  std::vector<std::vector<std::uint8_t>> frames;
  for (const auto& [subscription, channel] : subscriptions_) {
    if (channel != channel_id) continue;
    std::vector<std::uint8_t> frame;
    frame.reserve(1 + 4 + 8 + cdr.size());
    frame.push_back(kOpMessageData);
    put_le(frame, subscription, 4);
    put_le(frame, log_time_ns, 8);
    frame.insert(frame.end(), cdr.begin(), cdr.end());
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace swarm::foxglove
