#pragma once
// The one rule for logging a problem that can repeat (bad input, a failed write): the first of
// each kind at once, then at most one line per kind per interval, which says how many like it
// were kept quiet since the last one. Bad input arriving at a thousand samples a second then
// costs one log line a second, and the count is never lost.
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace swarm {

class LogThrottle {
 public:
  using Clock = std::chrono::steady_clock;
  explicit LogThrottle(Clock::duration interval = std::chrono::seconds(1)) : interval_(interval) {}

  /// Whether to log a problem of `kind` at `now`: the number of problems of that kind kept quiet
  /// since the last one logged (0 for the first), or nothing (keep quiet, counted). Thread-safe.
  std::optional<std::uint64_t> admit(std::string_view kind, Clock::time_point now = Clock::now());

  /// "" for 0, else " (and N more like it since the last report)": the tail of a logged line.
  static std::string more(std::uint64_t suppressed);

 private:
  struct Kind {
    std::optional<Clock::time_point> last;
    std::uint64_t suppressed = 0;
  };
  Clock::duration interval_;
  std::mutex mutex_;
  std::map<std::string, Kind, std::less<>> kinds_;
};

}  // namespace swarm
