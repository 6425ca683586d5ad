#pragma once
// Samples a reader never got, per writer, from the writers' sequence numbers: a sample whose
// sequence number lies more than one past the previous one from the same writer means that the
// ones between never reached this reader (lost on the wire, refused by the reader's full history,
// or replaced in a keep-last writer's history before they were delivered). Beside it, Fast DDS's
// own sample-lost count for the reader. Pure: the reader feeds it, tests drive it.
//
// Not counted: what a writer wrote before this reader first heard from it, and the gaps among
// the samples a transient-local writer hands a late joiner (its history keeps the newest sample
// per instance, so those gaps are samples replaced before the reader existed, not lost).
// Trailing losses (after the last sample that arrived) cannot be seen until a later one does.
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace swarm::dds {

class DropCounter {
 public:
  struct Writer {
    std::string guid;
    std::uint64_t received = 0;
    std::uint64_t lost = 0;  ///< sequence numbers skipped since its first sample arrived
    std::int64_t first_sequence = 0, last_sequence = 0;
  };

  /// One sample of `writer` with sequence number `sequence`; `historical`: it was written before
  /// this reader joined (a late joiner's transient-local history), so a gap before it is none.
  void on_sample(const std::string& writer, std::int64_t sequence, bool historical);
  /// Fast DDS's sample-lost status of the reader (its total so far).
  void on_sample_lost_status(std::uint64_t total) { sample_lost_status_ = total; }

  const std::vector<Writer>& writers() const { return writers_; }
  std::uint64_t received() const;
  /// Sequence gaps over every writer.
  std::uint64_t lost() const;
  std::uint64_t sample_lost_status() const { return sample_lost_status_; }

 private:
  std::vector<Writer> writers_;  // a topic has few writers: a vector, the last one found first
  std::size_t last_ = 0;
  std::uint64_t sample_lost_status_ = 0;
};

/// {"received", "lost", "sample_lost_status", "writers": [{"guid", "received", "lost"}]}: the
/// counts as swarm-monitor drops prints them and the dashboard serves them.
nlohmann::json to_json(const DropCounter& drops);

}  // namespace swarm::dds
