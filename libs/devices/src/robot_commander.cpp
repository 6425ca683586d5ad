#include "swarm/devices/robot_commander.hpp"

#include <cmath>
#include <cstdio>
#include <set>

#include "swarm/core/config.hpp"
#include "swarm/core/error.hpp"

namespace swarm::devices {
namespace robot = codecs::robot;

namespace {

int priority(robot::MessageType t) {
  switch (t) {
    case robot::MessageType::kStop:
      return 2;
    case robot::MessageType::kSetWheels:
    case robot::MessageType::kGoTo:
      return 1;
    default:
      return 0;
  }
}

std::int16_t to_i16(double v, double limit) {
  const double c = std::fmax(-limit, std::fmin(limit, std::round(v)));
  return static_cast<std::int16_t>(c);
}

std::string hex64(std::uint64_t v) {
  static const char* digits = "0123456789ABCDEF";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) s[static_cast<std::size_t>(i)] = digits[v & 0xF];
  return s;
}

}  // namespace

const char* send_result_name(SendResult r) {
  switch (r) {
    case SendResult::kQueued:
      return "queued";
    case SendResult::kUnknownRobot:
      return "unknown robot";
    case SendResult::kRobotFaulty:
      return "robot faulty";
    case SendResult::kInvalidCommand:
      return "invalid command";
  }
  return "unknown";
}

RobotLinkConfig parse_robot_link_config(const ConfigNode& node) {
  node.reject_unknown_keys({"robots", "max_attempts", "status_timeout_s", "deadman_ms"});
  RobotLinkConfig c;
  c.max_attempts = static_cast<int>(node.integer("max_attempts", c.max_attempts, 1, 20));
  c.status_timeout_s = node.number("status_timeout_s", c.status_timeout_s, 0.01, 10.0);
  c.deadman_ms = static_cast<std::uint16_t>(
      node.integer("deadman_ms", c.deadman_ms, robot::kMinDeadmanMs, robot::kMaxDeadmanMs));
  for (const ConfigNode& r : node.elements("robots")) {
    r.reject_unknown_keys({"id", "address"});
    RobotAddress a;
    a.robot_id = static_cast<int>(r.integer("id", std::nullopt, 0, 1000000));
    const std::string text = r.string("address", std::nullopt);
    std::size_t used = 0;
    try {
      a.address64 = std::stoull(text, &used, 16);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || text.size() > 16) {
      r.fail("address",
             "must be a 64-bit XBee address in hex, e.g. 0013A20040AD1001 (got " + text + ")");
    }
    c.robots.push_back(a);
  }
  return c;
}

RobotCommander::RobotCommander(RobotLinkConfig config, FramePort& out, LogFn log)
    : config_(std::move(config)), out_(out), log_(std::move(log)) {
  if (config_.max_attempts < 1) {
    throw_input_error("robot link", "max_attempts", "must be >= 1",
                      std::to_string(config_.max_attempts));
  }
  if (!(config_.status_timeout_s > 0)) {
    throw_input_error("robot link", "status_timeout_s", "must be > 0",
                      std::to_string(config_.status_timeout_s));
  }
  for (const auto& a : config_.robots) {
    if (robots_.count(a.robot_id)) {
      throw_input_error("robot link", "robots", "duplicate robot id", std::to_string(a.robot_id));
    }
    if (by_address_.count(a.address64)) {
      throw_input_error("robot link", "robots", "duplicate address", hex64(a.address64));
    }
    Robot r;
    r.address = a;
    robots_[a.robot_id] = r;
    by_address_[a.address64] = a.robot_id;
  }
}

RobotCommander::Robot* RobotCommander::find(int id) {
  const auto it = robots_.find(id);
  return it == robots_.end() ? nullptr : &it->second;
}
const RobotCommander::Robot* RobotCommander::find(int id) const {
  const auto it = robots_.find(id);
  return it == robots_.end() ? nullptr : &it->second;
}

std::vector<int> RobotCommander::robot_ids() const {
  std::vector<int> ids;
  for (const auto& [id, r] : robots_) ids.push_back(id);
  return ids;
}

