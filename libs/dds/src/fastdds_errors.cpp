#include "swarm/dds/fastdds_errors.hpp"

#include <algorithm>
#include <deque>
#include <fastdds/dds/log/Log.hpp>
#include <memory>
#include <mutex>

namespace swarm::dds {
namespace {

constexpr std::size_t kKept = 32;

struct Captured {
  std::mutex mutex;
  std::size_t count = 0;           // errors seen in all
  std::deque<std::string> recent;  // the last kKept of them
  bool registered = false;
};

Captured& captured() {
  static Captured c;
  return c;
}

class ErrorCapture : public eprosima::fastdds::dds::LogConsumer {
 public:
  void Consume(const eprosima::fastdds::dds::Log::Entry& entry) override {
    if (entry.kind != eprosima::fastdds::dds::Log::Kind::Error) return;
    auto& c = captured();
    std::lock_guard<std::mutex> lock(c.mutex);
    ++c.count;
    c.recent.push_back(std::string("[") + (entry.context.category ? entry.context.category : "") +
                       "] " + entry.message);
    if (c.recent.size() > kKept) c.recent.pop_front();
  }
};

}  // namespace

namespace detail {
void register_error_capture() {
  auto& c = captured();
  std::lock_guard<std::mutex> lock(c.mutex);
  eprosima::fastdds::dds::Log::RegisterConsumer(std::make_unique<ErrorCapture>());
  c.registered = true;
}
}  // namespace detail

void capture_fastdds_errors() {
  {
    std::lock_guard<std::mutex> lock(captured().mutex);
    if (captured().registered) return;
  }
  detail::register_error_capture();
}

std::size_t fastdds_error_mark() {
  // Fast DDS consumes its log on a thread of its own: what was logged before now must be in.
  eprosima::fastdds::dds::Log::Flush();
  std::lock_guard<std::mutex> lock(captured().mutex);
  return captured().count;
}

std::vector<std::string> fastdds_errors_since(std::size_t mark) {
  eprosima::fastdds::dds::Log::Flush();
  std::lock_guard<std::mutex> lock(captured().mutex);
  const auto& c = captured();
  const std::size_t wanted = std::min(c.count - std::min(mark, c.count), c.recent.size());
  return {c.recent.end() - static_cast<std::ptrdiff_t>(wanted), c.recent.end()};
}

}  // namespace swarm::dds
