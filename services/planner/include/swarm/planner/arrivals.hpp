#pragma once
// Where each robot came to rest, as the gateway reported it (RobotStatus ROBOT_ARRIVED: the
// executed position, the very point the robot sampled at and the optimizer was told). The planner
// plans iteration i from these positions of iteration i - 1, not from the latest localization
// pose: with a fast simulation clock a pose can be many simulated seconds old when the targets
// come (localization republishes at its own wall-clock rate), and a plan from there starts where
// the robot no longer is. On real robots the two agree to within the tracker's noise, since a robot
// stands still between its arrival and its next plan.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "swarm/planner/iteration_planner.hpp"

namespace swarm::planner {

class ArrivalBook {
 public:
  /// A robot's status: kept when it is an arrival of `run_id` with a finite position and an
  /// iteration not older than the robot's newest arrival (statuses may come twice or late).
  void on_arrival(const std::string& run_id, std::uint32_t robot_id, std::uint32_t iteration,
                  const Eigen::Vector2d& position);

  /// The robots among `robots` with no arrival of `run_id` at iteration - 1 or later (none for
  /// iteration 0: the placement starts from the world's starts and the first poses).
  std::vector<std::uint32_t> missing(const std::string& run_id, std::uint32_t iteration,
                                     const std::vector<std::uint32_t>& robots) const;

  /// For the targets of `iteration`: replaces the position of every robot with an arrival of
  /// `run_id` at iteration - 1 or later by that arrival (an older arrival says less than the latest
  /// pose: the robot has moved since); returns how many it replaced.
  int apply(const std::string& run_id, std::uint32_t iteration, Positions& positions) const;

 private:
  struct Arrival {
    std::uint32_t iteration = 0;
    Eigen::Vector2d position;
  };
  std::string run_id_;  // arrivals of one run at a time: a new run id starts afresh
  std::map<std::uint32_t, Arrival> arrivals_;
};

}  // namespace swarm::planner