RobotLinkState RobotCommander::state(int id) const {
  const Robot* r = find(id);
  if (!r) return {};
  RobotLinkState s = r->state;
  s.in_flight = r->in_flight.has_value();
  s.queued = r->waiting.has_value();
  return s;
}

std::uint8_t RobotCommander::allocate_frame_id() {
  // Frame ids 1..255 (0 asks for no status); skip ids still awaiting their 0x8B.
  for (int tries = 0; tries < 255; ++tries) {
    last_frame_id_ = static_cast<std::uint8_t>(last_frame_id_ == 255 ? 1 : last_frame_id_ + 1);
    if (!frame_owner_.count(last_frame_id_)) return last_frame_id_;
  }
  return last_frame_id_;  // 255 in flight at once cannot happen with one per robot and <255 robots
}

SendResult RobotCommander::send(int robot_id, robot::Message m, long long now_ns) {
  Robot* r = find(robot_id);
  if (!r) return SendResult::kUnknownRobot;
  if (!robot::is_command(m.type)) return SendResult::kInvalidCommand;
  if (r->state.faulty && m.type != robot::MessageType::kStop) return SendResult::kRobotFaulty;
  m.sequence = r->next_sequence;
  std::uint8_t buf[robot::kMaxMessageBytes];
  const std::size_t n = robot::encode_message(m, buf, sizeof(buf));
  if (n == 0) return SendResult::kInvalidCommand;
  ++r->next_sequence;
  Pending p{codecs::Bytes(buf, buf + n), m.type, m.sequence};
  if (!r->in_flight) {
    r->in_flight = std::move(p);
    r->attempts = 0;
    transmit(*r, now_ns);
  } else if (!r->waiting || priority(p.type) >= priority(r->waiting->type)) {
    r->waiting = std::move(p);
  }
  return SendResult::kQueued;
}

SendResult RobotCommander::set_wheels(int id, double left, double right, long long now_ns) {
  robot::Message m = robot::make_message(robot::MessageType::kSetWheels, 0);
  m.wheels.left_mm_s = to_i16(left, robot::kMaxWheelSpeedMmS);
  m.wheels.right_mm_s = to_i16(right, robot::kMaxWheelSpeedMmS);
  return send(id, m, now_ns);
}

SendResult RobotCommander::go_to(int id, double tx, double ty, double px, double py, double heading,
                                 double max_speed, double tolerance, long long now_ns) {
  for (double v : {tx, ty, px, py}) {
    if (!std::isfinite(v) || std::fabs(v) > 32767.0) return SendResult::kInvalidCommand;
  }
  if (!std::isfinite(heading) || !(max_speed >= 1.0) || !(tolerance >= 1.0)) {
    return SendResult::kInvalidCommand;
  }
  robot::Message m = robot::make_message(robot::MessageType::kGoTo, 0);
  m.go_to.target_x_mm = to_i16(tx, 32767);
  m.go_to.target_y_mm = to_i16(ty, 32767);
  m.go_to.pose_x_mm = to_i16(px, 32767);
  m.go_to.pose_y_mm = to_i16(py, 32767);
  m.go_to.pose_heading_mrad =
      to_i16(std::remainder(heading, 2 * M_PI) * 1000.0, robot::kMaxHeadingMrad);
  m.go_to.max_speed_mm_s =
      static_cast<std::uint16_t>(std::fmin(max_speed, robot::kMaxWheelSpeedMmS));
  m.go_to.tolerance_mm = static_cast<std::uint16_t>(std::fmin(tolerance, 65535.0));
  return send(id, m, now_ns);
}

SendResult RobotCommander::stop(int id, long long now_ns) {
  return send(id, robot::make_message(robot::MessageType::kStop, 0), now_ns);
}

SendResult RobotCommander::heartbeat(int id, long long now_ns) {
  robot::Message m = robot::make_message(robot::MessageType::kHeartbeat, 0);
  m.heartbeat.deadman_ms = config_.deadman_ms;
  return send(id, m, now_ns);
}

void RobotCommander::stop_all(long long now_ns) {
  for (auto& [id, r] : robots_) stop(id, now_ns);
}

