// The one rule for repeated problems: the first of a kind at once, then one line per interval per
// kind, which carries the count kept quiet.
#include "swarm/core/log_throttle.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace {

using namespace std::chrono_literals;
using swarm::LogThrottle;

TEST(LogThrottle, FirstOfAKindAtOnceThenOnePerIntervalWithTheQuietCount) {
  LogThrottle throttle(1s);
  const auto t0 = LogThrottle::Clock::time_point{} + 100s;
  ASSERT_TRUE(throttle.admit("bad sample", t0).has_value());
  EXPECT_EQ(*throttle.admit("unknown robot", t0), 0u);  // another kind is not held back
  for (int i = 1; i <= 41; ++i) EXPECT_FALSE(throttle.admit("bad sample", t0 + i * 10ms));
  const auto next = throttle.admit("bad sample", t0 + 1s);
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(*next, 41u);
  EXPECT_FALSE(throttle.admit("bad sample", t0 + 1500ms));
  EXPECT_EQ(*throttle.admit("bad sample", t0 + 2s), 1u);
}

TEST(LogThrottle, MoreNamesTheCountOnlyWhenThereIsOne) {
  EXPECT_EQ(LogThrottle::more(0), "");
  EXPECT_EQ(LogThrottle::more(7), " (and 7 more like it since the last report)");
}

TEST(LogThrottle, ManyThreadsAdmitEachProblemOnceOrCountIt) {
  LogThrottle throttle(1h);
  std::vector<std::thread> threads;
  std::atomic<int> admitted{0};
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) {
        if (throttle.admit("x")) ++admitted;
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(admitted.load(), 1);
  // 3999 kept quiet; the next admitted line (after the interval) would say so.
  EXPECT_EQ(*throttle.admit("x", LogThrottle::Clock::now() + 2h), 3999u);
}

}  // namespace
