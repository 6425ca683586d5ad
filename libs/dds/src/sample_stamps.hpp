#pragma once
// What DynamicReader and RawReader take from a SampleInfo: the writer's GUID as text (the
// participant's discovery log prints GUIDs so too) and the stamps in ns since the epoch.
// Internal to swarm_dds.
#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/Time_t.h>

#include <chrono>
#include <cstdint>
#include <sstream>
#include <string>

namespace swarm::dds::detail {

inline std::string guid_text(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

inline std::int64_t to_ns(const eprosima::fastrtps::rtps::Time_t& time) {
  return static_cast<std::int64_t>(time.seconds()) * 1000000000LL + time.nanosec();
}

inline std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace swarm::dds::detail
