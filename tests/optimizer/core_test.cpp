// OptimizerCore without DDS: the iteration flow, equality with swarm-experiment's runner, the
// barrier, faults, rejections and resume.
#include "swarm/optimizer/core.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core_fixture.hpp"
#include "swarm/core/error.hpp"
#include "swarm/experiment/runner.hpp"
#include "swarm/optimizer/state_file.hpp"

namespace swarm::optimizer {
namespace {

using test::ideal_samples;
using test::kSecond;
using test::sample_at;

struct Trail {
  std::vector<swarm::msg::SwarmState> states;
  std::vector<swarm::msg::IterationTargets> targets;
};

/// Feeds ideal samples of each targets message back until the run ends or `max_states` states.
Trail drive(OptimizerCore& core, const swarm::world::World& w, swarm::msg::IterationTargets first,
            bool reverse = false, std::size_t max_states = SIZE_MAX) {
  Trail run;
  run.targets.push_back(first);
  std::int64_t t = 0;
  while (!core.finished() && run.states.size() < max_states) {
    Output out;
    for (const auto& s : ideal_samples(w, run.targets.back(), reverse)) {
      EXPECT_EQ(core.on_sample(s, t, out), Verdict::kAccepted);
    }
    t += kSecond;
    if (!out.state) {
      ADD_FAILURE() << "no state after a complete iteration";
      break;
    }
    run.states.push_back(*out.state);
    if (out.targets) run.targets.push_back(*out.targets);
  }
  return run;
}

TEST(OptimizerCore, IterationFlowStateAfterTheLastSampleThenNextTargets) {
  const auto config = test::set2_config();
  OptimizerCore core(test::core_options(config));
  const auto t0 = core.issue_targets(0);
  EXPECT_EQ(t0.iteration(), 0u);
  ASSERT_EQ(t0.targets().size(), 5u);
  EXPECT_EQ(t0.header().run_id().to_string(), "test-run");
  const pso::Engine fresh(config.params, config.box(), config.engine_seed());
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(t0.targets()[k].robot_id(), config.world.robots[k].id);
    EXPECT_EQ(t0.targets()[k].target().x_mm(), fresh.target(k).x());
    EXPECT_EQ(t0.targets()[k].target().y_mm(), fresh.target(k).y());
  }
  const auto samples = ideal_samples(config.world, t0);
  Output out;
  for (int k = 0; k < 4; ++k) EXPECT_EQ(core.on_sample(samples[k], 5, out), Verdict::kAccepted);
  EXPECT_TRUE(out.empty()) << "nothing is published before every robot reported";
  EXPECT_EQ(core.reported_count(), 4);
  EXPECT_EQ(core.on_sample(samples[4], 7, out), Verdict::kAccepted);
  ASSERT_TRUE(out.state);
  ASSERT_TRUE(out.targets);
  EXPECT_EQ(out.state->iteration(), 0u);
  EXPECT_EQ(out.state->termination(), swarm::msg::TERMINATION_RUNNING);
  EXPECT_EQ(out.state->variant().to_string(), "inertia");
  EXPECT_EQ(out.state->topology().to_string(), "full");
  EXPECT_EQ(out.state->header().stamp_ns(), 7);
  ASSERT_EQ(out.state->particles().size(), 5u);
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& s : samples) best = std::max(best, s.rssi_dbm());
  EXPECT_EQ(out.state->gbest_dbm(), best);
  EXPECT_FALSE(out.state->engine_state_json().empty());
  EXPECT_NE(out.state->parameters_json().to_string().find("\"w\":3"), std::string::npos)
      << out.state->parameters_json();
  EXPECT_EQ(out.targets->iteration(), 1u);
  EXPECT_EQ(out.targets->targets().size(), 5u);
  EXPECT_EQ(core.reported_count(), 0);
}

