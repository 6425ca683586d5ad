// The page's messages (snapshot, world, frames) built from the RunModel's state.
#include <algorithm>
#include <cmath>

#include "swarm/dashboard/run_model.hpp"

namespace swarm::dashboard {
namespace {

constexpr double kNsPerSecond = 1e9;

double age_s(std::int64_t now_ns, std::int64_t then_ns) {
  if (then_ns == 0) return -1.0;
  return std::round(static_cast<double>(now_ns - then_ns) / kNsPerSecond * 100.0) / 100.0;
}

// Coordinates go to the page in whole millimetres: plenty for a picture, a third of the bytes.
double mm(double v) { return std::round(v); }
double hundredth(double v) { return std::round(v * 100.0) / 100.0; }

nlohmann::json point(double x, double y) { return nlohmann::json::array({mm(x), mm(y)}); }

nlohmann::json parse_or_text(const std::string& text) {
  auto j = nlohmann::json::parse(text, nullptr, false);
  return j.is_discarded() ? nlohmann::json(text) : j;
}

}  // namespace

nlohmann::json RunModel::robot_json(const Robot& r, std::int64_t now_ns) const {
  nlohmann::json j{{"id", r.id},
                   {"state", r.state},
                   {"backend", r.backend},
                   {"detail", r.detail},
                   {"iteration", r.iteration},
                   {"distance_mm", mm(r.total_distance_mm)},
                   {"lost", r.lost},
                   {"pose_age_s", age_s(now_ns, r.pose_ns)},
                   {"quality", r.quality}};
  if (r.pose) {
    j["x"] = mm(r.pose->x);
    j["y"] = mm(r.pose->y);
    j["heading"] = hundredth(r.heading);
  }
  j["stale"] = r.pose_ns == 0 || age_s(now_ns, r.pose_ns) > limits_.stale_pose_s ||
               (!r.quality.empty() && r.quality != "POSE_OK");
  if (r.rssi_dbm) j["rssi_dbm"] = hundredth(*r.rssi_dbm);
  if (r.lost) j["lost_at"] = r.lost_at;
  return j;
}

nlohmann::json RunModel::services_json(std::int64_t now_ns) const {
  auto out = nlohmann::json::array();
  for (const auto& [name, s] : services_) {
    const auto& h = s.health;
    const double age = age_s(now_ns, s.received_ns);
    out.push_back({{"name", name},
                   {"level", health_level_name(h.level())},
                   {"message", shown_text(h.message().to_string())},
                   {"backend", shown_text(h.backend().to_string())},
                   {"pid", h.pid()},
                   {"host", shown_text(h.host().to_string())},
                   {"in", h.messages_in()},
                   {"out", h.messages_out()},
                   {"rejected", h.rejected()},
                   {"rate_hz", hundredth(h.rate_hz())},
                   {"age_s", age},
                   {"stale", age > limits_.stale_health_s}});
  }
  return out;
}

nlohmann::json RunModel::swarm_json() const {
  if (!swarm_) return nullptr;
  const auto& s = *swarm_;
  nlohmann::json j{{"iteration", s.iteration()},
                   {"variant", shown_text(s.variant().to_string())},
                   {"topology", shown_text(s.topology().to_string())},
                   {"parameters", parse_or_text(s.parameters_json().to_string())},
                   {"gbest", point(s.gbest().x_mm(), s.gbest().y_mm())},
                   {"gbest_dbm", hundredth(s.gbest_dbm())},
                   {"stall", s.stall_count()},
                   {"termination", termination_name(s.termination())},
                   {"termination_detail", shown_text(s.termination_detail().to_string())}};
  if (strongest_) {
    j["strongest"] = {{"dbm", hundredth(strongest_->dbm)},
                      {"at", point(strongest_->position.x, strongest_->position.y)},
                      {"robot_id", strongest_->robot_id},
                      {"iteration", strongest_->iteration}};
  }
  return j;
}

nlohmann::json RunModel::targets_json() const {
  if (!targets_) return nullptr;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& t : targets_->targets()) {
    list.push_back({{"id", t.robot_id()}, {"at", point(t.target().x_mm(), t.target().y_mm())}});
  }
  return {{"iteration", targets_->iteration()}, {"targets", list}};
}

nlohmann::json RunModel::plans_json() const {
  if (!plan_) return nullptr;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : plan_->plans()) {
    nlohmann::json path = nlohmann::json::array();
    for (const auto& w : p.waypoints()) path.push_back(point(w.x_mm(), w.y_mm()));
    list.push_back({{"id", p.robot_id()},
                    {"goal", point(p.goal().x_mm(), p.goal().y_mm())},
                    {"path", path},
                    {"decision", decision_name(p.decision())},
                    {"slot", p.move_slot()}});
  }
  return {{"iteration", plan_->iteration()}, {"sequential", plan_->sequential()}, {"plans", list}};
}

