#pragma once
// PlanningOptions from configuration files: one table of ranges, read by every file that sets
// planning options (the planner's config, swarm-plan's scenarios, swarm-experiment's files) and
// checked by PlanningProblem itself, so a file that passes its reader never fails inside the
// library. Defaults are PlanningOptions{}'s (or the reader's, e.g. the world's robot radius).
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "swarm/core/config.hpp"
#include "swarm/planning/problem.hpp"

namespace swarm::planning {

/// One number of PlanningOptions: its name in files (= the struct member), its range and default.
struct OptionRange {
  std::string_view field;
  double PlanningOptions::*real = nullptr;  ///< the member, when it is a real number
  int PlanningOptions::*whole = nullptr;    ///< the member, when it is a whole number
  double min = 0.0;
  bool min_open = false;  ///< true: (min, ...; false: [min, ...
  double max = 0.0;
  bool max_open = false;  ///< true: ..., max); false: ..., max]
  /// When set, the maximum is this other option's value (read before this one), not `max`.
  double PlanningOptions::*max_of = nullptr;

  double value(const PlanningOptions& o) const;
  double default_value() const { return value(PlanningOptions{}); }
  /// The upper bound for `o` (max, or the value of max_of).
  double upper(const PlanningOptions& o) const;
  /// "must be in (0, 1000]", with the other option's name and value when the bound is one.
  std::string range_text(const PlanningOptions& o) const;
  bool accepts(double value, const PlanningOptions& o) const;
};

/// Every number of PlanningOptions, in reading order (a bound comes before what it bounds).
const std::vector<OptionRange>& option_ranges();

/// Reads the listed fields (those this kind of file may set: numbers of option_ranges(),
/// "strategy": "none" | "strategy1" | "strategy2", "collision_avoidance") from `node` over the
/// values `o` holds, then checks every number of the result against the table. InputError names
/// node's file, the field's JSON path, the range and the value.
void read_planning_options(const ConfigNode& node, std::initializer_list<std::string_view> fields,
                           PlanningOptions& o);

/// Checks every number of `o` against the table; InputError names `where`, the field and value.
void check_planning_options(const PlanningOptions& o, std::string_view where);

}  // namespace swarm::planning
