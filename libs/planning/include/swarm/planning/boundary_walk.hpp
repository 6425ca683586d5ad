#pragma once
// Strategy 2's walk round an obstacle (Bug 1, paper section IV-A) as a robot drives it: from the
// point where its step left the free region, once round the expanded boundary, stopping at the
// sample points, and then, from the loop's end, the shorter way back along the loop to the first
// strongest reading. In process the readings come from the field at plan time; on the lab's robots
// the gateway drives the legs, the rssi service measures at each stop, and the same leave rule
// decides from those readings, so both take the same path for the same readings.
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace swarm::planning {

struct LoopWalk {
  /// The loop: loop.front() is the exit point, loop.back() the end of one full circuit.
  std::vector<Eigen::Vector2d> loop;
  /// Sample points on the loop in walking order; sample 0 lies at the exit point (arc 0).
  std::vector<Eigen::Vector2d> sample_points;
  /// Arc length of each sample point from loop.front(), increasing.
  std::vector<double> sample_arcs_mm;
  double length_mm = 0.0;  ///< the loop's length (the expanded boundary's perimeter)
};

/// The legs a measuring robot drives round the loop: leg k (k >= 1) runs from sample point k-1 to
/// sample point k (ending exactly there); the last leg runs from the last sample point to
/// loop.back(). Leg 0 is empty: sample 0 is where the robot meets the loop. size = samples + 1.
std::vector<std::vector<Eigen::Vector2d>> loop_legs(const LoopWalk& walk);

struct LeaveChoice {
  std::size_t sample = 0;  ///< the sample point the robot leaves at
  bool forward = true;     ///< walked in the loop's direction (else back against it)
  /// From loop.back() (not included) to the sample point (included, exactly).
  std::vector<Eigen::Vector2d> path;
  bool measured = false;  ///< false: no reading at all, the robot leaves where it met the loop
};

/// Bug 1's leave rule: the first of the strongest readings (points without one are skipped; with
/// none, sample 0), reached from the loop's end the shorter way (forward on a tie).
LeaveChoice leave_at_strongest(const LoopWalk& walk,
                               const std::vector<std::optional<double>>& readings_dbm);

/// The walk with only the sample points a robot may leave at without coming within `clearance_mm`
/// of `paths` (the polylines of the robots that move after it, each ending where that robot
/// stands): its loop was planned clear of every robot standing during its turn, but not of later
/// movers. Sample 0, the loop's end the plan was made with, is always kept.
LoopWalk leave_points_clear_of(const LoopWalk& walk,
                               const std::vector<const std::vector<Eigen::Vector2d>*>& paths,
                               double clearance_mm);

}  // namespace swarm::planning
