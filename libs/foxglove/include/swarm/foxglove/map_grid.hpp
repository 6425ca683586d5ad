#pragma once
// A floor map as Foxglove's Grid (on rt/swarm/map): one byte a cell of the map, 0 where a robot's
// centre may be, 50 where the robots' radius keeps it out, 100 on the map's obstacles (occupied,
// and unknown unless the map lets robots through); metres in the arena's frame, as the belief
// grid. Foxglove's 3D panel draws it under the robots, live and from recordings.
#include <cstdint>

#include "swarm/map/inflated_grid.hpp"
#include "swarm/msg/types.hpp"

namespace swarm::foxglove {

inline constexpr std::uint8_t kMapFree = 0;
inline constexpr std::uint8_t kMapKeptOut = 50;
inline constexpr std::uint8_t kMapObstacle = 100;

/// The grid of `floor` (the map inflated by the robots' radius), stamped stamp_ns.
::foxglove::Grid map_grid(const map::InflatedGrid& floor, std::int64_t stamp_ns);

}  // namespace swarm::foxglove