TEST(OptimizerCore, TargetsCarryWhereEachRobotStarts) {
  // Iteration 0 starts from the world's starts; every later iteration from the position the
  // robot sampled at (a robot that stopped short starts from where it stopped, not its target).
  const auto config = test::set2_config();
  OptimizerCore core(test::core_options(config));
  const auto t0 = core.issue_targets(0);
  for (int k = 0; k < 5; ++k) {
    ASSERT_TRUE(t0.targets()[k].has_start());
    EXPECT_EQ(t0.targets()[k].start().x_mm(), config.world.robots[k].start_mm.x());
    EXPECT_EQ(t0.targets()[k].start().y_mm(), config.world.robots[k].start_mm.y());
  }
  auto samples = ideal_samples(config.world, t0);
  samples[2].position().x_mm(samples[2].position().x_mm() - 37.5);  // robot 3 stopped short
  Output out;
  for (const auto& s : samples) EXPECT_EQ(core.on_sample(s, 1, out), Verdict::kAccepted);
  ASSERT_TRUE(out.targets);
  for (int k = 0; k < 5; ++k) {
    const auto& t = out.targets->targets()[k];
    ASSERT_TRUE(t.has_start());
    EXPECT_EQ(t.start().x_mm(), samples[k].position().x_mm()) << "robot " << t.robot_id();
    EXPECT_EQ(t.start().y_mm(), samples[k].position().y_mm()) << "robot " << t.robot_id();
  }
  // Without the world's starts the placement carries none (the planner then reads the poses).
  auto bare = test::core_options(config);
  bare.starts.clear();
  OptimizerCore without(bare);
  // Kept in a local: a range-for over a member of the returned temporary reads it after its end.
  const auto placement = without.issue_targets(0);
  for (const auto& t : placement.targets()) EXPECT_FALSE(t.has_start());
  bare.starts.resize(2);
  EXPECT_THROW(OptimizerCore{bare}, InputError);
}

TEST(OptimizerCore, IdealLoopEqualsTheExperimentRunnersRunZero) {
  // The DDS closed loop with ideal robots must be swarm-experiment's run 0 of the world's seed.
  const auto config = test::set2_config();
  experiment::RunWorkspace ws(config.params, *config.world.field, nullptr);
  experiment::RunTrace trace;
  const experiment::RunResult expected = ws.run(pso::run_seed(config.world.seed, 0), &trace);

  for (const bool reverse : {false, true}) {  // arrival order must not matter
    OptimizerCore core(test::core_options(config));
    const Trail run = drive(core, config.world, core.issue_targets(0), reverse);
    ASSERT_TRUE(core.finished());
    ASSERT_EQ(run.states.size(), trace.gbest_db.size());
    for (std::size_t i = 0; i < run.states.size(); ++i) {
      EXPECT_EQ(run.states[i].iteration(), i);
      EXPECT_EQ(run.states[i].gbest_dbm(), -trace.gbest_db[i]) << "iteration " << i;
      for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(run.states[i].particles()[k].position().x_mm(), trace.paths[k][i].x());
        EXPECT_EQ(run.states[i].particles()[k].position().y_mm(), trace.paths[k][i].y());
      }
    }
    const auto& last = run.states.back();
    EXPECT_EQ(last.termination(), swarm::msg::TERMINATION_STALLED);
    EXPECT_EQ(last.iteration(), static_cast<std::uint32_t>(expected.iterations));
    EXPECT_EQ(last.gbest().x_mm(), expected.gbest_mm.x());
    EXPECT_EQ(last.gbest().y_mm(), expected.gbest_mm.y());
    EXPECT_NE(last.termination_detail().to_string().find("unchanged for 20 iterations"),
              std::string::npos)
        << last.termination_detail().to_string();
  }
}

