#include "swarm/gateway/xbee_backend.hpp"

#include <chrono>
#include <cmath>
#include <set>

#include "swarm/core/error.hpp"

namespace swarm::gateway {
namespace {

std::int64_t seconds_to_ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }

devices::Pose2d to_device(const Pose2d& p) { return {p.x_mm, p.y_mm, p.heading_rad}; }

}  // namespace

XbeeFleet::XbeeFleet(const XbeeBackendConfig& config, const std::vector<XbeeRobotStart>& robots,
                     field::Bounds arena, devices::FramePort& port, devices::LogFn log)
    : config_(config), arena_(arena), commander_(config.link, port, log), log_(std::move(log)) {
  devices::validate(config_.limits);
  if (!(config_.control_rate_hz > 0) || !(config_.heartbeat_period_s > 0) ||
      !(config_.pose_timeout_s > 0)) {
    throw_input_error("xbee backend", "control_rate_hz", "rates and periods must be positive",
                      std::to_string(config_.control_rate_hz));
  }
  std::set<std::uint32_t> known;
  for (const auto& r : robots) known.insert(r.id);
  for (const auto& a : config_.link.robots) {
    const auto id = static_cast<std::uint32_t>(a.robot_id);
    if (known.count(id) == 0) {
      throw_input_error("xbee backend", "xbee.link.robots", "robot is not in the world",
                        std::to_string(id));
    }
    Robot r;
    for (const auto& s : robots) {
      if (s.id == id) r.pose = s.pose;
    }
    robots_.emplace(id, r);
  }
  commander_.set_on_fault([this](int id, const std::string& reason) {
    auto it = robots_.find(static_cast<std::uint32_t>(id));
    if (it == robots_.end()) return;
    it->second.fault = "xbee link gave up: " + reason;
    it->second.has_path = false;
    log_to(log_, devices::LogLevel::kError,
           "robot " + std::to_string(id) + " is faulty: " + reason);
  });
}

std::vector<std::uint32_t> XbeeFleet::robot_ids() const {
  std::vector<std::uint32_t> ids;
  for (const auto& [id, r] : robots_) ids.push_back(id);
  return ids;
}

void XbeeFleet::drive(std::uint32_t id, const std::vector<Eigen::Vector2d>& path,
                      std::int64_t now_ns) {
  auto it = robots_.find(id);
  if (it == robots_.end() || !it->second.fault.empty()) return;
  Robot& r = it->second;
  for (const auto& p : path) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !arena_.contains(p)) {
      ++refused_paths_;
      log_to(log_, devices::LogLevel::kWarn,
             "robot " + std::to_string(id) + ": path refused, a point is outside the arena");
      r.has_path = false;
      commander_.stop(static_cast<int>(id), now_ns);
      return;
    }
  }
  r.path = path;
  r.waypoint = 0;
  r.has_path = !path.empty();
  r.last_command_ns = 0;  // steer at the next step
}

void XbeeFleet::cancel(std::uint32_t id, std::int64_t now_ns) {
  auto it = robots_.find(id);
  if (it == robots_.end()) return;
  const bool was_driving = it->second.has_path;
  it->second.has_path = false;
  it->second.path.clear();
  if (was_driving) {
    commander_.stop(static_cast<int>(id), now_ns);
    it->second.last_command_ns = now_ns;
  }
}

void XbeeFleet::set_halted(bool halted, std::int64_t now_ns) {
  if (halted && !halted_) commander_.stop_all(now_ns);
  if (!halted && halted_) {
    for (auto& [id, r] : robots_) r.last_command_ns = 0;  // steer again at once
  }
  halted_ = halted;
}

void XbeeFleet::on_pose(std::uint32_t id, const Pose2d& pose, std::int64_t now_ns) {
  auto it = robots_.find(id);
  if (it == robots_.end()) return;
  Robot& r = it->second;
  if (r.has_pose) r.odometer_mm += std::hypot(pose.x_mm - r.pose.x_mm, pose.y_mm - r.pose.y_mm);
  r.pose = pose;
  r.has_pose = true;
  r.pose_ns = now_ns;
}

void XbeeFleet::on_frame(const codecs::Bytes& frame_data, std::int64_t now_ns) {
  commander_.on_frame(frame_data, now_ns);
}

void XbeeFleet::step(std::int64_t now_ns) {
  now_ns_ = now_ns;
  commander_.poll(now_ns);
  for (auto& [id, r] : robots_) {
    if (!r.fault.empty()) continue;
    command(id, r, now_ns);
  }
}

