// The plan as JSON (docs/planning.md): written by swarm-plan and the planner service, read back by
// whoever executes or inspects it.
#include <nlohmann/json.hpp>

#include "json_points.hpp"
#include "swarm/core/error.hpp"
#include "swarm/planning/scenario.hpp"

namespace swarm::planning {
namespace {

using detail::point_json;

/// A plan's points: anything finite a planner could have written.
Eigen::Vector2d read_plan_point(const ConfigNode& parent, std::string_view key) {
  return detail::read_point(parent, key, 1e12);
}

template <typename Enum, std::size_t N>
Enum enum_from(const ConfigNode& node, std::string_view key, const Enum (&values)[N]) {
  const std::string text = node.string(key, std::nullopt);
  for (Enum v : values) {
    if (to_string(v) == text) return v;
  }
  node.fail(key, "unknown value");
}

const ChangeReason kReasons[] = {
    ChangeReason::kClampedToArena,       ChangeReason::kTargetInObstacle,
    ChangeReason::kStrategy1RandomStep,  ChangeReason::kStrategy1Fallback,
    ChangeReason::kStrategy2BoundaryMax, ChangeReason::kEndPointArranged,
    ChangeReason::kArrangementFallback,  ChangeReason::kUnreachable,
    ChangeReason::kStartRepaired};
const StaticDecision kDecisions[] = {StaticDecision::kClear, StaticDecision::kStrategy1,
                                     StaticDecision::kStrategy2, StaticDecision::kRouted};
const MoveMode kModes[] = {MoveMode::kSimultaneous, MoveMode::kSequential};

}  // namespace

nlohmann::json plan_to_json(const SwarmMoves& plan, const std::vector<int>& ids) {
  if (ids.size() != plan.robots.size()) {
    throw_input_error("plan_to_json", "ids", "must have one id per robot",
                      std::to_string(ids.size()));
  }
  nlohmann::json out = nlohmann::json::object();
  out["format"] = "swarm-plan/1";
  out["mode"] = to_string(plan.mode);
  out["turn_order"] = nlohmann::json::array();
  for (std::size_t i : plan.turn_order) out["turn_order"].push_back(ids[i]);
  out["arrangement_sweeps"] = plan.arrangement_sweeps;
  out["notes"] = plan.notes;
  out["robots"] = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.robots.size(); ++i) {
    const RobotMove& r = plan.robots[i];
    nlohmann::json j = nlohmann::json::object();
    j["id"] = ids[i];
    j["requested_target_mm"] = point_json(r.requested_target_mm);
    j["final_target_mm"] = point_json(r.final_target_mm);
    j["target_changed"] = r.target_changed;
    j["decision"] = to_string(r.decision);
    j["hit_obstacle"] = r.hit_obstacle;
    j["strategy1_tries"] = r.strategy1_tries;
    j["changes"] = nlohmann::json::array();
    for (const auto& c : r.changes)
      j["changes"].push_back({{"reason", to_string(c.reason)}, {"text", c.text}});
    j["waypoints_mm"] = nlohmann::json::array();
    for (const auto& w : r.waypoints_mm) j["waypoints_mm"].push_back(point_json(w));
    j["turn_ends"] = r.turn_ends;
    j["driven_mm"] = r.driven_mm;
    j["boundary_samples"] = nlohmann::json::array();
    for (const auto& s : r.boundary_samples) {
      j["boundary_samples"].push_back({{"position_mm", point_json(s.position_mm)},
                                       {"value_dbm", s.value_dbm},
                                       {"arc_mm", s.arc_mm}});
    }
    if (r.final_value_dbm) j["final_value_dbm"] = *r.final_value_dbm;
    out["robots"].push_back(std::move(j));
  }
  return out;
}