// On the flat's floor map the surrogate's targets are where a robot can stand (free after its
// radius, on the floor it starts on) in every iteration, and after a resume from the swarm state
// too: the floor is attached to the restored engine.
TEST(OptimizerCore, OnAFloorMapTheSurrogatesTargetsAreOnReachableFloor) {
  const std::string shared(SWARM_SHARED_DIR);
  const auto config = parse_config(ConfigNode::parse(
      R"({"pso": {"variant": "surrogate", "v_max": 500},
          "world": {"field": {"type": "survey", "file": ")" +
          shared + R"(/data/surveys/flat-ble-a1.csv"},
                    "obstacles": ")" +
          shared + R"(/data/maps/flat.yaml", "seed": 3},
          "run_id": "test-run"})",
      "test config"));
  const auto options = test::core_options(config);
  ASSERT_TRUE(options.floor);
  OptimizerCore core(options);
  // Iteration 0's random placement is the planner's to repair: the robots sample where they start.
  swarm::msg::IterationTargets targets = core.issue_targets(0);
  Output out;
  for (std::size_t k = 0; k < config.world.robots.size(); ++k) {
    const auto& r = config.world.robots[k];
    core.on_sample(sample_at(config.world, r.id, 0, r.start_mm.x(), r.start_mm.y()), 0, out);
  }
  ASSERT_TRUE(out.targets);
  std::int64_t t = kSecond;
  int checked = 0;
  std::optional<swarm::msg::SwarmState> midway;
  while (!core.finished() && out.targets) {
    targets = *out.targets;
    for (const auto& target : targets.targets()) {
      const Eigen::Vector2d p(target.target().x_mm(), target.target().y_mm());
      EXPECT_TRUE(options.floor->point_is_free(p))
          << "iteration " << targets.iteration() << ": " << p.transpose();
      ++checked;
    }
    out = Output{};
    for (const auto& sample : ideal_samples(config.world, targets)) core.on_sample(sample, t, out);
    t += kSecond;
    if (out.state && out.state->iteration() == 10) midway = out.state;
  }
  EXPECT_GT(checked, 50);
  ASSERT_TRUE(midway);
  OptimizerCore resumed(options);
  const auto refused = resumed.resume(*midway);
  ASSERT_FALSE(refused) << *refused;
  const auto next = resumed.issue_targets(0);
  for (const auto& target : next.targets()) {
    EXPECT_TRUE(options.floor->point_is_free({target.target().x_mm(), target.target().y_mm()}));
  }
}

TEST(OptimizerCore, BarrierTimeoutMarksTheMissingRobotLostAndTheRunGoesOn) {
  const auto config = test::set2_config();  // barrier 30 s
  OptimizerCore core(test::core_options(config));
  const auto t0 = core.issue_targets(100 * kSecond);
  auto samples = ideal_samples(config.world, t0);
  Output out;
  for (int k = 0; k < 4; ++k) core.on_sample(samples[k], 101 * kSecond, out);
  core.on_time(129 * kSecond, out);
  EXPECT_TRUE(out.empty());
  core.on_time(130 * kSecond, out);
  ASSERT_EQ(out.losses.size(), 1u);
  EXPECT_TRUE(out.events.empty());
  EXPECT_NE(out.losses[0].find("robot 5 lost at iteration 0"), std::string::npos) << out.losses[0];
  ASSERT_TRUE(out.state);
  const auto& lost = out.state->particles()[4];
  EXPECT_FALSE(lost.alive());
  EXPECT_EQ(lost.lost_at_iteration(), 0u);
  EXPECT_TRUE(out.state->particles()[0].alive());
  ASSERT_TRUE(out.targets);
  EXPECT_EQ(out.targets->iteration(), 1u);
  ASSERT_EQ(out.targets->targets().size(), 4u);
  for (const auto& t : out.targets->targets()) EXPECT_NE(t.robot_id(), 5u);
  // A late sample of the lost robot is refused; the others carry the run to its end.
  Output late;
  EXPECT_EQ(core.on_sample(sample_at(config.world, 5, 1, 100, 100), 131 * kSecond, late),
            Verdict::kRobotLost);
  const Trail rest = drive(core, config.world, *out.targets);
  ASSERT_TRUE(core.finished());
  EXPECT_EQ(rest.states.back().termination(), swarm::msg::TERMINATION_STALLED);
  EXPECT_FALSE(rest.states.back().particles()[4].alive());
  for (const auto& t : rest.targets) EXPECT_EQ(t.targets().size(), 4u);
}

