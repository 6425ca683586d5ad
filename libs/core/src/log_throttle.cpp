#include "swarm/core/log_throttle.hpp"

namespace swarm {

std::optional<std::uint64_t> LogThrottle::admit(std::string_view kind, Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = kinds_.find(kind);
  if (it == kinds_.end()) it = kinds_.emplace(std::string(kind), Kind{}).first;
  auto& k = it->second;
  if (k.last && now - *k.last < interval_) {
    ++k.suppressed;
    return std::nullopt;
  }
  const auto quiet = k.suppressed;
  k.last = now;
  k.suppressed = 0;
  return quiet;
}

std::string LogThrottle::more(std::uint64_t suppressed) {
  if (suppressed == 0) return "";
  return " (and " + std::to_string(suppressed) + " more like it since the last report)";
}

}  // namespace swarm
