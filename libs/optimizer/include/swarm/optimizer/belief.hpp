#pragma once
// What the search believes, as the optimizer publishes it each iteration on rt/swarm/belief: every
// particle's memory, Gbest and the source estimate; for the surrogate also its model's mean and
// standard deviation on a coarse grid over the arena and where it sent each robot. The same model
// goes out as Foxglove's Grid on rt/swarm/belief_grid, which Foxglove's 3D panel draws as it is.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarm/msg/types.hpp"
#include "swarm/pso/engine.hpp"

namespace swarm::optimizer {

/// The grid never has more cells than this along either side (the model's own grid, every k-th
/// node, when the arena is larger): 96 x 96 cells are 85 KB a belief.
inline constexpr int kBeliefGridMaxSide = 96;

/// The engine's belief after its last completed iteration; particle k is robot_ids[k].
swarm::msg::Belief make_belief(const pso::Engine& engine,
                               const std::vector<std::uint32_t>& robot_ids,
                               const std::string& run_id, std::int64_t stamp_ns);

/// The belief's grid as a foxglove::Grid in metres, frame "arena", two float32 fields per cell
/// (mean_dbm at offset 0, sd_db at offset 4); nothing when the belief has no grid (PSO).
std::optional<::foxglove::Grid> belief_grid(const swarm::msg::Belief& belief);

}  // namespace swarm::optimizer
