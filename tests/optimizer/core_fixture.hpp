#pragma once
// Shared by the optimizer tests: the default world, the paper's set 2, and an ideal robot+rssi loop
// fed straight into an OptimizerCore (no DDS).
#include <cstdint>
#include <string>
#include <vector>

#include "swarm/msg/types.hpp"
#include "swarm/optimizer/core.hpp"
#include "swarm/pso/random.hpp"
#include "swarm/world/world.hpp"

namespace swarm::optimizer::test {

constexpr std::int64_t kSecond = 1'000'000'000;

/// Inertia w1 = 3, v_max 500 (Table I set 2) on the default world (5 robots, seed 1).
inline OptimizerConfig set2_config() {
  return parse_config(ConfigNode::parse(
      R"({"pso": {"variant": "inertia", "w": 3, "v_max": 500, "stall_iterations": 20,
                  "max_iterations": 1000},
          "run_id": "test-run"})",
      "test config"));
}

/// The service's options for `c` (swarm/optimizer/core.hpp), run "test-run" unless it names one.
inline CoreOptions core_options(const OptimizerConfig& c) {
  return swarm::optimizer::core_options(c, c.run_id.empty() ? "test-run" : c.run_id);
}

/// The sample an ideal robot sends after reaching `target` (executed = target).
inline swarm::msg::RssiSample sample_at(const swarm::world::World& w, std::uint32_t robot,
                                        std::uint32_t iteration, double x, double y,
                                        const std::string& run_id = "test-run") {
  swarm::msg::RssiSample s;
  s.header().run_id(run_id);
  s.robot_id(robot);
  s.iteration(iteration);
  s.position().x_mm(x);
  s.position().y_mm(y);
  s.rssi_dbm(w.field->rssi_dbm(Eigen::Vector2d(x, y)));
  s.sample_count(1);
  s.source("test");
  return s;
}

/// Samples of every target of `targets`, in the order given by `reverse`.
inline std::vector<swarm::msg::RssiSample> ideal_samples(const swarm::world::World& w,
                                                         const swarm::msg::IterationTargets& t,
                                                         bool reverse = false) {
  std::vector<swarm::msg::RssiSample> out;
  for (const auto& target : t.targets()) {
    out.push_back(sample_at(w, target.robot_id(), t.iteration(), target.target().x_mm(),
                            target.target().y_mm()));
  }
  if (reverse) std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace swarm::optimizer::test
