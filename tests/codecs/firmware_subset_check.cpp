// Compiled (never run) with -std=gnu++11 -fno-exceptions -fno-rtti -nostdinc++: fails to build if
// a header shared with the Shield-Bot firmware starts using the C++ standard library or C++14.
#include "swarm/codecs/robot_protocol.hpp"
#include "swarm/codecs/xbee_core.hpp"
#if __has_include("swarm/devices/robot_behaviour.hpp")
#include "swarm/devices/robot_behaviour.hpp"
#endif

int firmware_subset_check_instantiate() {
  swarm::codecs::xbee::FrameParser<64> parser(swarm::codecs::xbee::ApiMode::kEscaped);
  return parser.feed(0x7E) ? 1 : 0;
}
