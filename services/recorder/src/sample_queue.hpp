#pragma once
// Samples arrive on DDS listener threads and are written by the recorder's own thread: the listener
// only moves the bytes in here. Memory is bounded by the bytes held; a sample that would exceed the
// bound is dropped and counted (the recorder reports the count; it should stay zero).
#include <atomic>
#include <cstdint>
#include <mutex>
#include <vector>

#include "swarm/dds/raw_reader.hpp"

namespace swarm::recorder {

class SampleQueue {
 public:
  explicit SampleQueue(std::size_t max_bytes) : max_bytes_(max_bytes) {}

  void push(swarm::dds::RawSample&& sample) {
    const std::size_t size = footprint(sample);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (bytes_ + size > max_bytes_) {
        ++dropped_;
        return;
      }
      bytes_ += size;
      peak_bytes_ = std::max(peak_bytes_, bytes_);
      samples_.push_back(std::move(sample));
    }
  }

  /// Everything queued so far (the recorder takes it once per batch period: no wake-up per sample).
  std::vector<swarm::dds::RawSample> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<swarm::dds::RawSample> out;
    out.reserve(samples_.size());
    out.swap(samples_);
    bytes_ = 0;
    return out;
  }

  std::uint64_t dropped() const { return dropped_.load(); }
  std::size_t peak_bytes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return peak_bytes_;
  }

 private:
  static std::size_t footprint(const swarm::dds::RawSample& s) {
    return sizeof(s) + s.cdr.capacity() + s.writer_guid.capacity();
  }
  const std::size_t max_bytes_;
  mutable std::mutex mutex_;
  std::vector<swarm::dds::RawSample> samples_;
  std::size_t bytes_ = 0;
  std::size_t peak_bytes_ = 0;
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace swarm::recorder