// Sequential moves of a large swarm take longer than any fixed barrier: while the gateway reports
// robots of the iteration waiting, moving or arriving, the barrier stays open; once the swarm stops
// making progress, the robots that have not reported are lost one margin later.
TEST(OptimizerCore, BarrierStaysOpenWhileTheSwarmMakesProgressAndClosesAMarginAfter) {
  const auto config = test::set2_config();  // barrier 30 s
  OptimizerCore core(test::core_options(config));
  const auto t0 = core.issue_targets(100 * kSecond);
  auto samples = ideal_samples(config.world, t0);
  Output out;
  for (int k = 0; k < 3; ++k) core.on_sample(samples[k], 101 * kSecond, out);
  swarm::msg::RobotStatus status;
  status.header().run_id("test-run");
  status.iteration(0);
  status.robot_id(4);
  status.state(swarm::msg::ROBOT_MOVING);
  for (int t = 110; t <= 200; t += 10) {  // robot 4 drives on, robot 5 waits for its slot
    core.on_time(t * kSecond, out);
    EXPECT_EQ(core.on_status(status, t * kSecond, out), Verdict::kAccepted);
  }
  status.state(swarm::msg::ROBOT_ARRIVED);
  core.on_status(status, 205 * kSecond, out);
  // A status of another iteration is no progress of this one.
  status.iteration(7);
  status.state(swarm::msg::ROBOT_MOVING);
  core.on_status(status, 230 * kSecond, out);
  core.on_time(234 * kSecond, out);
  EXPECT_TRUE(out.empty()) << "lost while the swarm was still moving";
  core.on_time(235 * kSecond, out);
  ASSERT_EQ(out.losses.size(), 2u);
  EXPECT_NE(out.losses[0].find("robot 4 lost at iteration 0"), std::string::npos) << out.losses[0];
  EXPECT_NE(out.losses[1].find("last progress at t=205.000 s"), std::string::npos) << out.losses[1];
  ASSERT_TRUE(out.state);
  EXPECT_FALSE(out.state->particles()[3].alive());
  EXPECT_FALSE(out.state->particles()[4].alive());
}

swarm::msg::RobotPlan robot_plan(std::uint32_t robot, double length_mm, std::uint32_t slot,
                                 int sample_points = 0) {
  swarm::msg::RobotPlan rp;
  rp.robot_id(robot);
  rp.path_length_mm(length_mm);
  rp.move_slot(slot);
  for (int i = 0; i < sample_points; ++i) rp.sample_points().push_back(swarm::msg::Point2());
  return rp;
}

TEST(OptimizerCore, PlanMovesTakeTheLongestOfEachSlotOneSlotAfterAnother) {
  swarm::msg::IterationPlan plan;
  plan.sequential(false);
  plan.plans().push_back(robot_plan(1, 1000, 0));
  plan.plans().push_back(robot_plan(2, 3000, 0));
  EXPECT_EQ(plan_moves_ns(plan, 100.0), 30 * kSecond);  // all at once: the longest
  plan.sequential(true);
  plan.plans().push_back(robot_plan(3, 500, 1, 4));  // 5 s, then 4 readings of a second
  plan.plans().push_back(robot_plan(4, 2000, 2));
  EXPECT_EQ(plan_moves_ns(plan, 100.0), (30 + 9 + 20) * kSecond);
}

// The gateway reports robot 5 moving for ever (a stuck wheel, a controller that never arrives):
// progress alone would keep the barrier open; the plan's timed moves close it.
std::vector<std::string> losses_with_a_robot_that_never_arrives(double speed_mm_s, int until_s) {
  auto config = test::set2_config();  // barrier 30 s
  config.robot_speed_mm_s = speed_mm_s;
  config.plan_time_factor = 2.0;
  OptimizerCore core(test::core_options(config));
  const auto t0 = core.issue_targets(100 * kSecond);
  auto samples = ideal_samples(config.world, t0);
  Output out;
  for (int k = 0; k < 4; ++k) core.on_sample(samples[k], 101 * kSecond, out);
  swarm::msg::IterationPlan plan;  // five sequential moves of 1 m: 50 s at 100 mm/s
  plan.header().run_id("test-run");
  plan.iteration(0);
  plan.sequential(true);
  for (std::uint32_t r = 1; r <= 5; ++r) plan.plans().push_back(robot_plan(r, 1000, r));
  EXPECT_EQ(core.on_plan(plan), Verdict::kAccepted);
  plan.iteration(3);
  EXPECT_EQ(core.on_plan(plan), Verdict::kWrongIteration);
  plan.iteration(0);
  plan.header().run_id("other-run");
  EXPECT_EQ(core.on_plan(plan), Verdict::kOtherRun);
  swarm::msg::RobotStatus status;
  status.header().run_id("test-run");
  status.iteration(0);
  status.robot_id(5);
  status.state(swarm::msg::ROBOT_MOVING);
  for (int t = 102; t <= until_s; ++t) {
    core.on_status(status, t * kSecond, out);
    core.on_time(t * kSecond, out);
    if (!out.losses.empty()) {
      out.losses.push_back("at t=" + std::to_string(t));
      break;
    }
  }
  return out.losses;
}

