#pragma once
// "a, b, c": the names an error message lists. Internal to swarm_launch.
#include <string>
#include <vector>

namespace swarm::launch::detail {

inline std::string comma_list(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

}  // namespace swarm::launch::detail
