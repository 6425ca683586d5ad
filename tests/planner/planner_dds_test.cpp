// swarm-planner over DDS, in process, on a domain of its own: targets and poses in, a plan out.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <thread>

#include "../support/test_domain.hpp"
#include "planner_test_support.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/planner/service.hpp"
#include "swarm/planning/problem.hpp"

namespace swarm::planner {
namespace {

using swarm::test::test_domain;

using namespace std::chrono_literals;

/// The planner service on its own thread for `seconds`, plus a test participant that publishes
/// poses continuously (they are best effort, like localization's) and collects plans.
class PlannerHarness {
 public:
  PlannerHarness(PlannerConfig config, std::map<std::uint32_t, Eigen::Vector2d> poses,
                 double seconds)
      : participant_(participant_options()),
        poses_writer_(participant_, swarm::dds::topics::kPoses),
        targets_writer_(participant_, swarm::dds::topics::kTargets),
        plans_reader_(
            participant_, swarm::dds::topics::kPlans,
            [this](const swarm::msg::IterationPlan& p, const eprosima::fastdds::dds::SampleInfo&) {
              std::lock_guard<std::mutex> lock(mutex_);
              plans_.push_back(p);
            }) {
    options_.domain = test_domain();
    options_.duration_s = seconds;
    options_.run_id = "planner-dds-test";
    service_ = std::thread([this, config] { summary_ = PlannerService(config, options_).run(); });
    pose_thread_ = std::thread([this, poses] {
      while (!stop_) {
        for (const auto& [id, p] : poses) {
          swarm::msg::RobotPose pose;
          pose.robot_id(id);
          pose.x_mm(p.x());
          pose.y_mm(p.y());
          pose.source("sim");
          poses_writer_.write(pose);
        }
        std::this_thread::sleep_for(20ms);
      }
    });
  }
  ~PlannerHarness() {
    stop_ = true;
    pose_thread_.join();
    service_.join();
  }

  void publish(const swarm::msg::IterationTargets& t) { targets_writer_.write(t); }
  std::optional<swarm::msg::IterationPlan> wait_for_plan(std::uint32_t iteration,
                                                         std::chrono::milliseconds timeout) {
    std::optional<swarm::msg::IterationPlan> found;
    swarm::dds::wait_until(
        [&] {
          std::lock_guard<std::mutex> lock(mutex_);
          for (const auto& p : plans_) {
            if (p.iteration() == iteration) found = p;
          }
          return found.has_value();
        },
        timeout);
    return found;
  }
  std::size_t plans_received() {
    std::lock_guard<std::mutex> lock(mutex_);
    return plans_.size();
  }
  PlannerSummary summary() const { return summary_; }

