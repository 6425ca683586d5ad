#pragma once
// The stale-pose watch (docs/protocol.md, Safety), on wall time: robots may move only while the
// localization is seen to track every robot. A robot whose last pose is older than stale_ns makes
// the verdict unsafe (one robot nobody can see could be run into, so every robot stops). A robot
// with no pose yet is unsafe when require_poses is set (robots without localization, in tests
// and by hand, run with it off). Robots that died or failed are ignored: they will not move again.
// swarm::devices::PoseStaleGuard has the same idea for the device layer; this one adds
// require_poses and the forgetting of lost robots, and keeps to the gateway's types.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace swarm::gateway {

struct SafetyVerdict {
  bool safe = true;
  bool waiting_for_first_poses = false;  ///< unsafe only because some robot has no pose yet
  std::string reason;                    ///< why not safe ("" when safe)
};

class PoseSafety {
 public:
  PoseSafety(const std::vector<std::uint32_t>& robot_ids, std::int64_t stale_ns,
             bool require_poses);

  /// A pose of `robot_id` received at wall_ns; false for a robot this gateway does not drive.
  bool on_pose(std::uint32_t robot_id, std::int64_t wall_ns);
  /// The robot no longer counts (dead or faulty).
  void ignore(std::uint32_t robot_id);
  SafetyVerdict check(std::int64_t wall_ns) const;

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

}  // namespace swarm::gateway
