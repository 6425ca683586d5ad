#pragma once
// What the dashboard knows about the run on its bus: the pure, seeded-free core of swarm-dashboard.
// It takes decoded samples with the time they arrived and gives out the page's messages as JSON:
// a snapshot (everything a page opened mid-run needs) and frames (what changed since the last
// frame, plus the ages that change every frame). No DDS, no sockets, no threads: tests drive it.
//
// Memory stays bounded over a long run: trails keep the last `trail_points` points per robot,
// the Gbest history is halved (every other point kept) when it reaches `gbest_points`, and at
// most `max_robots` robots and `max_services` services are tracked (others are counted, dropped).
#include <cstdint>
#include <deque>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "swarm/dashboard/world_view.hpp"
#include "swarm/field/field.hpp"
#include "swarm/msg/types.hpp"

namespace swarm::dashboard {

/// A string from the bus as the page shows it: at most 240 bytes, then "…" (a health message of a
/// megabyte must not travel in every frame).
std::string shown_text(std::string_view text);

struct ModelLimits {
  double pose_rate_hz = 30.0;       ///< poses kept per robot per second (the rest are skipped)
  std::size_t trail_points = 600;   ///< per robot
  double trail_step_mm = 10.0;      ///< a trail point every this many mm driven
  std::size_t gbest_points = 1000;  ///< Gbest history before it is decimated
  std::size_t max_robots = 1024;
  std::size_t max_services = 64;
  double stale_pose_s = 1.0;    ///< a pose older than this is shown stale
  double stale_health_s = 2.0;  ///< a health older than this is shown stale
};

class RunModel {
 public:
  explicit RunModel(ModelLimits limits = {});

  /// Shows only this run from now on (--run-id): configurations of other runs are ignored.
  void follow_only(const std::string& run_id);
  /// A new run configuration: a new run id resets everything of the old run. `world_view` is the
  /// page's picture of the world (arena, obstacles, field grid; see world_view.hpp).
  /// `truth`: the field the run is judged by (see world_view()), or null.
  void on_run_config(const swarm::msg::RunConfig& config, nlohmann::json world_view,
                     Truth truth = {});
  /// False when the pose was skipped by the per-robot rate limit (or belongs to another run).
  bool on_pose(const swarm::msg::RobotPose& pose, std::int64_t now_ns);
  void on_status(const swarm::msg::RobotStatus& status, std::int64_t now_ns);
  void on_rssi(const swarm::msg::RssiSample& sample, std::int64_t now_ns);
  void on_targets(const swarm::msg::IterationTargets& targets);
  void on_plan(const swarm::msg::IterationPlan& plan);
  void on_swarm_state(const swarm::msg::SwarmState& state);
  /// What the search believes (rt/swarm/belief). A grid larger than kMaxBeliefSide a side or
  /// whose cell arrays do not match its size is left out (counted in bad_beliefs()).
  void on_belief(const swarm::msg::Belief& belief);
  /// Where a replay of this run is (rt/swarm/replay/status): the page shows its replay bar.
  void on_replay_status(const swarm::msg::ReplayStatus& status);
  void on_health(const swarm::msg::ServiceHealth& health, std::int64_t now_ns);
  void on_clock(const swarm::msg::ClockTick& tick, std::int64_t now_ns);

  /// Everything a new page needs: {"t":"snapshot", ...}. The world view is separate (world()).
  nlohmann::json snapshot(std::int64_t now_ns) const;
  /// {"t":"world", ...}: the arena, obstacles and field grid of the current run (null before one).
  nlohmann::json world() const;
  /// What changed since the previous frame, and every age: {"t":"frame", "seq":n, ...}.
  nlohmann::json next_frame(std::int64_t now_ns);
  /// Increases whenever world() changes, so the server knows when to send it again.
  std::uint64_t world_version() const { return world_version_; }

  const std::string& run_id() const { return run_id_; }
  std::uint64_t skipped_poses() const { return skipped_poses_; }
  std::uint64_t dropped_samples() const { return dropped_; }  ///< over the robot/service caps
  std::uint64_t bad_beliefs() const { return bad_beliefs_; }
  static constexpr std::uint32_t kMaxBeliefSide = 256;

 private:
  struct Point {
    double x = 0, y = 0;
  };
  struct Robot {
    std::uint32_t id = 0;
    std::optional<Point> pose;
    double heading = 0;
    std::string quality, source;
    std::int64_t pose_ns = 0, status_ns = 0, rssi_ns = 0;
    std::string state = "ROBOT_IDLE", backend, detail;
    std::uint32_t iteration = 0;
    double total_distance_mm = 0;
    std::optional<double> rssi_dbm;
    bool lost = false;
    std::uint32_t lost_at = 0;
    std::deque<Point> trail;
    std::uint64_t trail_added = 0, trail_sent = 0;  // points ever added / ever sent in frames
  };
  struct Service {
    swarm::msg::ServiceHealth health;
    std::int64_t received_ns = 0;
  };
  struct Reading {
    double dbm = 0;
    Point position;
    std::uint32_t robot_id = 0, iteration = 0;
  };

  bool accepts(const std::string& run_id);
  Robot* robot(std::uint32_t id);
  void add_trail_point(Robot& r, Point p);
  void record_gbest(std::uint32_t iteration, double dbm);
  nlohmann::json robot_json(const Robot& r, std::int64_t now_ns) const;
  nlohmann::json services_json(std::int64_t now_ns) const;
  nlohmann::json swarm_json() const;
  nlohmann::json targets_json() const;
  nlohmann::json plans_json() const;
  static nlohmann::json belief_json(const swarm::msg::Belief& belief, bool with_grid);
  void reset();

  ModelLimits limits_;
  std::int64_t pose_interval_ns_;
  std::string run_id_;
  bool pinned_ = false;        // follow_only() was called
  nlohmann::json run_;         // run id, seed, version, host (from RunConfig)
  nlohmann::json world_view_;  // null until a RunConfig
  /// The field the run is judged by (simulated sensing), null otherwise: the belief then carries
  /// the field at its estimate.
  Truth truth_;
  std::uint64_t world_version_ = 0;
  std::map<std::uint32_t, Robot> robots_;
  std::map<std::string, Service> services_;
  std::optional<swarm::msg::SwarmState> swarm_;
  std::optional<swarm::msg::IterationTargets> targets_;
  std::optional<swarm::msg::IterationPlan> plan_;
  std::optional<Reading> strongest_;
  std::vector<std::pair<std::uint32_t, double>> gbest_;  // (iteration, dBm), decimated when long
  std::size_t gbest_sent_ = 0;
  std::uint64_t gbest_decimations_ = 0, gbest_decimations_sent_ = 0;
  nlohmann::json clock_;
  std::uint64_t seq_ = 0;
  nlohmann::json belief_;  // the page's belief (null before one)
  nlohmann::json replay_;  // the replay's status (null: not a replay)
  bool targets_dirty_ = false, plan_dirty_ = false, belief_dirty_ = false, replay_dirty_ = false;
  std::uint64_t skipped_poses_ = 0, dropped_ = 0, bad_beliefs_ = 0;
};

/// IDL enum names, as the page and the monitor show them.
const char* robot_state_name(swarm::msg::RobotState s);
const char* health_level_name(swarm::msg::HealthLevel l);
const char* termination_name(swarm::msg::TerminationReason t);
const char* pose_quality_name(swarm::msg::PoseQuality q);
const char* decision_name(swarm::msg::PlanDecision d);

}  // namespace swarm::dashboard