TEST(OptimizerCore, ATimedPlanClosesTheBarrierWhenItsMovesAreOverdueProgressOrNot) {
  // Due by 100 s + 2 x 50 s + the 30 s margin.
  const auto timed = losses_with_a_robot_that_never_arrives(100.0, 400);
  ASSERT_EQ(timed.size(), 2u);
  EXPECT_NE(timed[0].find("robot 5 lost at iteration 0"), std::string::npos) << timed[0];
  EXPECT_NE(timed[0].find("the plan's moves were due by t=230.000 s"), std::string::npos)
      << timed[0];
  EXPECT_EQ(timed[1], "at t=230");
  // Untimed (no robot speed), the same reports keep the barrier open.
  EXPECT_TRUE(losses_with_a_robot_that_never_arrives(0.0, 400).empty());
}

TEST(OptimizerCore, BarrierCountsOnlyTimeTheClockHasShown) {
  const auto config = test::set2_config();
  OptimizerCore core(test::core_options(config));
  core.issue_targets(std::nullopt);  // a sim clock that has not ticked yet
  Output out;
  core.on_time(std::nullopt, out);
  core.on_time(1000 * kSecond, out);  // first tick: the barrier starts here
  core.on_time(1029 * kSecond, out);
  EXPECT_TRUE(out.empty());
  core.on_time(1030 * kSecond, out);
  int lost = 0;
  for (const auto& e : out.losses) lost += e.find("lost at iteration 0") != std::string::npos;
  EXPECT_EQ(lost, 5);
  ASSERT_EQ(out.events.size(), 1u);
  EXPECT_NE(out.events[0].find("run over: every robot lost"), std::string::npos) << out.events[0];
  ASSERT_TRUE(out.state);
  EXPECT_EQ(out.state->termination(), swarm::msg::TERMINATION_NO_ROBOTS);
  EXPECT_TRUE(core.finished());
  EXPECT_FALSE(out.targets);
  EXPECT_NE(out.state->termination_detail().to_string().find("every robot lost"),
            std::string::npos);
}

TEST(OptimizerCore, FaultStatusMarksTheRobotLostAtOnce) {
  const auto config = test::set2_config();
  OptimizerCore core(test::core_options(config));
  const auto t0 = core.issue_targets(0);
  swarm::msg::RobotStatus status;
  status.header().run_id("test-run");
  status.robot_id(3);
  status.state(swarm::msg::ROBOT_MOVING);
  Output out;
  EXPECT_EQ(core.on_status(status, 1, out), Verdict::kAccepted);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(core.live_count(), 5);
  status.state(swarm::msg::ROBOT_FAULT);
  status.detail("no ack after 3 retries");
  EXPECT_EQ(core.on_status(status, 2, out), Verdict::kAccepted);
  EXPECT_EQ(core.live_count(), 4);
  ASSERT_EQ(out.losses.size(), 1u);
  EXPECT_NE(out.losses[0].find("no ack after 3 retries"), std::string::npos);
  EXPECT_FALSE(out.state);  // the others have not reported yet
  Output done;
  for (const auto& s : ideal_samples(config.world, t0)) {
    const Verdict v = core.on_sample(s, 3, done);
    EXPECT_EQ(v, s.robot_id() == 3 ? Verdict::kRobotLost : Verdict::kAccepted);
  }
  ASSERT_TRUE(done.state);
  EXPECT_FALSE(done.state->particles()[2].alive());
  EXPECT_EQ(done.state->particles()[2].lost_at_iteration(), 0u);
  ASSERT_TRUE(done.targets);
  EXPECT_EQ(done.targets->targets().size(), 4u);
}

