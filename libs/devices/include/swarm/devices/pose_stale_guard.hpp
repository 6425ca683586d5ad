#pragma once
// Host-side safety helper for the gateway: tracks pose freshness per robot and says which robots
// must be stopped now. A robot whose pose is stale (the localization says so, or no pose arrived
// within max_pose_age_s by the injected clock) must not be driven on old feedback. With
// stop_all_on_any (the default) one stale robot stops every robot: moving robots could run into
// the one nobody can see. Each stale episode asks for a stop once; a gateway that keeps driving
// checks can_drive() before every motion command.
#include <map>
#include <string>
#include <vector>

namespace swarm::devices {

class RobotCommander;

struct StaleGuardConfig {
  double max_pose_age_s = 0.2;
  bool stop_all_on_any = true;
};

struct StopDecision {
  std::vector<int> robots;  // to stop now (empty: nothing to do)
  std::string reason;       // for the log
};

class PoseStaleGuard {
 public:
  /// Every robot starts stale (no pose yet). Throws InputError for max_pose_age_s <= 0.
  PoseStaleGuard(StaleGuardConfig config, std::vector<int> robot_ids);

  /// A pose sample; `stale` is the localization's own verdict (e.g. TrackedPose::stale).
  void on_pose(int robot_id, long long stamp_ns, bool stale);
  /// The localization reports a robot stale or fresh (StalenessChange).
  void on_staleness(int robot_id, bool stale);
  /// Re-evaluates at now_ns; robots that became stale since the last call are reported.
  StopDecision check(long long now_ns);
  /// True if robot_id may get motion commands (its pose fresh and, with stop_all_on_any, all).
  bool can_drive(int robot_id) const;
  bool all_fresh() const;

 private:
  struct Entry {
    long long last_pose_ns = 0;
    bool has_pose = false;
    bool reported_stale = false;
    bool localization_stale = true;
    bool stale = true;
  };
  StaleGuardConfig config_;
  std::map<int, Entry> robots_;
  bool stopped_all_ = false;
};

/// Sends stop to each robot of the decision; returns how many were queued.
int apply_stop(const StopDecision& decision, RobotCommander& commander, long long now_ns);

}  // namespace swarm::devices