void XbeeFleet::command(std::uint32_t id, Robot& r, std::int64_t now_ns) {
  const int rid = static_cast<int>(id);
  const bool moving = r.has_path && !halted_;
  const std::int64_t period = moving ? seconds_to_ns(1.0 / config_.control_rate_hz)
                                     : seconds_to_ns(config_.heartbeat_period_s);
  if (r.last_command_ns != 0 && now_ns - r.last_command_ns < period) return;
  r.last_command_ns = now_ns;
  if (!moving) {
    commander_.heartbeat(rid, now_ns);
    return;
  }
  if (!r.has_pose || now_ns - r.pose_ns > seconds_to_ns(config_.pose_timeout_s)) {
    // Blind: do not steer on an old pose. Stop once, then keep the deadman fed by heartbeats.
    if (!r.stopped_for_pose)
      commander_.stop(rid, now_ns);
    else
      commander_.heartbeat(rid, now_ns);
    r.stopped_for_pose = true;
    return;
  }
  r.stopped_for_pose = false;
  if (!arena_.contains(r.pose.position())) {
    r.fault = "left the arena at (" + std::to_string(r.pose.x_mm) + ", " +
              std::to_string(r.pose.y_mm) + ")";
    r.has_path = false;
    commander_.stop(rid, now_ns);
    log_to(log_, devices::LogLevel::kError,
           "robot " + std::to_string(id) + " " + r.fault + ": stopped");
    return;
  }
  const auto out = devices::control_step(to_device(r.pose), r.path, r.waypoint, config_.limits);
  r.waypoint = out.waypoint_index;
  if (out.finished) {
    r.has_path = false;
    commander_.stop(rid, now_ns);
    return;
  }
  commander_.set_wheels(rid, out.left_mm_s, out.right_mm_s, now_ns);
}

RobotReport XbeeFleet::report(std::uint32_t id) const {
  RobotReport rep;
  auto it = robots_.find(id);
  if (it == robots_.end()) {
    rep.alive = false;
    return rep;
  }
  const Robot& r = it->second;
  rep.pose = r.pose;
  rep.has_path = r.has_path;
  rep.odometer_mm = r.odometer_mm;
  rep.fault = !r.fault.empty();
  rep.fault_detail = r.fault;
  return rep;
}

// ---- XbeeBackend -----------------------------------------------------------------------------

XbeeBackend::XbeeBackend(const XbeeBackendConfig& config, const std::vector<XbeeRobotStart>& robots,
                         field::Bounds arena, devices::LogFn log)
    : log_(log),
      link_(std::make_unique<devices::XbeeSerialLink>(io_, config.serial, log)),
      fleet_(std::make_unique<XbeeFleet>(config, robots, arena, *link_, log)) {
  link_->start([this](const codecs::Bytes& fd) { fleet_->on_frame(fd, now_ns_); });
}

XbeeBackend::~XbeeBackend() {
  // Leave the robots standing: a last stop to every robot, written out before the port closes.
  fleet_->set_halted(true, now_ns_);
  io_.restart();
  io_.run_for(std::chrono::milliseconds(100));
  log_to(log_, devices::LogLevel::kInfo, summary());
  link_->close();
}

std::string XbeeBackend::config_device() const { return link_->config().device; }

std::string XbeeBackend::summary() const {
  const auto& line = link_->stats();
  std::uint64_t sent = 0, delivered = 0, retries = 0, gave_up = 0;
  for (const auto id : fleet_->robot_ids()) {
    const auto s = fleet_->commander().state(static_cast<int>(id));
    sent += s.sent;
    delivered += s.delivered;
    retries += s.retries;
    gave_up += s.gave_up;
  }
  return "xbee link " + config_device() + ": " + std::to_string(line.frames) + " frame(s) in, " +
         std::to_string(line.garbage_bytes) + " garbage byte(s) and " +
         std::to_string(line.rejected()) + " bad frame(s) dropped; " + std::to_string(sent) +
         " transmission(s), " + std::to_string(delivered) + " delivered, " +
         std::to_string(retries) + " retried, " + std::to_string(gave_up) + " given up; " +
         std::to_string(fleet_->refused_paths()) + " path(s) refused";
}

void XbeeBackend::drive(std::uint32_t id, const std::vector<Eigen::Vector2d>& path) {
  fleet_->drive(id, path, now_ns_);
}

void XbeeBackend::cancel(std::uint32_t id) { fleet_->cancel(id, now_ns_); }

void XbeeBackend::set_halted(bool halted) { fleet_->set_halted(halted, now_ns_); }

void XbeeBackend::step(std::int64_t now_ns, double dt_s) {
  (void)dt_s;
  now_ns_ = now_ns;
  io_.restart();
  io_.poll();  // frames in (0x8B, robot replies), writes out
  fleet_->step(now_ns);
  io_.poll();
}

void XbeeBackend::on_pose(std::uint32_t id, const Pose2d& pose, std::int64_t wall_ns) {
  fleet_->on_pose(id, pose, wall_ns);
}

}  // namespace swarm::gateway
