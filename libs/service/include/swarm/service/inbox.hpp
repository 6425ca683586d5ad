#pragma once
// How a service's inputs cross from DDS threads to its own loop: readers push what they receive
// into an Inbox (a queue under one lock), and the loop takes everything queued at once, waiting a
// bounded time when there is nothing. The loop then owns every piece of its state, and no service
// state is touched from a DDS callback.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <utility>

#include "swarm/dds/endpoints.hpp"

namespace swarm::service {

template <typename Item>
class Inbox {
 public:
  /// Queues `item` and wakes a waiting loop.
  void push(Item item) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      items_.push_back(std::move(item));
      ++pushed_;
      loud_ = true;
    }
    cv_.notify_one();
  }

  /// Queues `item` for the loop's next take without waking it: a stream that only refreshes
  /// what the loop looks at on its own cadence (poses at 100 Hz a robot) must not spin an idle
  /// loop.
  void push_quietly(Item item) {
    std::lock_guard<std::mutex> lock(mutex_);
    items_.push_back(std::move(item));
    ++pushed_;
  }

  /// Everything queued, oldest first; first waits up to `wait` for a push() or wake() when none
  /// came since the last take.
  std::deque<Item> take(std::chrono::nanoseconds wait = std::chrono::nanoseconds::zero()) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (wait > std::chrono::nanoseconds::zero()) {
      cv_.wait_for(lock, wait, [&] { return loud_ || woken_; });
    }
    loud_ = woken_ = false;
    std::deque<Item> out;
    out.swap(items_);
    return out;
  }

  /// Waits up to `timeout` for a push() or wake() (returns at once when one came since the last
  /// take), leaving the items queued for the next take.
  void wait(std::chrono::nanoseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return loud_ || woken_; });
    woken_ = false;
  }

  /// Ends a take()'s or wait()'s wait now (a stop, a timer the loop must serve).
  void wake() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      woken_ = true;
    }
    cv_.notify_one();
  }

  /// Items pushed since construction (taken or not).
  std::uint64_t pushed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return pushed_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Item> items_;
  std::uint64_t pushed_ = 0;
  bool loud_ = false;   // a push() since the last take
  bool woken_ = false;  // a wake() since the last take or wait
};

/// A reader of topic `spec` whose samples go into `inbox` (as Item, which Msg converts to), those
/// that `accept` refuses excepted (no filter by default). `on_sample` runs first for every sample
/// (health counting); both run on a DDS thread and must be cheap.
template <typename Msg, typename Item = Msg>
class QueuedReader {
 public:
  using Filter = std::function<bool(const Msg&)>;
  QueuedReader(swarm::dds::Participant& participant, const swarm::dds::TopicSpec& spec,
               Inbox<Item>& inbox, Filter accept = {}, std::function<void()> on_sample = {})
      : reader_(participant, spec,
                [&inbox, accept = std::move(accept), on_sample = std::move(on_sample)](
                    const Msg& m, const eprosima::fastdds::dds::SampleInfo&) {
                  if (on_sample) on_sample();
                  if (accept && !accept(m)) return;
                  inbox.push(Item(m));
                }) {}

  std::size_t matched() const { return reader_.matched(); }

 private:
  swarm::dds::Reader<Msg> reader_;
};

}  // namespace swarm::service
