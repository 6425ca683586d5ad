#include "swarm/dashboard/bus.hpp"

#include <thread>

#if __has_include("swarm/dds/raw_reader.hpp")
#include "swarm/dds/raw_reader.hpp"
#define SWARM_DASHBOARD_RAW_READER 1
#else
#include "swarm/dds/dynamic.hpp"
#endif

namespace swarm::dashboard {

// RawReader copies the bytes only; before it existed, DynamicReader (which also converts to JSON
// in the listener) served. The dashboard uses the CDR either way.
struct Bus::Readers {
#ifdef SWARM_DASHBOARD_RAW_READER
  std::vector<std::unique_ptr<swarm::dds::RawReader>> readers;
#else
  std::vector<std::unique_ptr<swarm::dds::DynamicReader>> readers;
#endif
};

Bus::Bus(swarm::dds::Participant& participant, std::size_t max_pending)
    : max_pending_(max_pending), readers_(std::make_unique<Readers>()) {
  const auto& topics = swarm::dds::all_topics();
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const auto* spec = &topics[i];
#ifdef SWARM_DASHBOARD_RAW_READER
    readers_->readers.push_back(std::make_unique<swarm::dds::RawReader>(
        participant, *spec, [this, spec, i](swarm::dds::RawSample&& s) {
          push(BusRecord{spec, i, std::move(s.cdr), s.receive_stamp_ns});
        }));
#else
    readers_->readers.push_back(std::make_unique<swarm::dds::DynamicReader>(
        participant, *spec, [this, spec, i](const swarm::dds::DynamicSample& s) {
          push(BusRecord{spec, i, s.cdr, s.receive_stamp_ns});
        }));
#endif
  }
}

Bus::~Bus() { readers_.reset(); }

void Bus::push(BusRecord record) {
  ++received_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pending_.size() >= max_pending_) {
      ++dropped_;
      return;
    }
    pending_.push_back(std::move(record));
  }
}

void Bus::drain(std::vector<BusRecord>& out, std::chrono::steady_clock::time_point until) {
  // Batches at the frame rate rather than a wake-up per sample: cheaper, and 1/frame_rate late.
  std::this_thread::sleep_until(until);
  std::lock_guard<std::mutex> lock(mutex_);
  while (!pending_.empty()) {
    out.push_back(std::move(pending_.front()));
    pending_.pop_front();
  }
}

}  // namespace swarm::dashboard
