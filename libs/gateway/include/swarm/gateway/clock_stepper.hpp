#pragma once
// The sim gateway as clock master (docs/protocol.md, Time): how far simulated time advances on
// each pass of the gateway's loop, and how long the loop then sleeps on the wall.
//   wall    sim time is wall time; no ClockTick is published (other services read the wall).
//   scaled  sim time advances scale x the wall time elapsed; a pass every tick_wall_ns.
//   afap    while a robot moves: afap_moving_ns of sim time per pass, no sleep (so at least one
//           ClockTick per afap_moving_ns of sim time); while none moves (waiting for planner or
//           optimizer): idle_quantum_ns per pass, then idle_wall_ns of sleep, so timeouts on the
//           sim clock fire quickly while the other services get the CPU to compute.
// Motion is integrated in substeps of at most substep_ns of sim time. Sim time starts at 0 (scaled,
// afap) or at the wall time of the start (wall), and never goes backwards.
#include <cstdint>

#include "swarm/world/world.hpp"

namespace swarm::gateway {

struct ClockTiming {
  std::int64_t substep_ns = 10'000'000;        ///< integration step, sim
  std::int64_t tick_wall_ns = 5'000'000;       ///< loop period for wall and scaled
  std::int64_t afap_moving_ns = 50'000'000;    ///< sim time per pass while robots move (afap)
  std::int64_t idle_quantum_ns = 100'000'000;  ///< sim time per pass while idle (afap)
  std::int64_t idle_wall_ns = 2'000'000;       ///< wall sleep per idle pass (afap)
};

struct ClockAdvance {
  std::int64_t from_ns = 0;     ///< sim time before this pass
  std::int64_t advance_ns = 0;  ///< sim time this pass integrates (>= 0)
  std::int64_t sleep_ns = 0;    ///< wall time to sleep after the pass
  bool publish_tick = false;    ///< publish a ClockTick after the pass
};

class ClockStepper {
 public:
  /// `start_ns`: where sim time starts (0 for scaled/afap; the wall time for wall).
  ClockStepper(swarm::world::ClockSettings settings, ClockTiming timing, std::int64_t start_ns);

  /// The next pass, given the wall time elapsed since the previous one and whether robots move.
  ClockAdvance next(std::int64_t wall_elapsed_ns, bool robots_moving);

  std::int64_t now_ns() const { return now_ns_; }
  bool publishes_ticks() const { return settings_.mode != swarm::world::ClockMode::kWall; }
  /// ClockTick.time_scale: sim/wall ratio, 0 for afap.
  double time_scale() const;
  const ClockTiming& timing() const { return timing_; }

 private:
  swarm::world::ClockSettings settings_;
  ClockTiming timing_;
  std::int64_t now_ns_;
  double carry_ns_ = 0.0;  // fraction of a ns left over by scaling, so scaled time does not drift
};

}  // namespace swarm::gateway
