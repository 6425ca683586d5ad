#pragma once
// Executes IterationPlans on a backend, the same for every backend (docs/protocol.md, steps 3-4):
// - Idempotence: the plan of iteration i runs once; a plan whose iteration is not newer than the
//   newest one started is ignored (a restarted planner re-sends its latest plan).
// - Validation per robot: a plan for an unknown robot, a second plan for the same robot, or one
//   with any waypoint or goal outside the arena or not finite is rejected. A rejected (known)
//   robot stays where it is and reports ARRIVED there for the iteration, so the search goes on and
//   no robot is ever driven outside the arena.
// - Slots: a robot of move_slot k starts once every robot of the plan with a lower slot is done
//   (arrived, faulty or dead); slot 0 robots start together at once.
// - Safety: while halted, robots that would move report STOPPED (with the cause) and stand still;
//   they go back to MOVING / WAITING when released.
// - Measured walks (Strategy 2 on the robot's own sensor): the robot drives to its loop and round
//   it leg by leg, standing SAMPLING at each sample point until its reading arrives (or the
//   reading timeout passes: the point stays unmeasured), then leaves at the strongest reading the
//   shorter way along the loop and reports ARRIVED there. It holds up later slots all the while.
// - A robot the backend reports not alive (sim fault injection) gets no status any more and no
//   longer holds up later slots; a robot reported faulty gets one ROBOT_FAULT.
// Not thread-safe: the service calls it from its loop only.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "swarm/field/field.hpp"
#include "swarm/gateway/backend.hpp"
#include "swarm/gateway/types.hpp"

namespace swarm::gateway {

struct Rejection {
  std::uint32_t robot_id = 0;
  std::string reason;
};

struct AcceptOutcome {
  bool started = false;             ///< false: ignored (not newer than the newest iteration)
  std::vector<Rejection> rejected;  ///< robots whose plan was refused
};

class PlanExecutor {
 public:
  /// The robots are the backend's; their first status (IDLE) is queued at once. A robot standing
  /// at a walk's sample point waits at most reading_timeout_ns (steady clock) for its reading.
  PlanExecutor(RobotBackend& backend, field::Bounds arena,
               std::int64_t reading_timeout_ns = 10'000'000'000);

  AcceptOutcome accept(const PlanInput& plan);
  /// Safety stop (true) or release (false); `reason` goes into the STOPPED status detail.
  void set_halted(bool halted, const std::string& reason);
  /// After every backend step: arrivals, faults, deaths, slot releases.
  void update();
  /// A reading of a measured walk; one for a point the robot does not stand at is ignored
  /// (false).
  bool on_reading(const WalkReading& reading);
  /// Robots that waited for a reading longer than the timeout go on without it; now_ns is the
  /// steady clock. Returns the robots that gave up a reading.
  std::vector<std::uint32_t> expire_readings(std::int64_t now_ns);

  /// Status changes since the last call, in the order they happened.
  std::vector<StatusUpdate> take_updates();
  /// The current status of every robot that still reports (progress messages).
  std::vector<StatusUpdate> snapshot(bool moving_only) const;

  bool halted() const { return halted_; }
  /// A robot is driving now (not halted): the afap clock integrates instead of idling.
  bool any_moving() const;
  std::optional<std::uint32_t> newest_iteration() const { return newest_; }
  /// Robots gone silent or faulty (the safety watch no longer waits for their poses).
  std::vector<std::uint32_t> lost_robots() const;

 private:
  enum class Phase { kIdle, kWaiting, kMoving, kSampling, kArrived, kFault, kDead };
  /// A measured walk in progress: legs[0] reaches the loop (sample 0), legs[k] sample k, the last
  /// leg the loop's end; then the leave path.
  struct Walk {
    planning::LoopWalk loop;
    std::vector<std::vector<Eigen::Vector2d>> legs;
    std::size_t leg = 0;  ///< the leg being driven; while Sampling, the sample point's index
    std::vector<std::optional<double>> readings;
    std::int64_t sampling_since_ns = -1;  ///< -1: the timeout's clock starts at the next check
    bool leaving = false;
  };
  struct Robot {
    Phase phase = Phase::kIdle;
    std::uint32_t iteration = 0;
    std::uint32_t slot = 0;
    bool in_plan = false;  // part of the newest plan
    std::vector<Eigen::Vector2d> path;
    double odometer_at_start = 0.0;
    Eigen::Vector2d executed = Eigen::Vector2d::Zero();
    std::string detail;
    std::optional<Walk> walk;
  };

  StatusUpdate status_of(std::uint32_t id, const Robot& robot) const;
  void emit(std::uint32_t id);
  void start(std::uint32_t id, Robot& robot);
  /// Starts the robots whose slot is open; returns their ids.
  std::set<std::uint32_t> release_slots_started();
  void watch_health();
  /// A robot of a measured walk ended a leg: sample, go round, or leave.
  void end_leg(std::uint32_t id, Robot& robot);
  void next_leg(std::uint32_t id, Robot& robot, std::optional<double> reading);
  std::optional<std::string> invalid_reason(const RobotPlanInput& plan) const;

  RobotBackend& backend_;
  field::Bounds arena_;
  std::int64_t reading_timeout_ns_;
  std::map<std::uint32_t, Robot> robots_;
  std::optional<std::uint32_t> newest_;
  bool halted_ = false;
  std::string halt_reason_;
  std::vector<StatusUpdate> updates_;
};

}  // namespace swarm::gateway