void RobotCommander::transmit(Robot& r, long long now_ns) {
  if (r.frame_id != 0) frame_owner_.erase(r.frame_id);
  r.frame_id = allocate_frame_id();
  frame_owner_[r.frame_id] = r.address.robot_id;
  codecs::TransmitRequest t;
  t.frame_id = r.frame_id;
  t.destination64 = r.address.address64;
  t.destination16 = codecs::xbee::kUnknownAddress16;
  t.data = r.in_flight->payload;
  out_.send_frame_data(codecs::encode_frame_data(t));
  ++r.attempts;
  ++r.state.sent;
  if (r.attempts > 1) ++r.state.retries;
  r.sent_ns = now_ns;
}

void RobotCommander::next(Robot& r, long long now_ns) {
  if (r.frame_id != 0) frame_owner_.erase(r.frame_id);
  r.frame_id = 0;
  r.in_flight.reset();
  if (r.waiting) {
    r.in_flight = std::move(r.waiting);
    r.waiting.reset();
    r.attempts = 0;
    transmit(r, now_ns);
  }
}

void RobotCommander::attempt_failed(Robot& r, const std::string& why, long long now_ns) {
  if (r.attempts < config_.max_attempts) {
    transmit(r, now_ns);
    return;
  }
  const std::string reason =
      "no delivery after " + std::to_string(r.attempts) + " attempts (" + why + ")";
  ++r.state.gave_up;
  const bool was_stop = r.in_flight && r.in_flight->type == robot::MessageType::kStop;
  const bool first_fault = !r.state.faulty;
  r.state.faulty = true;
  if (r.frame_id != 0) frame_owner_.erase(r.frame_id);
  r.frame_id = 0;
  r.in_flight.reset();
  // Keep a waiting stop: it is still worth trying; drop anything else.
  if (r.waiting && r.waiting->type == robot::MessageType::kStop && !was_stop) {
    r.in_flight = std::move(r.waiting);
    r.attempts = 0;
    transmit(r, now_ns);
  }
  r.waiting.reset();
  if (first_fault) {
    log_to(log_, LogLevel::kError,
           "robot " + std::to_string(r.address.robot_id) + " faulty: " + reason);
    if (on_fault_) on_fault_(r.address.robot_id, reason);
  }
}

void RobotCommander::on_frame(const codecs::Bytes& frame_data, long long now_ns) {
  const auto decoded = codecs::decode_frame_data(frame_data);
  if (!decoded.ok()) return;
  if (const auto* st = std::get_if<codecs::TransmitStatus>(&decoded.value)) {
    const auto owner = frame_owner_.find(st->frame_id);
    if (owner == frame_owner_.end()) {
      ++unmatched_;
      return;
    }
    Robot& r = robots_.at(owner->second);
    if (st->delivery_status == codecs::kDeliverySuccess) {
      ++r.state.delivered;
      const Pending done = *r.in_flight;
      next(r, now_ns);
      if (on_delivered_) on_delivered_(r.address.robot_id, done.type, done.sequence);
    } else {
      char code[8];
      std::snprintf(code, sizeof(code), "0x%02X", st->delivery_status);
      attempt_failed(r, std::string("delivery status ") + code, now_ns);
    }
    return;
  }
  if (const auto* rx = std::get_if<codecs::ReceivePacket>(&decoded.value)) {
    const auto it = by_address_.find(rx->source64);
    if (it == by_address_.end()) {
      ++unknown_senders_;
      return;
    }
    robot::Message m;
    if (robot::decode_message(rx->data.data(), rx->data.size(), &m) != robot::DecodeStatus::kOk ||
        m.type != robot::MessageType::kStatus) {
      return;
    }
    Robot& r = robots_.at(it->second);
    r.state.last_status = m.status;
    r.state.last_status_ns = now_ns;
    if (on_status_) on_status_(r.address.robot_id, m.status, now_ns);
  }
}

void RobotCommander::poll(long long now_ns) {
  const long long timeout = static_cast<long long>(config_.status_timeout_s * 1e9);
  for (auto& [id, r] : robots_) {
    if (r.in_flight && now_ns - r.sent_ns > timeout)
      attempt_failed(r, "no transmit status", now_ns);
  }
}

void RobotCommander::clear_fault(int id) {
  if (Robot* r = find(id)) r->state.faulty = false;
}

}  // namespace swarm::devices
