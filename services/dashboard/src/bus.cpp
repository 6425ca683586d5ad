#include "swarm/dashboard/bus.hpp"

#include <thread>

#include "swarm/dds/raw_reader.hpp"

namespace swarm::dashboard {

// RawReader copies the serialized bytes only: the dashboard decodes on its own thread.
struct Bus::Readers {
  explicit Readers(swarm::dds::Participant& p) : participant(p) {}
  swarm::dds::Participant& participant;
  std::vector<std::unique_ptr<swarm::dds::RawReader>> readers;  // by topic index; null: not read
  bool all = false;
};

namespace {

bool page_needs(const swarm::dds::TopicSpec& spec) {
  const std::string_view name = spec.name;
  return name != swarm::dds::topics::kGroundTruth.name && name != swarm::dds::topics::kClock.name;
}

}  // namespace

Bus::Bus(swarm::dds::Participant& participant, std::size_t max_pending)
    : max_pending_(max_pending), readers_(std::make_unique<Readers>(participant)) {
  const auto& topics = swarm::dds::all_topics();
  readers_->readers.resize(topics.size());
  for (std::size_t i = 0; i < topics.size(); ++i) {
    if (page_needs(topics[i])) add_reader(i);
  }
}

void Bus::add_reader(std::size_t i) {
  const auto* spec = &swarm::dds::all_topics()[i];
  readers_->readers[i] = std::make_unique<swarm::dds::RawReader>(
      readers_->participant, *spec, [this, spec, i](swarm::dds::RawSample&& s) {
        push(BusRecord{spec, i, std::move(s.cdr), s.receive_stamp_ns});
      });
}

void Bus::read_all_topics(bool all) {
  if (all == readers_->all) return;
  readers_->all = all;
  const auto& topics = swarm::dds::all_topics();
  for (std::size_t i = 0; i < topics.size(); ++i) {
    if (page_needs(topics[i])) continue;
    if (all) {
      add_reader(i);
    } else {
      readers_->readers[i].reset();
    }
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
