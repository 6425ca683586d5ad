#include "swarm/devices/log.hpp"

#include <chrono>

namespace swarm::devices {

long long system_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace swarm::devices