 private:
  static swarm::dds::ParticipantOptions participant_options() {
    swarm::dds::ParticipantOptions o;
    o.domain_id = test_domain();
    o.name = "planner-test";
    return o;
  }
  swarm::dds::Participant participant_;
  swarm::dds::Writer<swarm::msg::RobotPose> poses_writer_;
  swarm::dds::Writer<swarm::msg::IterationTargets> targets_writer_;
  std::mutex mutex_;
  std::vector<swarm::msg::IterationPlan> plans_;
  swarm::dds::Reader<swarm::msg::IterationPlan> plans_reader_;
  swarm::service::CommonOptions options_;
  std::atomic<bool> stop_{false};
  PlannerSummary summary_;
  std::thread service_, pose_thread_;
};

Eigen::Vector2d goal(const swarm::msg::RobotPlan& p) { return {p.goal().x_mm(), p.goal().y_mm()}; }

TEST(PlannerDds, TargetsAndPosesInPlanOutWithTheExpectedGoals) {
  auto config = test::config_from("{" + test::world_json(false) + R"(, "collision_avoidance": false,
                                   "pose_wait_ms": 3000})");
  PlannerHarness h(config, {{1, {1100, 400}}, {2, {2600, 400}}, {3, {3900, 400}}}, 4.0);
  h.publish(test::targets(0, {{1, {500, 4500}}, {2, {2500, 2500}}, {3, {5000, 5000}}}));
  const auto plan = h.wait_for_plan(0, 3000ms);
  ASSERT_TRUE(plan.has_value());
  EXPECT_EQ(plan->header().run_id().to_string(), "planner-dds-test");
  ASSERT_EQ(plan->plans().size(), 3u);
  EXPECT_EQ(goal(plan->plans()[0]), Eigen::Vector2d(500, 4500));
  EXPECT_EQ(goal(plan->plans()[1]), Eigen::Vector2d(2500, 2500));
  EXPECT_EQ(goal(plan->plans()[2]), Eigen::Vector2d(5000, 5000));
  // Paths start at the robots' poses, not their world starts.
  EXPECT_EQ(plan->plans()[0].waypoints().front().x_mm(), 1100.0);
  EXPECT_EQ(plan->plans()[2].waypoints().front().x_mm(), 3900.0);
  // The same iteration again (an optimizer re-publishing after a restart) is not planned twice.
  h.publish(test::targets(0, {{1, {600, 4500}}, {2, {2500, 2500}}, {3, {5000, 5000}}}));
  h.publish(test::targets(1, {{1, {700, 700}}, {2, {2500, 2500}}, {3, {5000, 5000}}}));
  const auto next = h.wait_for_plan(1, 3000ms);
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(goal(next->plans()[0]), Eigen::Vector2d(700, 700));
  EXPECT_EQ(h.plans_received(), 2u);
}

TEST(PlannerDds, IterationsStartWhereTheTargetsSayTheRobotsStand) {
  // The poses still show the robots at their starts (as a lagging localization would); the
  // targets say where they really stopped: plans start there, at once (no status is waited
  // for). Targets without starts are planned from the poses.
  auto config =
      test::config_from("{" + test::world_json(false) + R"(, "collision_avoidance": false})");
  PlannerHarness h(config, {{1, {1100, 400}}, {2, {2600, 400}}, {3, {3900, 400}}}, 6.0);
  const auto sent1 = std::chrono::steady_clock::now();
  h.publish(
      test::with_starts(test::targets(1, {{1, {500, 4500}}, {2, {2500, 2500}}, {3, {4000, 4000}}}),
                        {{1, {1500, 1500}}, {2, {2500, 1600}}, {3, {3500, 1700}}}));
  const auto plan = h.wait_for_plan(1, 3000ms);
  ASSERT_TRUE(plan.has_value());
  EXPECT_LT(std::chrono::steady_clock::now() - sent1, 900ms);  // nothing else waited for
  ASSERT_EQ(plan->plans().size(), 3u);
  EXPECT_EQ(plan->plans()[0].waypoints().front().x_mm(), 1500.0);
  EXPECT_EQ(plan->plans()[1].waypoints().front().y_mm(), 1600.0);
  EXPECT_EQ(plan->plans()[2].waypoints().front().x_mm(), 3500.0);

  h.publish(test::targets(2, {{1, {600, 4500}}, {2, {2500, 2600}}, {3, {4000, 4100}}}));
  const auto next = h.wait_for_plan(2, 3000ms);
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(next->plans()[0].waypoints().front().x_mm(), 1100.0);  // from the poses
  EXPECT_EQ(next->plans()[2].waypoints().front().x_mm(), 3900.0);
}

TEST(PlannerDds, TargetInsideAnObstacleOfTheDefaultMapGetsAGoalOutsideIt) {
  auto config = test::config_from("{" + test::world_json(true) + R"(, "strategy": "strategy1"})");
  const planning::PlanningProblem problem(*config.world.obstacles, config.options);
  PlannerHarness h(config, {{1, {1000, 300}}, {2, {2500, 300}}, {3, {4000, 300}}}, 4.0);
  // (2500, 1100) lies inside the south triangle.
  h.publish(test::targets(0, {{1, {1000, 1000}}, {2, {2500, 1100}}, {3, {-50, 100}}}));
  const auto plan = h.wait_for_plan(0, 3000ms);
  ASSERT_TRUE(plan.has_value());
  ASSERT_EQ(plan->plans().size(), 3u);
  const auto& inside = plan->plans()[1];
  EXPECT_EQ(inside.robot_id(), 2u);
  EXPECT_GT((goal(inside) - Eigen::Vector2d(2500, 1100)).norm(), 1.0);
  EXPECT_TRUE(problem.point_is_free(goal(inside))) << goal(inside).transpose();
  EXPECT_EQ(inside.decision(), swarm::msg::DECISION_RANDOM_STEP);
  // The target outside the arena holds its robot where it is.
  EXPECT_EQ(goal(plan->plans()[2]), Eigen::Vector2d(4000, 300));
  EXPECT_EQ(plan->plans()[2].reason().to_string().rfind("rejected: ", 0), 0u);
}

}  // namespace
}  // namespace swarm::planner
