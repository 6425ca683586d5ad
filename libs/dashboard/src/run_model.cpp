#include "swarm/dashboard/run_model.hpp"

#include <cmath>

namespace swarm::dashboard {

std::string shown_text(std::string_view text) {
  constexpr std::size_t kLimit = 240;
  if (text.size() <= kLimit) return std::string(text);
  return std::string(text.substr(0, kLimit)) + "\u2026";
}

namespace {

constexpr double kNsPerS = 1e9;

}  // namespace

const char* robot_state_name(swarm::msg::RobotState s) {
  switch (s) {
    case swarm::msg::ROBOT_IDLE:
      return "ROBOT_IDLE";
    case swarm::msg::ROBOT_WAITING:
      return "ROBOT_WAITING";
    case swarm::msg::ROBOT_MOVING:
      return "ROBOT_MOVING";
    case swarm::msg::ROBOT_ARRIVED:
      return "ROBOT_ARRIVED";
    case swarm::msg::ROBOT_STOPPED:
      return "ROBOT_STOPPED";
    case swarm::msg::ROBOT_FAULT:
      return "ROBOT_FAULT";
    case swarm::msg::ROBOT_SAMPLING:
      return "ROBOT_SAMPLING";
  }
  return "ROBOT_UNKNOWN";
}

const char* health_level_name(swarm::msg::HealthLevel l) {
  switch (l) {
    case swarm::msg::HEALTH_OK:
      return "HEALTH_OK";
    case swarm::msg::HEALTH_WARN:
      return "HEALTH_WARN";
    case swarm::msg::HEALTH_ERROR:
      return "HEALTH_ERROR";
    case swarm::msg::HEALTH_STOPPING:
      return "HEALTH_STOPPING";
  }
  return "HEALTH_UNKNOWN";
}

const char* termination_name(swarm::msg::TerminationReason t) {
  switch (t) {
    case swarm::msg::TERMINATION_RUNNING:
      return "TERMINATION_RUNNING";
    case swarm::msg::TERMINATION_STALLED:
      return "TERMINATION_STALLED";
    case swarm::msg::TERMINATION_MAX_ITERATIONS:
      return "TERMINATION_MAX_ITERATIONS";
    case swarm::msg::TERMINATION_NO_ROBOTS:
      return "TERMINATION_NO_ROBOTS";
    case swarm::msg::TERMINATION_ABORTED:
      return "TERMINATION_ABORTED";
  }
  return "TERMINATION_UNKNOWN";
}

const char* pose_quality_name(swarm::msg::PoseQuality q) {
  switch (q) {
    case swarm::msg::POSE_OK:
      return "POSE_OK";
    case swarm::msg::POSE_STALE:
      return "POSE_STALE";
    case swarm::msg::POSE_LOST:
      return "POSE_LOST";
  }
  return "POSE_UNKNOWN";
}

const char* decision_name(swarm::msg::PlanDecision d) {
  switch (d) {
    case swarm::msg::DECISION_DIRECT:
      return "DECISION_DIRECT";
    case swarm::msg::DECISION_RANDOM_STEP:
      return "DECISION_RANDOM_STEP";
    case swarm::msg::DECISION_CIRCUMNAVIGATE:
      return "DECISION_CIRCUMNAVIGATE";
    case swarm::msg::DECISION_REPELLED:
      return "DECISION_REPELLED";
    case swarm::msg::DECISION_DETOUR:
      return "DECISION_DETOUR";
    case swarm::msg::DECISION_UNREACHABLE:
      return "DECISION_UNREACHABLE";
  }
  return "DECISION_UNKNOWN";
}

RunModel::RunModel(ModelLimits limits)
    : limits_(limits),
      pose_interval_ns_(static_cast<std::int64_t>(kNsPerS / limits.pose_rate_hz)) {}

void RunModel::reset() {
  robots_.clear();
  services_.clear();
  swarm_.reset();
  targets_.reset();
  plan_.reset();
  strongest_.reset();
  belief_ = nullptr;
  belief_dirty_ = true;
  replay_ = nullptr;
  replay_dirty_ = true;
  gbest_.clear();
  gbest_sent_ = 0;
  ++gbest_decimations_;  // makes the next frame resend the history
  clock_ = nullptr;
}

// Samples of the current run pass; a sample of another run before any RunConfig starts tracking
// that run (services started by hand, a replay whose RunConfig was missed).
bool RunModel::accepts(const std::string& run_id) {
  if (run_id_.empty() && !run_id.empty()) {
    run_id_ = run_id;
    run_ = {{"run_id", run_id}};
  }
  return run_id.empty() || run_id == run_id_;
}

void RunModel::follow_only(const std::string& run_id) {
  reset();
  run_id_ = run_id;
  run_ = {{"run_id", run_id}};
  pinned_ = true;
}

void RunModel::on_run_config(const swarm::msg::RunConfig& config, nlohmann::json world_view,
                             Truth truth) {
  const std::string id = config.header().run_id().to_string();
  if (pinned_ && id != run_id_) return;
  if (id != run_id_) reset();
  run_id_ = id;
  run_ = {{"run_id", id},
          {"seed", config.seed()},
          {"software_version", shown_text(config.software_version().to_string())},
          {"git_commit", shown_text(config.git_commit().to_string())},
          {"host", shown_text(config.host().to_string())}};
  world_view_ = std::move(world_view);
  truth_ = std::move(truth);
  ++world_version_;
}

RunModel::Robot* RunModel::robot(std::uint32_t id) {
  auto it = robots_.find(id);
  if (it != robots_.end()) return &it->second;
  if (robots_.size() >= limits_.max_robots) {
    ++dropped_;
    return nullptr;
  }
  auto& r = robots_[id];
  r.id = id;
  return &r;
}

void RunModel::add_trail_point(Robot& r, Point p) {
  if (!r.trail.empty()) {
    const auto& last = r.trail.back();
    if (std::hypot(p.x - last.x, p.y - last.y) < limits_.trail_step_mm) return;
  }
  r.trail.push_back(p);
  ++r.trail_added;
  if (r.trail.size() > limits_.trail_points) r.trail.pop_front();
}

bool RunModel::on_pose(const swarm::msg::RobotPose& pose, std::int64_t now_ns) {
  if (!accepts(pose.header().run_id().to_string())) return false;
  Robot* r = robot(pose.robot_id());
  if (!r) return false;
  if (r->pose && now_ns - r->pose_ns < pose_interval_ns_) {
    ++skipped_poses_;
    return false;
  }
  const Point p{pose.x_mm(), pose.y_mm()};
  r->pose = p;
  r->heading = pose.heading_rad();
  r->quality = pose_quality_name(pose.quality());
  r->source = shown_text(pose.source().to_string());
  r->pose_ns = now_ns;
  add_trail_point(*r, p);
  return true;
}

void RunModel::on_status(const swarm::msg::RobotStatus& status, std::int64_t now_ns) {
  if (!accepts(status.header().run_id().to_string())) return;
  Robot* r = robot(status.robot_id());
  if (!r) return;
  r->state = robot_state_name(status.state());
  r->backend = shown_text(status.backend().to_string());
  r->detail = shown_text(status.detail().to_string());
  r->iteration = status.iteration();
  r->total_distance_mm = status.total_distance_mm();
  r->status_ns = now_ns;
  if (!r->pose) {  // no localization yet: the gateway's position stands in
    r->pose = Point{status.position().x_mm(), status.position().y_mm()};
    r->heading = status.heading_rad();
  }
}

void RunModel::on_rssi(const swarm::msg::RssiSample& sample, std::int64_t now_ns) {
  if (!accepts(sample.header().run_id().to_string())) return;
  Robot* r = robot(sample.robot_id());
  if (!r) return;
  r->rssi_dbm = sample.rssi_dbm();
  r->rssi_ns = now_ns;
  if (!strongest_ || sample.rssi_dbm() > strongest_->dbm) {
    strongest_ = Reading{sample.rssi_dbm(),
                         {sample.position().x_mm(), sample.position().y_mm()},
                         sample.robot_id(),
                         sample.iteration()};
  }
}

void RunModel::on_targets(const swarm::msg::IterationTargets& targets) {
  if (!accepts(targets.header().run_id().to_string())) return;
  targets_ = targets;
  targets_dirty_ = true;
}

void RunModel::on_plan(const swarm::msg::IterationPlan& plan) {
  if (!accepts(plan.header().run_id().to_string())) return;
  plan_ = plan;
  plan_dirty_ = true;
}

void RunModel::record_gbest(std::uint32_t iteration, double dbm) {
  // An earlier iteration than the last one (a replay gone back): the history from there is
  // replaced, so the chart shows the run as it is replayed.
  if (!gbest_.empty() && iteration < gbest_.back().first) {
    while (!gbest_.empty() && gbest_.back().first > iteration) gbest_.pop_back();
    gbest_sent_ = 0;
    ++gbest_decimations_;  // the next frame sends the whole history
  }
  if (!gbest_.empty() && gbest_.back().first == iteration) {
    gbest_.back().second = dbm;
    return;
  }
  gbest_.emplace_back(iteration, dbm);
  if (gbest_.size() < limits_.gbest_points) return;
  // Halve the history, keeping the first and the latest point: the chart keeps its shape.
  std::vector<std::pair<std::uint32_t, double>> kept;
  for (std::size_t i = 0; i < gbest_.size(); i += 2) kept.push_back(gbest_[i]);
  if (kept.back() != gbest_.back()) kept.push_back(gbest_.back());
  gbest_ = std::move(kept);
  ++gbest_decimations_;
}

void RunModel::on_swarm_state(const swarm::msg::SwarmState& state) {
  if (!accepts(state.header().run_id().to_string())) return;
  swarm_ = state;
  swarm_->engine_state_json("");  // large and not for the page
  record_gbest(state.iteration(), state.gbest_dbm());
  for (const auto& p : state.particles()) {
    if (Robot* r = robot(p.robot_id())) {
      r->lost = !p.alive();
      r->lost_at = p.lost_at_iteration();
    }
  }
}

void RunModel::on_belief(const swarm::msg::Belief& belief) {
  if (!accepts(belief.header().run_id().to_string())) return;
  const auto& g = belief.grid();
  const std::uint64_t cells = std::uint64_t{g.columns()} * g.rows();
  const bool grid_ok = g.columns() <= kMaxBeliefSide && g.rows() <= kMaxBeliefSide &&
                       g.mean_dbm().size() == cells && g.sd_db().size() == cells &&
                       (g.weighed().empty() || g.weighed().size() == cells) &&
                       std::isfinite(g.cell_x_mm()) && std::isfinite(g.cell_y_mm());
  if (!grid_ok) ++bad_beliefs_;
  belief_ = belief_json(belief, grid_ok && cells > 0);
  const Eigen::Vector2d estimate(belief.estimate().x_mm(), belief.estimate().y_mm());
  if (truth_.field && std::isfinite(estimate.x()) && std::isfinite(estimate.y())) {
    // Judged by the truth: the noise-free field where the search believes the source is, and
    // its distance from the strongest spot (a robot can reach, on a floor map).
    const auto judged = swarm::field::judge_estimate(*truth_.field, truth_.strongest, estimate);
    belief_["truth"] = {{"field_dbm", std::round(judged.field_dbm * 100.0) / 100.0},
                        {"max_dbm", std::round(truth_.strongest.dbm * 100.0) / 100.0},
                        {"reachable", truth_.reachable},
                        {"error_mm", std::round(judged.error_mm)}};
  }
  belief_dirty_ = true;
}

void RunModel::on_replay_status(const swarm::msg::ReplayStatus& s) {
  if (!accepts(s.header().run_id().to_string())) return;
  replay_ = {{"recording", shown_text(s.recording().to_string())},
             {"paused", s.paused()},
             {"finished", s.finished()},
             {"rate", s.rate()},
             {"time_base", shown_text(s.time_base().to_string())},
             {"iteration", s.iteration()},
             {"iterations", s.iterations()},
             {"position", s.position()},
             {"messages", s.messages()},
             {"media_s", std::round(s.media_s() * 10.0) / 10.0},
             {"length_s", std::round(s.length_s() * 10.0) / 10.0}};
  replay_dirty_ = true;
}

void RunModel::on_health(const swarm::msg::ServiceHealth& health, std::int64_t now_ns) {
  if (!accepts(health.header().run_id().to_string())) return;
  const std::string name = shown_text(health.service().to_string());
  if (!services_.count(name) && services_.size() >= limits_.max_services) {
    ++dropped_;
    return;
  }
  services_[name] = Service{health, now_ns};
}

void RunModel::on_clock(const swarm::msg::ClockTick& tick, std::int64_t now_ns) {
  if (!accepts(tick.header().run_id().to_string())) return;
  clock_ = {{"sim_time_s", static_cast<double>(tick.sim_time_ns()) / kNsPerS},
            {"time_scale", tick.time_scale()},
            {"received_ns", now_ns}};
}

}  // namespace swarm::dashboard
