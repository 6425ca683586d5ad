// Fuzzes the robot command decoder shared with the firmware: no crash; a decoded message is within
// its documented ranges and re-encodes to exactly the input (the encoding is canonical).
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
