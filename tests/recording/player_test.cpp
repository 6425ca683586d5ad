// The replay's timing under a person's hand: pauses, rates, seeks, time bases.
#include "swarm/recording/player.hpp"

#include <gtest/gtest.h>

namespace {

using swarm::recording::Player;
using swarm::recording::TimeBase;

constexpr std::int64_t kMs = 1'000'000;

// Ten messages 100 ms apart (receive), written 10 ms before each was received except the sixth,
// written 300 ms late; iterations start at messages 0, 4 and 7.
Player ten(double rate, TimeBase base = TimeBase::kReceive) {
  std::vector<std::int64_t> receive, source;
  for (int i = 0; i < 10; ++i) {
    receive.push_back(5000 * kMs + i * 100 * kMs);
    source.push_back(receive.back() - (i == 5 ? -300 : 10) * kMs);
  }
  return Player(receive, source, {0, 4, 7}, rate, base, 0);
}

/// Drains every due message at `now`; returns how many.
int drain(Player& p, std::int64_t now) {
  int n = 0;
  while (p.take_due(now)) ++n;
  return n;
}

TEST(Player, MessagesComeDueAtTheRecordedTimesScaledByTheRate) {
  auto p = ten(2.0);
  EXPECT_EQ(drain(p, 0), 1);         // the first at once
  EXPECT_EQ(drain(p, 49 * kMs), 0);  // the second 100 ms later at 2x: 50 ms
  EXPECT_EQ(*p.next_due_ns(49 * kMs), 50 * kMs);
  EXPECT_EQ(drain(p, 50 * kMs), 1);
  EXPECT_EQ(drain(p, 450 * kMs), 8);  // everything
  EXPECT_TRUE(p.finished());
  EXPECT_FALSE(p.take_due(1000 * kMs));
  EXPECT_FALSE(p.next_due_ns(1000 * kMs));
}

TEST(Player, APauseStopsMediaTimeAndResumeGoesOnFromThere) {
  auto p = ten(1.0);
  EXPECT_EQ(drain(p, 150 * kMs), 2);
  p.pause(150 * kMs);
  EXPECT_TRUE(p.paused());
  EXPECT_EQ(drain(p, 5000 * kMs), 0);
  EXPECT_FALSE(p.next_due_ns(5000 * kMs));
  EXPECT_EQ(p.media_ns(5000 * kMs), 150 * kMs);
  p.resume(5000 * kMs);
  EXPECT_EQ(*p.next_due_ns(5000 * kMs), 5050 * kMs);  // message 2 at media 200 ms
  EXPECT_EQ(drain(p, 5050 * kMs), 1);
  p.toggle(5050 * kMs);
  EXPECT_TRUE(p.paused());
}

TEST(Player, RateChangesKeepMediaTimeAndZeroMeansNoWaiting) {
  auto p = ten(1.0);
  drain(p, 100 * kMs);  // messages 0 and 1
  ASSERT_TRUE(p.set_rate(4.0, 100 * kMs));
  EXPECT_EQ(*p.next_due_ns(100 * kMs), 125 * kMs);  // 100 ms of media at 4x
  EXPECT_FALSE(p.set_rate(-1.0, 100 * kMs));
  EXPECT_EQ(p.rate(), 4.0);
  ASSERT_TRUE(p.set_rate(0.0, 100 * kMs));
  EXPECT_EQ(drain(p, 100 * kMs), 8);
}

TEST(Player, SeekingToAnIterationMovesToItsFirstMessageBackOrForth) {
  auto p = ten(1.0);
  ASSERT_TRUE(p.seek_iteration(2, 10 * kMs));
  EXPECT_EQ(p.position(), 7u);
  EXPECT_EQ(p.iteration(), 2u);
  EXPECT_EQ(*p.take_due(10 * kMs), 7u);  // due at once: media time is its stamp
  EXPECT_FALSE(p.take_due(10 * kMs));
  EXPECT_EQ(*p.next_due_ns(10 * kMs), 110 * kMs);
  ASSERT_TRUE(p.seek_iteration(1, 20 * kMs));
  EXPECT_EQ(p.position(), 4u);
  EXPECT_EQ(p.iteration(), 1u);
  EXPECT_FALSE(p.seek_iteration(3, 20 * kMs));
  EXPECT_EQ(p.position(), 4u);
  EXPECT_EQ(p.iterations(), 3u);
}

TEST(Player, TheSourceTimeBasePacesByWhenEachMessageWasWritten) {
  auto p = ten(1.0, TimeBase::kSource);
  EXPECT_EQ(drain(p, 400 * kMs), 5);  // messages 0-4 (source 0..400 ms)
  // Message 5 was written 300 ms late: due at source media 810 ms, after 6-8 in source time, but
  // the order stays the recorded one, so 6-8 wait for it.
  EXPECT_EQ(drain(p, 800 * kMs), 0);
  EXPECT_EQ(drain(p, 810 * kMs), 4);  // 5, then 6-8 stamped earlier: due at once
  EXPECT_EQ(drain(p, 899 * kMs), 0);
  EXPECT_EQ(drain(p, 900 * kMs), 1);
  auto q = ten(1.0);
  drain(q, 250 * kMs);  // 0-2
  q.set_time_base(TimeBase::kSource, 250 * kMs);
  EXPECT_EQ(q.time_base(), TimeBase::kSource);
  EXPECT_EQ(q.media_ns(250 * kMs), 300 * kMs);  // media continues from message 3's source stamp
  EXPECT_EQ(*q.next_due_ns(250 * kMs), 250 * kMs);
}

}  // namespace
