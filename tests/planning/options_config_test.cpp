// PlanningOptions' one table of ranges: read from files and checked by PlanningProblem alike, so
// a value is accepted or refused the same way by every entry point.
#include "swarm/planning/options_config.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <sstream>

#include "swarm/core/error.hpp"
#include "swarm/planning/scenario.hpp"
#include "test_support.hpp"

namespace swarm::planning {
namespace {

using testing::error_of;

/// A value just outside the row's range (below its minimum, or above its maximum for defaults).
double outside(const OptionRange& r, const PlanningOptions& o) {
  if (r.max_open || r.max_of) return r.upper(o) + (r.whole ? 1.0 : 0.5);
  return r.min_open ? r.min : r.min - 1.0;
}

std::string json_number(const OptionRange& r, double x) {
  std::ostringstream out;
  if (r.whole) {
    out << static_cast<long long>(x);
  } else {
    out << x;
  }
  return out.str();
}

TEST(PlanningOptionRanges, TheDefaultsAreInsideTheTable) {
  EXPECT_NO_THROW(check_planning_options(PlanningOptions{}, "defaults"));
  EXPECT_EQ(option_ranges().size(), 9u);
  for (const auto& r : option_ranges()) {
    EXPECT_TRUE(r.accepts(r.default_value(), PlanningOptions{})) << r.field;
  }
}

TEST(PlanningOptionRanges, AValueOutsideItsRangeIsRefusedNamingFileFieldAndValue) {
  for (const auto& r : option_ranges()) {
    PlanningOptions o;
    const double bad = outside(r, o);
    const std::string text = json_number(r, bad);
    const auto node =
        ConfigNode::parse("{\"" + std::string(r.field) + "\": " + text + "}", "options.json");
    const std::string read = error_of([&] {
      PlanningOptions mine;
      read_planning_options(node, {r.field}, mine);
    });
    EXPECT_NE(read.find("options.json: " + std::string(r.field) + ": must be in"),
              std::string::npos)
        << read;
    EXPECT_NE(read.find("(got " + text + ")"), std::string::npos) << read;
    // The library refuses the same value with the same range.
    if (r.real) o.*r.real = bad;
    if (r.whole) o.*r.whole = static_cast<int>(bad);
    const std::string checked = error_of([&] { check_planning_options(o, "planning options"); });
    EXPECT_NE(checked.find("planning options: " + std::string(r.field)), std::string::npos)
        << checked;
    EXPECT_EQ(read.substr(read.find(": must be in")), checked.substr(checked.find(": must be in")))
        << r.field;
  }
}

TEST(PlanningOptionRanges, BoundsByOtherOptionsAndUnlistedFields) {
  // The slack is bounded by the radius, the gap by the slack (values read before them).
  const auto node = ConfigNode::parse(
      R"({"robot_radius_mm": 50, "arrangement_slack_mm": 20, "arrangement_gap_mm": 20})", "f.json");
  PlanningOptions o;
  EXPECT_EQ(error_of([&] {
              read_planning_options(
                  node, {"robot_radius_mm", "arrangement_slack_mm", "arrangement_gap_mm"}, o);
            }),
            "f.json: arrangement_gap_mm: must be in [0, arrangement_slack_mm = 20) (got 20)");
  // A field the reader does not list is not read (the reader's reject_unknown_keys refuses it).
  PlanningOptions p;
  read_planning_options(node, {"robot_radius_mm"}, p);
  EXPECT_EQ(p.robot_radius_mm, 50.0);
  EXPECT_EQ(p.arrangement_slack_mm, PlanningOptions{}.arrangement_slack_mm);
  // A bound that comes from the reader (the world's radius) still names the file.
  PlanningOptions small;
  small.robot_radius_mm = 10.0;
  const auto slack = ConfigNode::parse(R"({"arrangement_slack_mm": 15})", "g.json");
  EXPECT_EQ(error_of([&] { read_planning_options(slack, {"arrangement_slack_mm"}, small); }),
            "g.json: arrangement_slack_mm: must be in (0, robot_radius_mm = 10] (got 15)");
}

TEST(PlanningOptionRanges, StrategyAndCollisionAvoidanceAreReadWhenListed) {
  const auto node =
      ConfigNode::parse(R"({"strategy": "strategy2", "collision_avoidance": false})", "s.json");
  PlanningOptions o;
  read_planning_options(node, {"strategy", "collision_avoidance"}, o);
  EXPECT_EQ(o.strategy, StaticStrategy::kStrategy2);
  EXPECT_FALSE(o.collision_avoidance);
  const auto bad = ConfigNode::parse(R"({"strategy": "bug2"})", "s.json");
  EXPECT_NE(error_of([&] { read_planning_options(bad, {"strategy"}, o); }).find("bug2"),
            std::string::npos);
}

TEST(PlanningOptionRanges, SwarmPlansScenariosUseTheTable) {
  // point_clearance_mm 0 is outside (0, 1000]: refused by the scenario reader as by the library.
  const std::string e = error_of([] {
    parse_scenario(ConfigNode::parse(R"({"arena": {"min_mm": [0, 0], "max_mm": [5000, 5000]},
        "point_clearance_mm": 0, "robots": []})",
                                     "scenario.json"),
                   ".");
  });
  EXPECT_NE(e.find("scenario.json: point_clearance_mm: must be in (0, 1000] (got 0)"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace swarm::planning
