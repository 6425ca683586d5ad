// The stale-pose guard on an injected clock: first poses, freshness, unknown and lost robots.
// tests/gateway/safety_test.cpp drives the gateway's executor with it.
#include "swarm/devices/pose_stale_guard.hpp"

#include <gtest/gtest.h>

#include "swarm/core/error.hpp"

namespace {

using swarm::devices::PoseStaleGuard;
constexpr std::int64_t kMs = 1'000'000;

TEST(PoseStaleGuard, RequirePosesHoldsRobotsUntilTheirFirstPose) {
  PoseStaleGuard safety({1, 2}, 300 * kMs, true);
  auto v = safety.check(0);
  EXPECT_FALSE(v.safe);
  EXPECT_TRUE(v.waiting_for_first_poses);
  safety.on_pose(1, 10 * kMs);
  EXPECT_FALSE(safety.check(20 * kMs).safe);
  safety.on_pose(2, 20 * kMs);
  EXPECT_TRUE(safety.check(30 * kMs).safe);
}

TEST(PoseStaleGuard, WithoutRequirePosesUnseenRobotsMayMoveButSeenOnesMustStayFresh) {
  PoseStaleGuard safety({1, 2}, 300 * kMs, false);
  EXPECT_TRUE(safety.check(0).safe);
  safety.on_pose(1, 0);
  EXPECT_TRUE(safety.check(300 * kMs).safe);
  const auto v = safety.check(301 * kMs);
  EXPECT_FALSE(v.safe);
  EXPECT_FALSE(v.waiting_for_first_poses);
  EXPECT_NE(v.reason.find("robot 1"), std::string::npos);
}

TEST(PoseStaleGuard, UnknownRobotsDoNotCountAndLostRobotsAreIgnored) {
  PoseStaleGuard safety({1, 2}, 300 * kMs, true);
  EXPECT_FALSE(safety.on_pose(7, 0));
  safety.on_pose(1, 0);
  safety.on_pose(2, 0);
  EXPECT_FALSE(safety.check(400 * kMs).safe);
  safety.on_pose(1, 390 * kMs);
  EXPECT_FALSE(safety.check(400 * kMs).safe);
  safety.ignore(2);  // died: its missing poses no longer stop the others
  EXPECT_TRUE(safety.check(400 * kMs).safe);
}

TEST(PoseStaleGuard, ReportsTheFirstStaleRobotAndHowManyMore) {
  PoseStaleGuard safety({1, 2, 3}, 300 * kMs, true);
  for (std::uint32_t id : {1u, 2u, 3u}) safety.on_pose(id, 0);
  safety.on_pose(1, 200 * kMs);
  const auto v = safety.check(450 * kMs);
  EXPECT_FALSE(v.safe);
  EXPECT_EQ(v.reason, "stale poses: no pose of robot 2 for 450 ms (and 1 more)");
}

TEST(PoseStaleGuard, AnOlderPoseDoesNotMakeARobotFresher) {
  PoseStaleGuard safety({1}, 300 * kMs, true);
  safety.on_pose(1, 500 * kMs);
  safety.on_pose(1, 100 * kMs);  // late delivery of an old sample
  EXPECT_TRUE(safety.check(700 * kMs).safe);
}

TEST(PoseStaleGuard, RejectsANonPositiveAge) {
  EXPECT_THROW(PoseStaleGuard({1}, 0, true), swarm::InputError);
}

}  // namespace
