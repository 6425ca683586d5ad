#include "swarm/dds/drop_counter.hpp"

#include <nlohmann/json.hpp>

namespace swarm::dds {

void DropCounter::on_sample(const std::string& writer, std::int64_t sequence, bool historical) {
  if (last_ >= writers_.size() || writers_[last_].guid != writer) {
    last_ = writers_.size();
    for (std::size_t i = 0; i < writers_.size(); ++i) {
      if (writers_[i].guid == writer) last_ = i;
    }
    if (last_ == writers_.size()) {
      writers_.push_back(Writer{writer, 1, 0, sequence, sequence});
      return;
    }
  }
  Writer& w = writers_[last_];
  ++w.received;
  if (sequence <= w.last_sequence) return;  // a repeat (reliable resend): nothing skipped
  if (!historical && sequence > w.last_sequence + 1) {
    w.lost += static_cast<std::uint64_t>(sequence - w.last_sequence - 1);
  }
  w.last_sequence = sequence;
}

std::uint64_t DropCounter::received() const {
  std::uint64_t n = 0;
  for (const auto& w : writers_) n += w.received;
  return n;
}

std::uint64_t DropCounter::lost() const {
  std::uint64_t n = 0;
  for (const auto& w : writers_) n += w.lost;
  return n;
}

nlohmann::json to_json(const DropCounter& drops) {
  nlohmann::json writers = nlohmann::json::array();
  for (const auto& w : drops.writers()) {
    writers.push_back({{"guid", w.guid}, {"received", w.received}, {"lost", w.lost}});
  }
  return {{"received", drops.received()},
          {"lost", drops.lost()},
          {"sample_lost_status", drops.sample_lost_status()},
          {"writers", writers}};
}

}  // namespace swarm::dds
