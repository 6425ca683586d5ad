#pragma once
// A fake "robot + rssi" loop over DDS for the optimizer tests: it subscribes to the targets and,
// for each new iteration, publishes at once the RssiSamples an ideal robot would take at the
// targets (the world's field read exactly). It answers iteration i only after it saw the swarm
// state of iteration i - 1, so every state reaches the test before the optimizer can replace it
// (swarm_state is keep-last-1) and the whole sequence can be compared.
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "core_fixture.hpp"
#include "swarm/dds/endpoints.hpp"

namespace swarm::optimizer::test {

class FakeRobots {
 public:
  FakeRobots(int domain, const swarm::world::World& world, std::string run_id)
      : world_(world),
        run_id_(std::move(run_id)),
        participant_(options(domain)),
        rssi_(participant_, swarm::dds::topics::kRssi),
        targets_(participant_, swarm::dds::topics::kTargets,
                 [this](const swarm::msg::IterationTargets& t,
                        const eprosima::fastdds::dds::SampleInfo&) {
                   std::lock_guard<std::mutex> lock(mutex_);
                   if (!latest_ || t.iteration() >= latest_->iteration()) latest_ = t;
                 }),
        states_(participant_, swarm::dds::topics::kSwarmState,
                [this](const swarm::msg::SwarmState& s, const eprosima::fastdds::dds::SampleInfo&) {
                  std::lock_guard<std::mutex> lock(mutex_);
                  seen_[s.iteration()] = s;
                  if (s.termination() != swarm::msg::TERMINATION_RUNNING) final_ = s;
                }),
        thread_([this] { loop(); }) {}
  ~FakeRobots() {
    stop_ = true;
    thread_.join();
  }

  /// Waits for the final state (termination != RUNNING) up to `timeout`.
  std::optional<swarm::msg::SwarmState> wait_final(std::chrono::seconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (final_) return final_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return std::nullopt;
  }
  /// Waits until the state of `iteration` was seen.
  bool wait_state(std::uint32_t iteration, std::chrono::seconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (seen_.count(iteration)) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
  }
  /// Stop answering targets after the state of `iteration` (a robot pause while the optimizer is
  /// killed); resume() answers again.
  void pause_after(std::uint32_t iteration) { pause_after_ = iteration; }
  void resume() { pause_after_ = -1; }
  std::map<std::uint32_t, swarm::msg::SwarmState> states() {
    std::lock_guard<std::mutex> lock(mutex_);
    return seen_;
  }
  std::size_t samples_published() const { return published_.load(); }

 private:
  static swarm::dds::ParticipantOptions options(int domain) {
    swarm::dds::ParticipantOptions o;
    o.domain_id = domain;
    o.name = "fake-robots";
    return o;
  }
  void loop() {
    std::optional<std::uint32_t> answered;
    while (!stop_) {
      std::optional<swarm::msg::IterationTargets> todo;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (latest_ && (!answered || latest_->iteration() > *answered) &&
            (latest_->iteration() == 0 || seen_.count(latest_->iteration() - 1)) &&
            (pause_after_ < 0 || static_cast<long>(latest_->iteration()) <= pause_after_)) {
          todo = latest_;
        }
      }
      if (todo) {
        for (auto s : ideal_samples(world_, *todo)) {
          s.header().run_id(run_id_);
          if (rssi_.write(s)) ++published_;
        }
        answered = todo->iteration();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }

  const swarm::world::World& world_;
  std::string run_id_;
  swarm::dds::Participant participant_;
  swarm::dds::Writer<swarm::msg::RssiSample> rssi_;
  std::mutex mutex_;
  std::optional<swarm::msg::IterationTargets> latest_;
  std::map<std::uint32_t, swarm::msg::SwarmState> seen_;
  std::optional<swarm::msg::SwarmState> final_;
  std::atomic<long> pause_after_{-1};
  std::atomic<std::size_t> published_{0};
  std::atomic<bool> stop_{false};
  swarm::dds::Reader<swarm::msg::IterationTargets> targets_;
  swarm::dds::Reader<swarm::msg::SwarmState> states_;
  std::thread thread_;
};

}  // namespace swarm::optimizer::test
