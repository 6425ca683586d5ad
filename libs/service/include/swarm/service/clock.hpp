#pragma once
// Time is injected: services read a Clock, never the system clock directly, so a simulated run can
// go faster than real time and tests need not sleep. In simulated runs the sim gateway is the clock
// master and publishes rt/swarm/clock; every other service follows it with a SimClock.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>

#include "swarm/dds/endpoints.hpp"
#include "swarm/world/world.hpp"

namespace swarm::service {

class Clock {
 public:
  virtual ~Clock() = default;
  /// Nanoseconds since the epoch of this clock (wall: the Unix epoch; sim: the run's start).
  virtual std::int64_t now_ns() const = 0;
  /// True once the clock runs (a SimClock waits for the first tick).
  virtual bool running() const { return true; }
};

class WallClock : public Clock {
 public:
  std::int64_t now_ns() const override;
};

/// Follows ClockTick samples on rt/swarm/clock.
class SimClock : public Clock {
 public:
  explicit SimClock(swarm::dds::Participant& participant);
  std::int64_t now_ns() const override { return now_.load(); }
  bool running() const override { return ticks_.load() > 0; }
  double time_scale() const { return scale_.load(); }

 private:
  std::atomic<std::int64_t> now_{0};
  std::atomic<std::uint64_t> ticks_{0};
  std::atomic<double> scale_{1.0};
  swarm::dds::Reader<swarm::msg::ClockTick> reader_;
};

/// Wall clock for ClockMode::kWall, else a SimClock following the clock master.
std::unique_ptr<Clock> make_clock(const swarm::world::ClockSettings& settings,
                                  swarm::dds::Participant& participant);

}  // namespace swarm::service
