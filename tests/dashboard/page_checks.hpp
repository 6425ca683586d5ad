#pragma once
// The assertions every "watch a run in the browser" test makes on what the page showed last:
// each robot with a known state and not lost, the six services healthy at some point, and the
// final Gbest that the launcher's --json reports.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "dashboard/browser.hpp"

namespace swarm::test {

inline void expect_page_showed_the_run(const PageWatch& watch, const nlohmann::json& result,
                                       std::size_t robot_count) {
  ASSERT_FALSE(watch.last_live.empty()) << "no dump showed a robot";
  const auto robots = rows(watch.last_live, "robot");
  ASSERT_EQ(robots.size(), robot_count);
  const std::set<std::string> states{"ROBOT_IDLE",    "ROBOT_WAITING", "ROBOT_MOVING",
                                     "ROBOT_ARRIVED", "ROBOT_STOPPED", "ROBOT_FAULT"};
  for (std::size_t i = 0; i < robots.size(); ++i) {
    EXPECT_EQ(robots[i].at("robot"), std::to_string(i + 1));
    EXPECT_TRUE(states.count(robots[i].at("state"))) << robots[i].at("state");
    EXPECT_EQ(robots[i].at("lost"), "false");
  }
  EXPECT_TRUE(watch.saw_healthy) << "no dump showed the six services healthy";
  const auto shown = attribute(watch.last_live, "gbest", "data-dbm");
  ASSERT_FALSE(shown.empty());
  EXPECT_NEAR(std::stod(shown), result["gbest_dbm"].get<double>(), 0.006);
}

}  // namespace swarm::test