TEST(OptimizerCore, RejectsBadSamplesAndKeepsGoing) {
  const auto config = test::set2_config();
  OptimizerCore core(test::core_options(config));
  const auto t0 = core.issue_targets(0);
  const auto good = ideal_samples(config.world, t0);
  Output out;
  auto unknown = good[0];
  unknown.robot_id(77);
  EXPECT_EQ(core.on_sample(unknown, 0, out), Verdict::kUnknownRobot);
  auto later = good[0];
  later.iteration(1);
  EXPECT_EQ(core.on_sample(later, 0, out), Verdict::kWrongIteration);
  auto nan = good[0];
  nan.rssi_dbm(std::nan(""));
  EXPECT_EQ(core.on_sample(nan, 0, out), Verdict::kNotFinite);
  auto inf = good[0];
  inf.position().x_mm(std::numeric_limits<double>::infinity());
  EXPECT_EQ(core.on_sample(inf, 0, out), Verdict::kNotFinite);
  auto outside = good[0];
  outside.position().x_mm(config.world.arena.max_x_mm + 500);
  EXPECT_EQ(core.on_sample(outside, 0, out), Verdict::kOutsideArena);
  auto foreign = good[0];
  foreign.header().run_id("another-run");
  EXPECT_EQ(core.on_sample(foreign, 0, out), Verdict::kOtherRun);
  EXPECT_EQ(core.reported_count(), 0);
  EXPECT_EQ(core.on_sample(good[0], 0, out), Verdict::kAccepted);
  auto second = good[0];
  second.rssi_dbm(-1.0);  // a better value must not sneak in
  EXPECT_EQ(core.on_sample(second, 0, out), Verdict::kDuplicate);
  for (std::size_t k = 1; k < good.size(); ++k) core.on_sample(good[k], 0, out);
  ASSERT_TRUE(out.state);
  EXPECT_NE(out.state->gbest_dbm(), -1.0);
  EXPECT_EQ(out.state->particles()[0].pbest_dbm(), good[0].rssi_dbm());
  EXPECT_TRUE(is_rejection(Verdict::kDuplicate));
  EXPECT_FALSE(is_rejection(Verdict::kAccepted));
}

TEST(OptimizerCore, ResumedFromASnapshotContinuesBitIdentically) {
  const auto config = test::set2_config();
  OptimizerCore uninterrupted(test::core_options(config));
  const Trail full = drive(uninterrupted, config.world, uninterrupted.issue_targets(0));
  ASSERT_GT(full.states.size(), 10u);

  for (const std::size_t cut : {std::size_t{1}, std::size_t{7}, full.states.size() / 2}) {
    // "Killed" after the state of iteration cut - 1 was published; a new core resumes from it.
    OptimizerCore first(test::core_options(config));
    const Trail before = drive(first, config.world, first.issue_targets(0), false, cut);
    ASSERT_EQ(before.states.size(), cut);
    Output lost_with_it;
    const auto taken = ideal_samples(config.world, before.targets.back());
    first.on_sample(taken[0], 0, lost_with_it);
    first.on_sample(taken[1], 0, lost_with_it);
    OptimizerCore restarted(test::core_options(config));
    EXPECT_EQ(restarted.resume(before.states.back()), std::nullopt);
    EXPECT_TRUE(restarted.resumed());
    const auto targets = restarted.issue_targets(0);
    EXPECT_EQ(targets.iteration(), full.targets[cut].iteration());
    ASSERT_EQ(targets.targets().size(), full.targets[cut].targets().size());
    for (std::size_t j = 0; j < targets.targets().size(); ++j) {
      EXPECT_EQ(targets.targets()[j].target().x_mm(),
                full.targets[cut].targets()[j].target().x_mm());
      EXPECT_EQ(targets.targets()[j].target().y_mm(),
                full.targets[cut].targets()[j].target().y_mm());
    }
    // Two samples of the current iteration had been taken by the killed one: they come again
    // (transient local), with the rest.
    const Trail after = drive(restarted, config.world, targets);
    ASSERT_EQ(cut + after.states.size(), full.states.size());
    for (std::size_t i = 0; i < after.states.size(); ++i) {
      const auto& a = after.states[i];
      const auto& b = full.states[cut + i];
      EXPECT_EQ(a.iteration(), b.iteration());
      EXPECT_EQ(a.gbest_dbm(), b.gbest_dbm());
      EXPECT_EQ(a.engine_state_json(), b.engine_state_json()) << "iteration " << b.iteration();
    }
    EXPECT_EQ(after.states.back().termination(), full.states.back().termination());
  }
}

