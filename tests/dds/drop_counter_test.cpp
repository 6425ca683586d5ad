// DropCounter: what a reader never got, from the writers' sequence numbers.
#include "swarm/dds/drop_counter.hpp"

#include <gtest/gtest.h>

namespace {

using swarm::dds::DropCounter;

TEST(DropCounter, GapsInAWritersSequenceAreLostSamples) {
  DropCounter c;
  for (std::int64_t seq : {1, 2, 3, 7, 8, 10}) c.on_sample("w1", seq, false);
  ASSERT_EQ(c.writers().size(), 1u);
  EXPECT_EQ(c.writers()[0].received, 6u);
  EXPECT_EQ(c.writers()[0].lost, 4u);  // 4, 5, 6 and 9
  EXPECT_EQ(c.writers()[0].first_sequence, 1);
  EXPECT_EQ(c.writers()[0].last_sequence, 10);
  EXPECT_EQ(c.received() + c.lost(), 10u);
}

TEST(DropCounter, EachWriterCountsForItselfAndALateFirstSampleIsNoLoss) {
  DropCounter c;
  c.on_sample("a", 40, false);  // joined late: 1..39 were before this reader heard from it
  c.on_sample("b", 1, false);
  c.on_sample("a", 41, false);
  c.on_sample("b", 3, false);
  c.on_sample("a", 45, false);
  ASSERT_EQ(c.writers().size(), 2u);
  EXPECT_EQ(c.writers()[0].guid, "a");
  EXPECT_EQ(c.writers()[0].lost, 3u);
  EXPECT_EQ(c.writers()[1].lost, 1u);
  EXPECT_EQ(c.lost(), 4u);
}

TEST(DropCounter, AHistoryHandedToALateJoinerAndRepeatsAreNotLosses) {
  DropCounter c;
  // A transient-local writer's newest sample per instance, written before the reader existed.
  for (std::int64_t seq : {12, 17, 30}) c.on_sample("w", seq, true);
  c.on_sample("w", 31, false);
  c.on_sample("w", 31, false);  // a repeat: not new, nothing skipped
  c.on_sample("w", 33, false);
  EXPECT_EQ(c.lost(), 1u);
  EXPECT_EQ(c.received(), 6u);
  c.on_sample_lost_status(5);
  EXPECT_EQ(c.sample_lost_status(), 5u);
}

}  // namespace
