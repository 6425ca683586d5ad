#include "swarm/gateway/clock_stepper.hpp"

#include <cmath>

namespace swarm::gateway {

using swarm::world::ClockMode;

ClockStepper::ClockStepper(swarm::world::ClockSettings settings, ClockTiming timing,
                           std::int64_t start_ns)
    : settings_(settings), timing_(timing), now_ns_(start_ns) {}

double ClockStepper::time_scale() const {
  switch (settings_.mode) {
    case ClockMode::kWall:
      return 1.0;
    case ClockMode::kScaled:
      return settings_.scale;
    case ClockMode::kAfap:
      return 0.0;
  }
  return 1.0;
}

ClockAdvance ClockStepper::next(std::int64_t wall_elapsed_ns, bool robots_moving) {
  ClockAdvance a;
  a.from_ns = now_ns_;
  a.publish_tick = publishes_ticks();
  if (wall_elapsed_ns < 0) wall_elapsed_ns = 0;
  switch (settings_.mode) {
    case ClockMode::kWall:
      a.advance_ns = wall_elapsed_ns;
      a.sleep_ns = timing_.tick_wall_ns;
      break;
    case ClockMode::kScaled: {
      const double exact = static_cast<double>(wall_elapsed_ns) * settings_.scale + carry_ns_;
      const double whole = std::floor(exact);
      carry_ns_ = exact - whole;
      a.advance_ns = static_cast<std::int64_t>(whole);
      a.sleep_ns = timing_.tick_wall_ns;
      break;
    }
    case ClockMode::kAfap:
      if (robots_moving) {
        a.advance_ns = timing_.afap_moving_ns;
        a.sleep_ns = 0;
      } else {
        a.advance_ns = timing_.idle_quantum_ns;
        a.sleep_ns = timing_.idle_wall_ns;
      }
      break;
  }
  now_ns_ += a.advance_ns;
  return a;
}

}  // namespace swarm::gateway
