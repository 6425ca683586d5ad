#pragma once
// The dashboard's view of the bus: one reader per topic of the table that only copies the
// serialized sample in the DDS listener and queues it (bounded: beyond `max_pending` samples are
// dropped and counted), so a busy dashboard never holds up a DDS thread. Decoding happens on the
// dashboard's own thread, after downsampling. The readers never write.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include "swarm/dds/participant.hpp"

namespace swarm::dashboard {

struct BusRecord {
  const swarm::dds::TopicSpec* topic = nullptr;
  std::size_t topic_index = 0;        ///< in swarm::dds::all_topics()
  std::vector<std::uint8_t> cdr;
  std::int64_t receive_stamp_ns = 0;
};

class Bus {
 public:
  Bus(swarm::dds::Participant& participant, std::size_t max_pending);
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  /// Sleeps until `until`, then moves every pending sample to `out`.
  void drain(std::vector<BusRecord>& out, std::chrono::steady_clock::time_point until);
  std::uint64_t received() const { return received_.load(); }
  std::uint64_t dropped() const { return dropped_.load(); }

 private:
  void push(BusRecord record);
  struct Readers;
  std::mutex mutex_;
  std::deque<BusRecord> pending_;
  std::size_t max_pending_;
  std::atomic<std::uint64_t> received_{0}, dropped_{0};
  std::unique_ptr<Readers> readers_;  // last: destroyed first, before the queue
};

}  // namespace swarm::dashboard
