#pragma once
// The dashboard's view of the bus: one reader per topic of the table that only copies the
// serialized sample in the DDS listener and queues it (bounded: beyond `max_pending` samples are
// dropped and counted), so a busy dashboard never holds up a DDS thread. Decoding happens on the
// dashboard's own thread, after downsampling. The readers never write.
//
// The page needs every topic but the simulator's ground truth and clock, which are the busiest
// (about nine samples in ten of a 12-robot afap search), and of robot status, health and RSSI
// only the newest (read best effort). While a client that forwards every topic (Foxglove) is
// connected, every topic is read completely, as the recorder reads it (read_all_topics).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <vector>

#include "swarm/dds/participant.hpp"

namespace swarm::dashboard {

struct BusRecord {
  const swarm::dds::TopicSpec* topic = nullptr;
  std::size_t topic_index = 0;  ///< in swarm::dds::all_topics()
  std::vector<std::uint8_t> cdr;
  std::int64_t receive_stamp_ns = 0;
};

class Bus {
 public:
  Bus(swarm::dds::Participant& participant, std::size_t max_pending);
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  /// Reads every topic completely (for Foxglove clients), or only what the page needs. Call from
  /// one thread.
  void read_all_topics(bool all);
  /// Sleeps until `until`, then moves every pending sample to `out`.
  void drain(std::vector<BusRecord>& out, std::chrono::steady_clock::time_point until);
  std::uint64_t received() const { return received_.load(); }
  std::uint64_t dropped() const { return dropped_.load(); }
  /// Per topic read now: what its reader got and never got, per writer, since it was made (a
  /// reader is made anew when read_all_topics() changes how its topic is read). {"topic",
  /// "read": "newest" | "every", "received", "lost", "sample_lost_status", "writers": [...]}.
  /// Call from the thread that calls read_all_topics().
  nlohmann::json drops() const;

 private:
  /// How a topic is read: not at all, its newest samples (best effort), or every sample
  /// (keep-all observer QoS of its family, as the recorder).
  enum class Reading { kNone, kNewest, kComplete };
  static Reading page_reading(std::size_t topic_index, bool forwarding);
  void set_reading(std::size_t topic_index, Reading reading);
  void push(BusRecord record);
  struct Readers;
  std::mutex mutex_;
  std::deque<BusRecord> pending_;
  std::size_t max_pending_;
  std::atomic<std::uint64_t> received_{0}, dropped_{0};
  std::unique_ptr<Readers> readers_;  // last: destroyed first, before the queue
};

}  // namespace swarm::dashboard
