#include "swarm/service/clock.hpp"

#include "swarm/service/health.hpp"

namespace swarm::service {

std::int64_t WallClock::now_ns() const { return wall_ns(); }

SimClock::SimClock(swarm::dds::Participant& participant)
    : reader_(participant, swarm::dds::topics::kClock,
              [this](const swarm::msg::ClockTick& tick, const eprosima::fastdds::dds::SampleInfo&) {
                // Ticks can arrive out of order on a best-effort topic: time never runs backwards.
                std::int64_t seen = now_.load();
                while (tick.sim_time_ns() > seen &&
                       !now_.compare_exchange_weak(seen, tick.sim_time_ns())) {
                }
                scale_ = tick.time_scale();
                ++ticks_;
              }) {}

std::unique_ptr<Clock> make_clock(const swarm::world::ClockSettings& settings,
                                  swarm::dds::Participant& participant) {
  if (settings.mode == swarm::world::ClockMode::kWall) return std::make_unique<WallClock>();
  return std::make_unique<SimClock>(participant);
}

}  // namespace swarm::service
