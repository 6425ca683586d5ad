#include "swarm/dashboard/bus.hpp"

#include <thread>

#include "swarm/dds/raw_reader.hpp"

namespace swarm::dashboard {

// RawReader copies the serialized bytes only: the dashboard decodes on its own thread.
struct Bus::Readers {
  explicit Readers(swarm::dds::Participant& p) : participant(p) {}
  swarm::dds::Participant& participant;
  std::vector<std::unique_ptr<swarm::dds::RawReader>> readers;  // by topic index; null: not read
  std::vector<Reading> reading;                                 // how each topic is read now
  /// Each topic's spec with best-effort QoS (same name and type): readers keep a pointer to the
  /// spec they were made with, so these live as long as the bus.
  std::vector<swarm::dds::TopicSpec> best_effort_specs;
  bool all = false;
};

namespace {

// Not on the page: the simulator's ground truth and the clock, the busiest topics, the belief's
// grid again as Foxglove's Grid (the page draws rt/swarm/belief's), the floor map as one (the
// page draws it from the run's world), and commands to a replay.
bool page_needs(const swarm::dds::TopicSpec& spec) {
  const std::string_view name = spec.name;
  return name != swarm::dds::topics::kGroundTruth.name && name != swarm::dds::topics::kClock.name &&
         name != swarm::dds::topics::kBeliefGrid.name && name != swarm::dds::topics::kMap.name &&
         name != swarm::dds::topics::kReplayCommand.name;
}

// Robot status, service health and RSSI samples come many times a second (robot status about
// 13 Hz per robot in an as-fast-as-possible search) and the page shows the newest of each (and
// the strongest reading so far), so it reads them best effort: that spares the reliable
// protocol's heartbeats and acknowledgements, a third of the dashboard's CPU
// (swarm-bench-dashboard: 5.2 % of a core with them reliable, 3.5-3.8 % best effort). On this
// host's loopback nothing is lost in practice; the Gbest the page shows comes from the reliable
// swarm state either way. Targets, plans, swarm state and the run's configuration (what the page
// accumulates, and what a dashboard started mid-run needs) stay reliable and transient local.
bool page_reads_best_effort(const swarm::dds::TopicSpec& spec) {
  const std::string_view name = spec.name;
  return name == swarm::dds::topics::kRobotStatus.name ||
         name == swarm::dds::topics::kHealth.name || name == swarm::dds::topics::kRssi.name;
}

}  // namespace

Bus::Bus(swarm::dds::Participant& participant, std::size_t max_pending)
    : max_pending_(max_pending), readers_(std::make_unique<Readers>(participant)) {
  const auto& topics = swarm::dds::all_topics();
  readers_->readers.resize(topics.size());
  readers_->reading.assign(topics.size(), Reading::kNone);
  readers_->best_effort_specs.assign(topics.begin(), topics.end());
  for (auto& spec : readers_->best_effort_specs) spec.qos = swarm::dds::QosKind::kSensor;
  for (std::size_t i = 0; i < topics.size(); ++i) set_reading(i, page_reading(i, false));
}

Bus::Reading Bus::page_reading(std::size_t i, bool forwarding) {
  const auto& spec = swarm::dds::all_topics()[i];
  if (forwarding) return Reading::kComplete;  // Foxglove clients get every sample of every topic
  if (!page_needs(spec)) return Reading::kNone;
  return page_reads_best_effort(spec) ? Reading::kNewest : Reading::kComplete;
}

void Bus::set_reading(std::size_t i, Reading reading) {
  if (readers_->reading[i] == reading) return;
  readers_->reading[i] = reading;
  readers_->readers[i].reset();
  if (reading == Reading::kNone) return;
  const auto* spec = &swarm::dds::all_topics()[i];  // records name the table's own spec
  const auto& read_with =
      reading == Reading::kNewest ? readers_->best_effort_specs[i] : swarm::dds::all_topics()[i];
  readers_->readers[i] = std::make_unique<swarm::dds::RawReader>(
      readers_->participant, read_with, [this, spec, i](swarm::dds::RawSample&& s) {
        push(BusRecord{spec, i, std::move(s.cdr), s.receive_stamp_ns});
      });
}

void Bus::read_all_topics(bool all) {
  if (all == readers_->all) return;
  readers_->all = all;
  for (std::size_t i = 0; i < swarm::dds::all_topics().size(); ++i) {
    set_reading(i, page_reading(i, all));
  }
}

nlohmann::json Bus::drops() const {
  nlohmann::json topics = nlohmann::json::array();
  for (std::size_t i = 0; i < readers_->readers.size(); ++i) {
    if (!readers_->readers[i]) continue;
    nlohmann::json topic = swarm::dds::to_json(readers_->readers[i]->drops());
    topic["topic"] = swarm::dds::all_topics()[i].name;
    topic["read"] = readers_->reading[i] == Reading::kNewest ? "newest" : "every";
    topics.push_back(std::move(topic));
  }
  return topics;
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