// The page draws the grid as a layer (belief mean or uncertainty) and the rest as markers.
nlohmann::json RunModel::belief_json(const swarm::msg::Belief& b, bool with_grid) {
  nlohmann::json pbests = nlohmann::json::array();
  for (const auto& p : b.particles()) {
    pbests.push_back({{"id", p.robot_id()},
                      {"at", point(p.pbest().x_mm(), p.pbest().y_mm())},
                      {"dbm", hundredth(p.pbest_dbm())},
                      {"alive", p.alive()}});
  }
  nlohmann::json choices = nlohmann::json::array();
  for (const auto& c : b.choices()) {
    choices.push_back({{"id", c.robot_id()},
                       {"goal", point(c.goal().x_mm(), c.goal().y_mm())},
                       {"mean_dbm", hundredth(c.mean_dbm())},
                       {"sd_db", hundredth(c.sd_db())},
                       {"refining", c.refining()}});
  }
  nlohmann::json j{{"iteration", b.iteration()},
                   {"variant", shown_text(b.variant().to_string())},
                   {"estimate", point(b.estimate().x_mm(), b.estimate().y_mm())},
                   {"estimate_dbm", hundredth(b.estimate_dbm())},
                   {"samples", b.samples()},
                   {"pbests", pbests},
                   {"choices", choices},
                   {"grid", nullptr}};
  if (!with_grid) return j;
  const auto& g = b.grid();
  nlohmann::json mean = nlohmann::json::array(), sd = nlohmann::json::array();
  for (float v : g.mean_dbm()) mean.push_back(hundredth(v));
  for (float v : g.sd_db()) sd.push_back(hundredth(v));
  nlohmann::json weighed = nlohmann::json::array();
  for (auto w : g.weighed()) weighed.push_back(w != 0 ? 1 : 0);
  j["grid"] = {{"origin", point(g.origin().x_mm(), g.origin().y_mm())},
               {"cell", {g.cell_x_mm(), g.cell_y_mm()}},
               {"cols", g.columns()},
               {"rows", g.rows()},
               {"mean_dbm", mean},
               {"sd_db", sd},
               {"weighed", weighed}};
  return j;
}

nlohmann::json RunModel::world() const {
  return {{"t", "world"}, {"version", world_version_}, {"world", world_view_}};
}

nlohmann::json RunModel::snapshot(std::int64_t now_ns) const {
  nlohmann::json robots = nlohmann::json::array();
  nlohmann::json trails = nlohmann::json::object();
  for (const auto& [id, r] : robots_) {
    robots.push_back(robot_json(r, now_ns));
    auto& t = trails[std::to_string(id)] = nlohmann::json::array();
    for (const auto& p : r.trail) t.push_back(point(p.x, p.y));
  }
  nlohmann::json gbest = nlohmann::json::array();
  for (const auto& [it, dbm] : gbest_) gbest.push_back({it, hundredth(dbm)});
  return {{"t", "snapshot"},       {"seq", seq_},       {"run", run_},
          {"robots", robots},      {"trails", trails},  {"services", services_json(now_ns)},
          {"swarm", swarm_json()}, {"gbest", gbest},    {"targets", targets_json()},
          {"plans", plans_json()}, {"belief", belief_}, {"replay", replay_},
          {"clock", clock_}};
}

nlohmann::json RunModel::next_frame(std::int64_t now_ns) {
  nlohmann::json robots = nlohmann::json::array();
  nlohmann::json trail_add = nlohmann::json::object();
  for (auto& [id, r] : robots_) {
    robots.push_back(robot_json(r, now_ns));
    const auto fresh = std::min<std::uint64_t>(r.trail_added - r.trail_sent, r.trail.size());
    if (fresh > 0) {
      auto& t = trail_add[std::to_string(id)] = nlohmann::json::array();
      for (auto it = r.trail.end() - static_cast<std::ptrdiff_t>(fresh); it != r.trail.end();
           ++it) {
        t.push_back(point(it->x, it->y));
      }
    }
    r.trail_sent = r.trail_added;
  }
  nlohmann::json frame{{"t", "frame"},           {"seq", ++seq_},
                       {"run_id", run_id_},      {"robots", robots},
                       {"trail_add", trail_add}, {"services", services_json(now_ns)},
                       {"swarm", swarm_json()},  {"clock", clock_}};
  if (gbest_decimations_ != gbest_decimations_sent_) {  // the history changed shape: all of it
    nlohmann::json all = nlohmann::json::array();
    for (const auto& [it, dbm] : gbest_) all.push_back({it, hundredth(dbm)});
    frame["gbest"] = all;
    gbest_decimations_sent_ = gbest_decimations_;
  } else if (!gbest_.empty()) {
    // From the last point sent (it may have been updated in place for the same iteration): the
    // page replaces a point of an iteration it has and appends the others.
    nlohmann::json add = nlohmann::json::array();
    for (std::size_t i = gbest_sent_ > 0 ? gbest_sent_ - 1 : 0; i < gbest_.size(); ++i) {
      add.push_back({gbest_[i].first, hundredth(gbest_[i].second)});
    }
    frame["gbest_add"] = add;
  }
  gbest_sent_ = gbest_.size();
  if (targets_dirty_) frame["targets"] = targets_json();
  if (plan_dirty_) frame["plans"] = plans_json();
  if (belief_dirty_) frame["belief"] = belief_;
  if (replay_dirty_) frame["replay"] = replay_;
  targets_dirty_ = plan_dirty_ = belief_dirty_ = replay_dirty_ = false;
  return frame;
}

}  // namespace swarm::dashboard