TEST(OptimizerCore, ResumeThroughTheStateFileAndAfterALoss) {
  const auto config = test::set2_config();
  auto options = test::core_options(config);
  OptimizerCore first(options);
  const auto t0 = first.issue_targets(0);
  Output out;
  swarm::msg::RobotStatus fault;
  fault.robot_id(2);
  fault.state(swarm::msg::ROBOT_FAULT);
  first.on_status(fault, 0, out);
  for (const auto& s : ideal_samples(config.world, t0)) first.on_sample(s, 0, out);
  Trail rest = drive(first, config.world, *out.targets, false, 3);
  const std::string path = ::testing::TempDir() + "optimizer-state-test.json";
  ASSERT_TRUE(save_state_file(path, rest.states.back()));
  std::string problem;
  const auto loaded = load_state_file(path, &problem);
  ASSERT_TRUE(loaded) << problem;
  OptimizerCore restarted(options);
  ASSERT_EQ(restarted.resume(*loaded), std::nullopt);
  EXPECT_EQ(restarted.live_count(), 4);
  const auto state = restarted.state(0);
  EXPECT_FALSE(state.particles()[1].alive());
  EXPECT_EQ(state.particles()[1].lost_at_iteration(), 0u);
  EXPECT_EQ(state.engine_state_json(), rest.states.back().engine_state_json());
  std::remove(path.c_str());
  EXPECT_FALSE(load_state_file(path, &problem)) << "no file: nothing to resume";
}

TEST(OptimizerCore, RefusesToResumeAnotherRunOrOtherParameters) {
  const auto config = test::set2_config();
  OptimizerCore first(test::core_options(config));
  const Trail run = drive(first, config.world, first.issue_targets(0), false, 2);
  const auto& state = run.states.back();

  auto other_run = test::core_options(config);
  other_run.run_id = "other";
  OptimizerCore a(other_run);
  EXPECT_NE(a.resume(state), std::nullopt);
  EXPECT_FALSE(a.resumed());

  auto other_params = test::core_options(config);
  other_params.params.w = 2.0;
  OptimizerCore b(other_params);
  const auto why = b.resume(state);
  ASSERT_NE(why, std::nullopt);
  EXPECT_NE(why->find("parameters"), std::string::npos) << *why;

  auto broken = state;
  broken.engine_state_json("{\"format\": 1");
  OptimizerCore c(test::core_options(config));
  EXPECT_NE(c.resume(broken), std::nullopt);
  // Refused resumes leave a fresh run: iteration 0 targets.
  EXPECT_EQ(c.issue_targets(0).iteration(), 0u);

  auto lying = state;
  lying.termination(swarm::msg::TERMINATION_STALLED);
  OptimizerCore d(test::core_options(config));
  EXPECT_NE(d.resume(lying), std::nullopt);
}

TEST(OptimizerCore, AFinishedStateIsAdoptedAsOver) {
  const auto config = test::set2_config();
  OptimizerCore first(test::core_options(config));
  const Trail run = drive(first, config.world, first.issue_targets(0));
  OptimizerCore restarted(test::core_options(config));
  ASSERT_EQ(restarted.resume(run.states.back()), std::nullopt);
  EXPECT_TRUE(restarted.finished());
  const auto again = restarted.state(0);
  EXPECT_EQ(again.termination(), swarm::msg::TERMINATION_STALLED);
  EXPECT_EQ(again.termination_detail().to_string(),
            run.states.back().termination_detail().to_string());
  Output out;
  EXPECT_EQ(restarted.on_sample(sample_at(config.world, 1, again.iteration() + 1, 10, 10), 0, out),
            Verdict::kRunFinished);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace swarm::optimizer
