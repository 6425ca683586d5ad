#include "swarm/gateway/pose_safety.hpp"

namespace swarm::gateway {

PoseSafety::PoseSafety(const std::vector<std::uint32_t>& robot_ids, std::int64_t stale_ns,
                       bool require_poses)
    : stale_ns_(stale_ns), require_poses_(require_poses) {
  for (const auto id : robot_ids) robots_[id];
}

bool PoseSafety::on_pose(std::uint32_t robot_id, std::int64_t wall_ns) {
  auto it = robots_.find(robot_id);
  if (it == robots_.end()) return false;
  it->second.seen = true;
  if (wall_ns > it->second.last_ns) it->second.last_ns = wall_ns;
  return true;
}

void PoseSafety::ignore(std::uint32_t robot_id) {
  auto it = robots_.find(robot_id);
  if (it != robots_.end()) it->second.ignored = true;
}

SafetyVerdict PoseSafety::check(std::int64_t wall_ns) const {
  SafetyVerdict v;
  std::string stale, unseen;
  int stale_count = 0, unseen_count = 0;
  for (const auto& [id, e] : robots_) {
    if (e.ignored) continue;
    if (!e.seen) {
      if (!require_poses_) continue;
      if (unseen_count++ == 0) unseen = std::to_string(id);
    } else if (wall_ns - e.last_ns > stale_ns_) {
      if (stale_count++ == 0) {
        stale =
            std::to_string(id) + " for " + std::to_string((wall_ns - e.last_ns) / 1000000) + " ms";
      }
    }
  }
  if (stale_count > 0) {
    v.safe = false;
    v.reason = "stale poses: no pose of robot " + stale +
               (stale_count > 1 ? " (and " + std::to_string(stale_count - 1) + " more)" : "");
  } else if (unseen_count > 0) {
    v.safe = false;
    v.waiting_for_first_poses = true;
    v.reason = "waiting for poses: none yet of robot " + unseen +
               (unseen_count > 1 ? " (and " + std::to_string(unseen_count - 1) + " more)" : "");
  }
  return v;
}

}  // namespace swarm::gateway
