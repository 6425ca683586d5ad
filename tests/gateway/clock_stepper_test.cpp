// Clock master stepping: afap keeps time going while idle, scaled keeps its ratio, wall ticks none.
#include "swarm/gateway/clock_stepper.hpp"

#include <gtest/gtest.h>

namespace {

using swarm::gateway::ClockStepper;
using swarm::gateway::ClockTiming;
using swarm::world::ClockMode;
using swarm::world::ClockSettings;

TEST(ClockStepper, AfapAdvancesByQuantaWhileIdleAndSleepsBriefly) {
  ClockTiming timing;
  ClockStepper clock(ClockSettings{ClockMode::kAfap, 1.0}, timing, 0);
  std::int64_t last = clock.now_ns();
  for (int k = 0; k < 50; ++k) {
    const auto a = clock.next(2'000'000, false);
    EXPECT_EQ(a.advance_ns, timing.idle_quantum_ns);
    EXPECT_EQ(a.sleep_ns, timing.idle_wall_ns);
    EXPECT_TRUE(a.publish_tick);
    EXPECT_GT(clock.now_ns(), last);
    last = clock.now_ns();
  }
  EXPECT_EQ(clock.now_ns(), 50 * timing.idle_quantum_ns);  // 5 s of sim time for ~0.1 s of wall
  EXPECT_EQ(clock.time_scale(), 0.0);
}

TEST(ClockStepper, AfapIntegratesWithoutSleepingWhileRobotsMove) {
  ClockTiming timing;
  ClockStepper clock(ClockSettings{ClockMode::kAfap, 1.0}, timing, 0);
  const auto a = clock.next(0, true);
  EXPECT_EQ(a.sleep_ns, 0);
  EXPECT_EQ(a.advance_ns, timing.afap_moving_ns);
  EXPECT_LE(a.advance_ns, 50'000'000);  // a tick at least every 50 ms of sim time
  EXPECT_TRUE(a.publish_tick);
}

TEST(ClockStepper, ScaledRunsScaleTimesTheWallWithoutDrift) {
  ClockStepper clock(ClockSettings{ClockMode::kScaled, 2.5}, ClockTiming{}, 0);
  std::int64_t wall = 0;
  for (int k = 0; k < 1000; ++k) {
    const std::int64_t elapsed = 4'999'999 + (k % 3);  // uneven wall passes
    wall += elapsed;
    const auto a = clock.next(elapsed, k % 2 == 0);
    EXPECT_GE(a.advance_ns, 0);
    EXPECT_TRUE(a.publish_tick);
  }
  EXPECT_NEAR(static_cast<double>(clock.now_ns()), 2.5 * static_cast<double>(wall), 1.0);
}

TEST(ClockStepper, WallFollowsTheWallAndPublishesNoTicks) {
  ClockStepper clock(ClockSettings{ClockMode::kWall, 1.0}, ClockTiming{}, 1'000'000'000);
  const auto a = clock.next(7'000'000, true);
  EXPECT_FALSE(a.publish_tick);
  EXPECT_FALSE(clock.publishes_ticks());
  EXPECT_EQ(clock.now_ns(), 1'007'000'000);
}

TEST(ClockStepper, NeverGoesBackwards) {
  ClockStepper clock(ClockSettings{ClockMode::kScaled, 10.0}, ClockTiming{}, 0);
  clock.next(5'000'000, false);
  const std::int64_t before = clock.now_ns();
  const auto a = clock.next(-3'000'000, false);  // a wall clock jump backwards
  EXPECT_EQ(a.advance_ns, 0);
  EXPECT_EQ(clock.now_ns(), before);
}

}  // namespace
