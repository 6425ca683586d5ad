// swarm-optimizer's configuration: the swarm is the world's robots, bad values are named.
#include "swarm/optimizer/config.hpp"

#include <gtest/gtest.h>

#include "swarm/core/error.hpp"
#include "swarm/pso/random.hpp"

namespace swarm::optimizer {
namespace {

OptimizerConfig parse(const std::string& text) {
  return parse_config(ConfigNode::parse(text, "t.json"));
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const swarm::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OptimizerConfig, DefaultsAndSwarmSizeFromTheWorld) {
  const auto c = parse(R"({"pso": {"variant": "inertia", "w": 3},
                           "world": {"robots": {"count": 7}, "seed": 9}, "run_index": 4})");
  EXPECT_EQ(c.params.swarm_size, 7);
  EXPECT_EQ(c.params.w, 3.0);
  EXPECT_EQ(c.barrier_timeout_s, 30.0);
  EXPECT_EQ(c.robot_speed_mm_s, 0.0);  // untimed unless the launcher (or the file) says
  EXPECT_TRUE(c.exit_when_done);
  EXPECT_TRUE(c.state_file.empty());
  EXPECT_EQ(c.engine_seed(), pso::run_seed(9, 4));
  EXPECT_EQ(c.box().hi.x(), c.world.arena.max_x_mm);
  EXPECT_EQ(c.box().lo.y(), c.world.arena.min_y_mm);
  const auto d = default_config();
  EXPECT_EQ(d.params.swarm_size, static_cast<int>(d.world.robots.size()));
  EXPECT_EQ(d.params.variant, pso::Variant::kInertia);
}

TEST(OptimizerConfig, SwarmSizeMustMatchTheRobots) {
  EXPECT_EQ(parse(R"({"pso": {"variant": "inertia", "swarm_size": 5}})").params.swarm_size, 5);
  const std::string e = error_of(R"({"pso": {"variant": "inertia", "swarm_size": 6}})");
  EXPECT_NE(e.find("swarm_size"), std::string::npos) << e;
  EXPECT_NE(e.find("number of robots"), std::string::npos) << e;
}

TEST(OptimizerConfig, BadValuesAreNamed) {
  std::string e = error_of(R"({"pso": {"variant": "inertia", "wx": 3}})");
  EXPECT_NE(e.find("wx"), std::string::npos) << e;
  e = error_of(R"({"barrier_timeout_s": -1})");
  EXPECT_NE(e.find("barrier_timeout_s"), std::string::npos) << e;
  e = error_of(R"({"robot_speed_mm_s": -5})");
  EXPECT_NE(e.find("robot_speed_mm_s"), std::string::npos) << e;
  e = error_of(R"({"plan_time_factor": 0.5})");
  EXPECT_NE(e.find("plan_time_factor"), std::string::npos) << e;
  e = error_of(R"({"pso": {"variant": "inertia", "v_max": 0}})");
  EXPECT_NE(e.find("v_max"), std::string::npos) << e;
  e = error_of(R"({"extra": 1})");
  EXPECT_NE(e.find("extra"), std::string::npos) << e;
  e = error_of(R"({"pso": {"variant": "inertia", "phi": 4.1}})");
  EXPECT_NE(e.find("phi"), std::string::npos) << e;
}

}  // namespace
}  // namespace swarm::optimizer
