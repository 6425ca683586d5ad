// The inbox between DDS threads and a service's loop: order kept, a push wakes a waiting loop at
// once, a quiet push does not, a wake ends a wait without items; and a QueuedReader fills it from
// a real topic.
#include "swarm/service/inbox.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "../support/test_domain.hpp"
#include "swarm/service/stop_signal.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

TEST(Inbox, TakeReturnsEverythingQueuedInOrderAndEmptiesIt) {
  swarm::service::Inbox<int> inbox;
  for (int i = 0; i < 5; ++i) inbox.push(i);
  inbox.push_quietly(5);
  const auto items = inbox.take();
  ASSERT_EQ(items.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(items[i], i);
  EXPECT_TRUE(inbox.take().empty());
  EXPECT_EQ(inbox.pushed(), 6u);
}

TEST(Inbox, APushFromAnotherThreadEndsTheWaitAtOnce) {
  swarm::service::Inbox<std::string> inbox;
  const auto start = Clock::now();
  std::thread producer([&] {
    std::this_thread::sleep_for(30ms);
    inbox.push("plan");
  });
  const auto items = inbox.take(5s);
  const auto waited = Clock::now() - start;
  producer.join();
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0], "plan");
  EXPECT_LT(waited, 2s);
}

TEST(Inbox, AQuietPushWaitsForTheTimeoutAndIsTakenAfterIt) {
  swarm::service::Inbox<int> inbox;
  inbox.push_quietly(7);
  const auto start = Clock::now();
  inbox.wait(80ms);
  EXPECT_GE(Clock::now() - start, 70ms);
  const auto items = inbox.take(80ms);
  EXPECT_GE(Clock::now() - start, 150ms);
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0], 7);
}

TEST(Inbox, WakeEndsAWaitWithoutItems) {
  swarm::service::Inbox<int> inbox;
  std::thread stopper([&] {
    std::this_thread::sleep_for(30ms);
    inbox.wake();
  });
  const auto start = Clock::now();
  EXPECT_TRUE(inbox.take(5s).empty());
  EXPECT_LT(Clock::now() - start, 2s);
  stopper.join();
}

TEST(Inbox, WaitLeavesThePushedItemsForTheNextTake) {
  swarm::service::Inbox<int> inbox;
  inbox.push(1);
  const auto start = Clock::now();
  inbox.wait(5s);  // a push came since the last take: no wait
  EXPECT_LT(Clock::now() - start, 1s);
  EXPECT_EQ(inbox.take().size(), 1u);
}

TEST(QueuedReader, SamplesOfARealTopicArriveInTheInboxFilteredAndCounted) {
  swarm::dds::ParticipantOptions po;
  po.domain_id = swarm::test::test_domain();
  po.name = "inbox-test";
  swarm::dds::Participant participant(po);
  swarm::service::Inbox<swarm::msg::RobotStatus> inbox;
  std::atomic<int> seen{0};
  swarm::service::QueuedReader<swarm::msg::RobotStatus> reader(
      participant, swarm::dds::topics::kRobotStatus, inbox,
      [](const swarm::msg::RobotStatus& s) { return s.state() == swarm::msg::ROBOT_ARRIVED; },
      [&] { ++seen; });
  swarm::dds::Writer<swarm::msg::RobotStatus> writer(participant, swarm::dds::topics::kRobotStatus);
  ASSERT_TRUE(writer.wait_for_readers(1, 5000ms));
  for (std::uint32_t id = 1; id <= 4; ++id) {
    swarm::msg::RobotStatus s;
    s.robot_id(id);
    s.state(id % 2 == 0 ? swarm::msg::ROBOT_ARRIVED : swarm::msg::ROBOT_MOVING);
    ASSERT_TRUE(writer.write(s));
  }
  std::deque<swarm::msg::RobotStatus> got;
  const auto end = Clock::now() + 5s;
  while (seen.load() < 4 && Clock::now() < end) {
    for (auto& s : inbox.take(50ms)) got.push_back(s);
  }
  for (auto& s : inbox.take()) got.push_back(s);
  EXPECT_EQ(seen.load(), 4);
  ASSERT_EQ(got.size(), 2u);  // the moving ones filtered out
  EXPECT_EQ(got[0].robot_id(), 2u);
  EXPECT_EQ(got[1].robot_id(), 4u);
}

TEST(StopSignal, StopsOnRequestOrDeadline) {
  swarm::service::StopSignal forever(std::nullopt);
  EXPECT_FALSE(forever.requested());
  forever.request();
  EXPECT_TRUE(forever.requested());
  swarm::service::StopSignal brief(0.05);
  EXPECT_FALSE(brief.requested());
  std::this_thread::sleep_for(80ms);
  EXPECT_TRUE(brief.requested());
  EXPECT_EQ(brief.remaining(1s), std::chrono::nanoseconds::zero());
}

}  // namespace
