#include "swarm/devices/pose_stale_guard.hpp"

#include "swarm/core/error.hpp"
#include "swarm/devices/robot_commander.hpp"

namespace swarm::devices {

PoseStaleGuard::PoseStaleGuard(StaleGuardConfig config, std::vector<int> robot_ids)
    : config_(config) {
  if (!(config_.max_pose_age_s > 0)) {
    throw_input_error("stale guard", "max_pose_age_s", "must be > 0",
                      std::to_string(config_.max_pose_age_s));
  }
  for (int id : robot_ids) robots_[id] = Entry{};
}

void PoseStaleGuard::on_pose(int id, long long stamp_ns, bool stale) {
  auto it = robots_.find(id);
  if (it == robots_.end()) return;
  it->second.localization_stale = stale;
  if (!stale) {
    it->second.last_pose_ns = stamp_ns;
    it->second.has_pose = true;
  }
}

void PoseStaleGuard::on_staleness(int id, bool stale) {
  auto it = robots_.find(id);
  if (it != robots_.end()) it->second.localization_stale = stale;
}

StopDecision PoseStaleGuard::check(long long now_ns) {
  StopDecision d;
  const long long max_age = static_cast<long long>(config_.max_pose_age_s * 1e9);
  std::vector<int> newly;
  bool any = false;
  for (auto& [id, e] : robots_) {
    e.stale = e.localization_stale || !e.has_pose || now_ns - e.last_pose_ns > max_age;
    if (!e.stale) {
      e.reported_stale = false;
      continue;
    }
    any = true;
    if (!e.reported_stale) {
      e.reported_stale = true;
      newly.push_back(id);
    }
  }
  if (!any) stopped_all_ = false;
  if (newly.empty()) return d;
  std::string ids;
  for (int id : newly) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
  if (config_.stop_all_on_any) {
    if (!stopped_all_) {
      for (const auto& [id, e] : robots_) d.robots.push_back(id);
      d.reason = "stale pose of robot " + ids + ": stopping all robots";
      stopped_all_ = true;
    }
  } else {
    d.robots = newly;
    d.reason = "stale pose of robot " + ids + ": stopping it";
  }
  return d;
}

bool PoseStaleGuard::can_drive(int id) const {
  const auto it = robots_.find(id);
  if (it == robots_.end() || it->second.stale) return false;
  if (!config_.stop_all_on_any) return true;
  for (const auto& [other, e] : robots_) {
    if (e.stale) return false;
  }
  return true;
}

bool PoseStaleGuard::all_fresh() const {
  for (const auto& [id, e] : robots_) {
    if (e.stale) return false;
  }
  return true;
}

int apply_stop(const StopDecision& decision, RobotCommander& commander, long long now_ns) {
  int n = 0;
  for (int id : decision.robots) {
    if (commander.stop(id, now_ns) == SendResult::kQueued) ++n;
  }
  return n;
}

}  // namespace swarm::devices