SwarmMoves plan_from_json(const ConfigNode& root, std::vector<int>& ids) {
  root.reject_unknown_keys(
      {"format", "mode", "turn_order", "arrangement_sweeps", "notes", "robots"});
  if (root.string("format", std::nullopt) != "swarm-plan/1")
    root.fail("format", "must be \"swarm-plan/1\"");
  SwarmMoves plan;
  plan.mode = enum_from(root, "mode", kModes);
  plan.arrangement_sweeps = static_cast<int>(root.integer("arrangement_sweeps", 0, 0, 1000000000));
  if (root.has("notes")) {
    for (const ConfigNode& n : root.elements("notes")) {
      if (!n.json().is_string()) throw_input_error(n.source(), n.path(), "must be a string");
      plan.notes.push_back(n.json().get<std::string>());
    }
  }
  ids.clear();
  for (const ConfigNode& r : root.elements("robots")) {
    r.reject_unknown_keys({"id", "requested_target_mm", "final_target_mm", "target_changed",
                           "decision", "hit_obstacle", "strategy1_tries", "changes", "waypoints_mm",
                           "turn_ends", "driven_mm", "boundary_samples", "final_value_dbm"});
    RobotMove p;
    ids.push_back(
        static_cast<int>(r.integer("id", std::nullopt, 0, std::numeric_limits<int>::max())));
    p.requested_target_mm = read_plan_point(r, "requested_target_mm");
    p.final_target_mm = read_plan_point(r, "final_target_mm");
    p.target_changed = r.boolean("target_changed", std::nullopt);
    p.decision = enum_from(r, "decision", kDecisions);
    p.hit_obstacle = static_cast<int>(r.integer("hit_obstacle", -1, -1, 1000000));
    p.strategy1_tries = static_cast<int>(r.integer("strategy1_tries", 0, 0, 1000000));
    for (const ConfigNode& c : r.elements("changes")) {
      c.reject_unknown_keys({"reason", "text"});
      p.changes.push_back({enum_from(c, "reason", kReasons), c.string("text", std::string())});
    }
    for (const ConfigNode& w : r.elements("waypoints_mm")) {
      const auto& j = w.json();
      if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
        throw_input_error(w.source(), w.path(), "a waypoint must be [x, y] in mm", j.dump());
      }
      p.waypoints_mm.emplace_back(j[0].get<double>(), j[1].get<double>());
    }
    if (p.waypoints_mm.empty()) r.fail("waypoints_mm", "must hold at least the start");
    for (const ConfigNode& t : r.elements("turn_ends")) {
      const auto& j = t.json();
      if (!j.is_number_unsigned() || j.get<std::size_t>() >= p.waypoints_mm.size()) {
        throw_input_error(t.source(), t.path(), "must index waypoints_mm", j.dump());
      }
      p.turn_ends.push_back(j.get<std::size_t>());
    }
    p.driven_mm = r.number("driven_mm", std::nullopt, 0.0, 1e12);
    if (r.has("boundary_samples")) {
      for (const ConfigNode& s : r.elements("boundary_samples")) {
        s.reject_unknown_keys({"position_mm", "value_dbm", "arc_mm"});
        p.boundary_samples.push_back({read_plan_point(s, "position_mm"),
                                      s.number("value_dbm", std::nullopt, -1e6, 1e6),
                                      s.number("arc_mm", std::nullopt, 0.0, 1e12)});
      }
    }
    if (r.has("final_value_dbm"))
      p.final_value_dbm = r.number("final_value_dbm", std::nullopt, -1e6, 1e6);
    plan.robots.push_back(std::move(p));
  }
  if (root.has("turn_order")) {
    for (const ConfigNode& t : root.elements("turn_order")) {
      const auto& j = t.json();
      const auto it =
          j.is_number_integer() ? std::find(ids.begin(), ids.end(), j.get<int>()) : ids.end();
      if (it == ids.end())
        throw_input_error(t.source(), t.path(), "must be the id of a robot in the plan", j.dump());
      plan.turn_order.push_back(static_cast<std::size_t>(it - ids.begin()));
    }
  }
  return plan;
}

}  // namespace swarm::planning
