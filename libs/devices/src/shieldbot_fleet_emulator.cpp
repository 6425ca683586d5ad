#include "swarm/devices/shieldbot_fleet_emulator.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::devices {
namespace {

RobotEmulatorOptions radio_options(codecs::ApiMode mode,
                                   const std::vector<EmulatedShieldBot>& robots) {
  RobotEmulatorOptions o;
  o.mode = mode;
  for (const auto& r : robots) o.robot_addresses.push_back(r.address64);
  return o;
}

}  // namespace

ShieldBotFleetEmulator::ShieldBotFleetEmulator(boost::asio::io_context& io, codecs::ApiMode mode,
                                               std::vector<EmulatedShieldBot> robots, LogFn log)
    : radio_(
          io, radio_options(mode, robots),
          [this](std::uint64_t robot64, const codecs::robot::Message& m) {
            on_command(robot64, m);
          },
          std::move(log)),
      timer_(io) {
  for (const auto& r : robots)
    bots_.emplace(r.address64, Bot{r, SimulatedShieldBot(r.start), 0, 0.0, 0, std::nullopt});
  schedule();
}

ShieldBotFleetEmulator::~ShieldBotFleetEmulator() { stop(); }

void ShieldBotFleetEmulator::stop() {
  if (stopped_) return;
  stopped_ = true;
  timer_.cancel();
  radio_.stop();
}

std::uint32_t ShieldBotFleetEmulator::now_ms() const {
  return static_cast<std::uint32_t>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                        std::chrono::steady_clock::now() - epoch_)
                                        .count());
}

void ShieldBotFleetEmulator::on_command(std::uint64_t robot64, const codecs::robot::Message& m) {
  bool reply = false;
  codecs::robot::Message status;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = bots_.find(robot64);
    if (it == bots_.end()) return;
    Bot& bot = it->second;
    ++bot.commands;
    bot.last_command = m.type;
    if (m.type == codecs::robot::MessageType::kStop) ++bot.stops;
    if (m.type == codecs::robot::MessageType::kSetWheels) {
      bot.max_wheel = std::max({bot.max_wheel, std::fabs(static_cast<double>(m.wheels.left_mm_s)),
                                std::fabs(static_cast<double>(m.wheels.right_mm_s))});
    }
    reply = bot.model.on_message(m, now_ms());
    if (reply) status = bot.model.behaviour().status_message();
  }
  if (reply) radio_.send_from_robot(robot64, status);
}

void ShieldBotFleetEmulator::schedule() {
  timer_.expires_after(std::chrono::milliseconds(10));
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec || stopped_) return;
    std::vector<std::pair<std::uint64_t, codecs::robot::Message>> unsolicited;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto now = now_ms();
      for (auto& [address, bot] : bots_) {
        const auto before = bot.model.behaviour().mode();
        bot.model.advance(now);
        // The deadman tripped: the firmware sends an unsolicited status.
        if (before != codecs::robot::RobotMode::kDeadmanStopped &&
            bot.model.behaviour().mode() == codecs::robot::RobotMode::kDeadmanStopped) {
          unsolicited.emplace_back(address, bot.model.behaviour().status_message());
        }
      }
    }
    for (const auto& [address, m] : unsolicited) radio_.send_from_robot(address, m);
    schedule();
  });
}

void ShieldBotFleetEmulator::fail_next(int robot_id, int n) {
  for (const auto& [address, bot] : bots_) {
    if (bot.spec.robot_id == robot_id) radio_.fail_next(address, n);
  }
}

std::vector<FleetSnapshot> ShieldBotFleetEmulator::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<FleetSnapshot> out;
  for (const auto& [address, bot] : bots_) {
    FleetSnapshot s;
    s.robot_id = bot.spec.robot_id;
    s.pose = bot.model.pose();
    s.mode = bot.model.behaviour().mode();
    s.left_mm_s = bot.model.behaviour().wheels().left_mm_s;
    s.right_mm_s = bot.model.behaviour().wheels().right_mm_s;
    s.commands = bot.commands;
    s.max_wheel_commanded = bot.max_wheel;
    s.stops = bot.stops;
    s.last_command = bot.last_command;
    out.push_back(s);
  }
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return a.robot_id < b.robot_id; });
  return out;
}

}  // namespace swarm::devices
