#include "swarm/devices/pose_stale_guard.hpp"

#include "swarm/core/error.hpp"

namespace swarm::devices {
namespace {

/// "3" or "3 (and 2 more)": the first robot of a list and how many others there are.
std::string first_and_count(const std::string& first, int count) {
  return first + (count > 1 ? " (and " + std::to_string(count - 1) + " more)" : "");
}

}  // namespace

PoseStaleGuard::PoseStaleGuard(const std::vector<std::uint32_t>& robot_ids, std::int64_t stale_ns,
                               bool require_poses)
    : stale_ns_(stale_ns), require_poses_(require_poses) {
  if (stale_ns_ <= 0) {
    throw_input_error("stale guard", "stale_ns", "must be > 0", std::to_string(stale_ns_));
  }
  for (const auto id : robot_ids) robots_[id];
}

bool PoseStaleGuard::on_pose(std::uint32_t robot_id, std::int64_t now_ns) {
  auto it = robots_.find(robot_id);
  if (it == robots_.end()) return false;
  it->second.seen = true;
  if (now_ns > it->second.last_ns) it->second.last_ns = now_ns;
  return true;
}

void PoseStaleGuard::ignore(std::uint32_t robot_id) {
  auto it = robots_.find(robot_id);
  if (it != robots_.end()) it->second.ignored = true;
}

StaleVerdict PoseStaleGuard::check(std::int64_t now_ns) const {
  StaleVerdict v;
  std::string stale, unseen;
  int stale_count = 0, unseen_count = 0;
  for (const auto& [id, e] : robots_) {
    if (e.ignored) continue;
    if (!e.seen) {
      if (!require_poses_) continue;
      if (unseen_count++ == 0) unseen = std::to_string(id);
    } else if (now_ns - e.last_ns > stale_ns_) {
      if (stale_count++ == 0) {
        stale =
            std::to_string(id) + " for " + std::to_string((now_ns - e.last_ns) / 1000000) + " ms";
      }
    }
  }
  if (stale_count > 0) {
    v.safe = false;
    v.reason = "stale poses: no pose of robot " + first_and_count(stale, stale_count);
  } else if (unseen_count > 0) {
    v.safe = false;
    v.waiting_for_first_poses = true;
    v.reason = "waiting for poses: none yet of robot " + first_and_count(unseen, unseen_count);
  }
  return v;
}

}  // namespace swarm::devices
