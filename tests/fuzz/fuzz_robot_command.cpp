// Fuzzes the robot command decoder shared with the firmware: no crash; a decoded message is within
// its documented ranges and re-encodes to exactly the input (the encoding is canonical). The same
// bytes go to the firmware's RobotBehaviour: a payload that does not decode never makes it drive.
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "swarm/codecs/robot_protocol.hpp"
#if __has_include("swarm/devices/robot_behaviour.hpp")
#include "swarm/devices/robot_behaviour.hpp"
#define SWARM_FUZZ_BEHAVIOUR 1
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarm::codecs::robot;
  Message m;
  const DecodeStatus st = decode_message(data, size, &m);
#ifdef SWARM_FUZZ_BEHAVIOUR
  swarm::devices::RobotBehaviour bot(swarm::devices::shieldbot_behaviour_config());
  bot.on_payload(data, size, 1000);
  bot.tick(1010);
  const auto& w = bot.wheels();
  if (st != DecodeStatus::kOk && (w.left_mm_s != 0.0f || w.right_mm_s != 0.0f)) std::abort();
  if (w.left_mm_s > 150.0f || w.left_mm_s < -150.0f || w.right_mm_s > 150.0f ||
      w.right_mm_s < -150.0f) {
    std::abort();
  }
  bot.tick(1000 + 10001);  // beyond any deadman timeout a heartbeat can set
  if (bot.wheels().left_mm_s != 0.0f || bot.wheels().right_mm_s != 0.0f) std::abort();
#endif
  if (st != DecodeStatus::kOk) {
    if (m.type != MessageType::kStop) std::abort();
    return 0;
  }
  if (!message_valid(m)) std::abort();
  std::uint8_t buf[kMaxMessageBytes];
  const std::size_t n = encode_message(m, buf, sizeof(buf));
  if (n != size || std::memcmp(buf, data, n) != 0) std::abort();
  return 0;
}
