// The stale-pose guard (swarm::devices::PoseStaleGuard, its own tests in tests/devices) driving the
// executor the way the service's loop does (a pass every 5 ms), so "stopped within 500 ms,
// resumed" is measured.
#include <gtest/gtest.h>

#include "swarm/devices/pose_stale_guard.hpp"
#include "swarm/gateway/plan_executor.hpp"
#include "swarm/gateway/sim_backend.hpp"

namespace {

using namespace swarm::gateway;
using swarm::devices::KinematicLimits;
constexpr std::int64_t kMs = 1'000'000;

TEST(StalePoseSafety, StopsEveryRobotWithin500msOfThePosesStoppingAndResumes) {
  SimBackend backend({{1, Pose2d{1000, 500, M_PI / 2}}, {2, Pose2d{2000, 500, M_PI / 2}}},
                     KinematicLimits{});
  PlanExecutor executor(backend, swarm::field::Bounds{0, 0, 5000, 5000});
  swarm::devices::PoseStaleGuard safety({1, 2}, 300 * kMs, true);
  RobotPlanInput p1{1, {1000, 4500}, {{1000, 4500}}, 0, std::nullopt, 0},
      p2{2, {2000, 4500}, {{2000, 4500}}, 0, std::nullopt, 0};
  executor.accept(PlanInput{0, {p1, p2}});

  const std::int64_t poses_stop = 2000 * kMs, poses_return = 4000 * kMs;
  std::int64_t stopped_at = -1, resumed_at = -1, last_pose = -1;
  double y_at_stop = 0;
  bool moved_while_stopped = false;
  for (std::int64_t now = 0; now < 30000 * kMs; now += 5 * kMs) {  // the loop's 5 ms pass
    const bool localization_up = now < poses_stop || now >= poses_return;
    if (localization_up && now % (10 * kMs) == 0) {  // 100 Hz poses
      safety.on_pose(1, now);
      safety.on_pose(2, now);
      if (now < poses_stop) last_pose = now;
    }
    const auto verdict = safety.check(now);
    executor.set_halted(!verdict.safe, verdict.reason);
    for (const auto& u : executor.take_updates()) {
      if (u.state == RobotState::kStopped && stopped_at < 0 && now >= poses_stop) {
        stopped_at = now;
        y_at_stop = backend.report(1).pose.y_mm;
        EXPECT_NE(u.detail.find("stale poses"), std::string::npos);
      }
      if (u.state == RobotState::kMoving && stopped_at >= 0 && resumed_at < 0) resumed_at = now;
    }
    backend.step(now, 0.005);
    executor.update();
    executor.take_updates();
    if (stopped_at >= 0 && resumed_at < 0 && backend.report(1).pose.y_mm != y_at_stop) {
      moved_while_stopped = true;
    }
  }
  ASSERT_GE(stopped_at, 0);
  EXPECT_LE(stopped_at - last_pose, 500 * kMs);
  EXPECT_GT(stopped_at - last_pose, 300 * kMs);  // not before the poses are stale
  EXPECT_FALSE(moved_while_stopped);
  ASSERT_GE(resumed_at, 0);
  EXPECT_LE(resumed_at - poses_return, 10 * kMs);
  EXPECT_NEAR(backend.report(1).pose.y_mm, 4500, 5.0);  // and it got there in the end
}

}  // namespace
