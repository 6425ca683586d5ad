#include "swarm/planning/options_config.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "swarm/core/error.hpp"

namespace swarm::planning {
namespace {

using O = PlanningOptions;

std::string number_text(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

OptionRange real(std::string_view field, double O::*member, double min, bool min_open, double max,
                 bool max_open = false, double O::*max_of = nullptr) {
  OptionRange r;
  r.field = field;
  r.real = member;
  r.min = min;
  r.min_open = min_open;
  r.max = max;
  r.max_open = max_open;
  r.max_of = max_of;
  return r;
}

OptionRange whole(std::string_view field, int O::*member, double min, double max) {
  OptionRange r;
  r.field = field;
  r.whole = member;
  r.min = min;
  r.max = max;
  return r;
}

bool listed(std::initializer_list<std::string_view> fields, std::string_view field) {
  return std::find(fields.begin(), fields.end(), field) != fields.end();
}

StaticStrategy strategy_named(const std::string& name) {
  if (name == "none") return StaticStrategy::kNone;
  if (name == "strategy2") return StaticStrategy::kStrategy2;
  return StaticStrategy::kStrategy1;
}

}  // namespace

double OptionRange::value(const PlanningOptions& o) const {
  return real ? o.*real : static_cast<double>(o.*whole);
}

double OptionRange::upper(const PlanningOptions& o) const { return max_of ? o.*max_of : max; }

std::string OptionRange::range_text(const PlanningOptions& o) const {
  std::string bound = number_text(upper(o));
  if (max_of) {
    for (const auto& r : option_ranges()) {
      if (r.real == max_of) bound = std::string(r.field) + " = " + bound;
    }
  }
  return "must be in " + std::string(min_open ? "(" : "[") + number_text(min) + ", " + bound +
         (max_open ? ")" : "]");
}

bool OptionRange::accepts(double x, const PlanningOptions& o) const {
  const double hi = upper(o);
  return std::isfinite(x) && (min_open ? x > min : x >= min) && (max_open ? x < hi : x <= hi);
}

const std::vector<OptionRange>& option_ranges() {
  static const std::vector<OptionRange> table{
      real("robot_radius_mm", &O::robot_radius_mm, 0.0, true, 10000.0),
      real("point_clearance_mm", &O::point_clearance_mm, 0.0, true, 1000.0),
      real("repulsion_scale", &O::repulsion_scale, 0.0, true, 1.0),
      // Algorithm 2 repels to 2R + slack: more than R would push robots apart needlessly far.
      real("arrangement_slack_mm", &O::arrangement_slack_mm, 0.0, true, 0.0, false,
           &O::robot_radius_mm),
      // The repulsion closes gaps below the slack only.
      real("arrangement_gap_mm", &O::arrangement_gap_mm, 0.0, false, 0.0, true,
           &O::arrangement_slack_mm),
      whole("arrangement_max_sweeps", &O::arrangement_max_sweeps, 1, 1e6),
      whole("strategy1_max_tries", &O::strategy1_max_tries, 1, 1e6),
      real("boundary_sample_spacing_mm", &O::boundary_sample_spacing_mm, 0.0, true, 1e6),
      // A boundary walk needs three samples to have a strongest one that is not an end.
      whole("boundary_max_samples", &O::boundary_max_samples, 3, 1e6),
  };
  return table;
}

void read_planning_options(const ConfigNode& node, std::initializer_list<std::string_view> fields,
                           PlanningOptions& o) {
  if (listed(fields, "strategy")) {
    o.strategy = strategy_named(
        node.string("strategy", to_string(o.strategy), {"none", "strategy1", "strategy2"}));
  }
  if (listed(fields, "collision_avoidance")) {
    o.collision_avoidance = node.boolean("collision_avoidance", o.collision_avoidance);
  }
  constexpr double kBig = std::numeric_limits<double>::max();
  constexpr auto kMaxInt = static_cast<std::int64_t>(std::numeric_limits<int>::max());
  for (const auto& r : option_ranges()) {
    if (!listed(fields, r.field) || !node.has(r.field)) continue;
    if (r.real) o.*r.real = node.number(r.field, std::nullopt, -kBig, kBig);
    if (r.whole)
      o.*r.whole = static_cast<int>(node.integer(r.field, std::nullopt, -kMaxInt, kMaxInt));
  }
  for (const auto& r : option_ranges()) {
    if (r.accepts(r.value(o), o)) continue;
    // A value the file set is named with its JSON path; one it did not set (a default, the
    // world's radius) came with the reader, and the file's other values may be what it bounds.
    if (listed(fields, r.field) && node.has(r.field)) node.fail(r.field, r.range_text(o));
    throw_input_error(node.source(), r.field, r.range_text(o), number_text(r.value(o)));
  }
}

void check_planning_options(const PlanningOptions& o, std::string_view where) {
  for (const auto& r : option_ranges()) {
    if (!r.accepts(r.value(o), o)) {
      throw_input_error(where, r.field, r.range_text(o), number_text(r.value(o)));
    }
  }
}

}  // namespace swarm::planning
