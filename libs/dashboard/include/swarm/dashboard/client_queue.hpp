#pragma once
// A client's outgoing messages: bounded, and when full the oldest message is dropped (a slow or
// stalled browser then loses old updates, never slows the server or the other clients). Drops
// are counted and flagged once, so the page can be resynchronised and told.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

#include "swarm/dashboard/client_protocol.hpp"

namespace swarm::dashboard {

class ClientQueue {
 public:
  explicit ClientQueue(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {}

  /// Appends; when full, drops the oldest first. Returns true when something was dropped.
  bool push(Outgoing message) {
    bool dropped = false;
    if (queue_.size() >= capacity_) {
      queue_.pop_front();
      ++dropped_;
      overflowed_ = true;
      dropped = true;
    }
    queue_.push_back(std::move(message));
    return dropped;
  }
  std::optional<Outgoing> pop() {
    if (queue_.empty()) return std::nullopt;
    Outgoing m = std::move(queue_.front());
    queue_.pop_front();
    return m;
  }
  /// True once after one or more drops (then false until the next drop).
  bool take_overflow() {
    const bool was = overflowed_;
    overflowed_ = false;
    return was;
  }
  void clear() { queue_.clear(); }
  std::size_t size() const { return queue_.size(); }
  bool empty() const { return queue_.empty(); }
  std::uint64_t dropped() const { return dropped_; }

 private:
  std::size_t capacity_;
  std::deque<Outgoing> queue_;
  std::uint64_t dropped_ = 0;
  bool overflowed_ = false;
};

}  // namespace swarm::dashboard
