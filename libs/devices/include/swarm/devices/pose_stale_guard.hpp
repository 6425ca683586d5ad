#pragma once
// The stale-pose guard (docs/protocol.md, Safety), on an injected clock: robots may move only
// while the localization is seen to track every robot. A robot whose last pose is older than
// stale_ns makes the verdict unsafe: one robot nobody can see could be run into, so every robot
// stops. A robot with no pose yet is unsafe when require_poses is set (robots without
// localization, in tests and by hand, run with it off). Robots that died or failed are ignored:
// they will not move again. The one guard of the project: the gateway holds one for every backend.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace swarm::devices {

struct StaleVerdict {
  bool safe = true;
  bool waiting_for_first_poses = false;  ///< unsafe only because some robot has no pose yet
  std::string reason;                    ///< why not safe ("" when safe)
};

class PoseStaleGuard {
 public:
  /// Throws InputError for stale_ns <= 0.
  PoseStaleGuard(const std::vector<std::uint32_t>& robot_ids, std::int64_t stale_ns,
                 bool require_poses);

  /// A pose of `robot_id` received at now_ns; false for a robot this guard does not watch.
  bool on_pose(std::uint32_t robot_id, std::int64_t now_ns);
  /// The robot no longer counts (dead or faulty).
  void ignore(std::uint32_t robot_id);
  StaleVerdict check(std::int64_t now_ns) const;

 private:
  struct Entry {
    bool seen = false;
    bool ignored = false;
    std::int64_t last_ns = 0;
  };
  std::map<std::uint32_t, Entry> robots_;
  std::int64_t stale_ns_;
  bool require_poses_;
};

}  // namespace swarm::devices
