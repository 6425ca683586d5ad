#pragma once
// Where the robots of a world stand before a run: the generated layouts of world.robots.start
// ("row", "grid") in a start area. Pure functions; a layout that cannot hold the robots returns
// nothing and says why, and parse_world() turns that into an InputError naming the field.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "swarm/world/world.hpp"

namespace swarm::world::detail {

/// Robots 1..count evenly across the area's width, max(2R, 200 mm) above its lower edge (at
/// mid-height in an area lower than twice that), facing +y. Needs >= 2R between neighbours and
/// an area at least 2R high.
std::optional<std::vector<RobotSpec>> row_layout(int count, const field::Bounds& area,
                                                 double radius_mm, std::string& why);

/// Robots 1..count on a square grid of `spacing_mm` (>= 2R), row by row from the bottom left,
/// the block centred in the area, every robot's body inside the area, facing +y. As square as
/// the area allows.
std::optional<std::vector<RobotSpec>> grid_layout(int count, const field::Bounds& area,
                                                  double radius_mm, double spacing_mm,
                                                  std::string& why);

/// Robots 1..count on the points of a square grid of `spacing_mm` over the area (bodies inside
/// it) where `on_floor` holds, row by row from the bottom left: the layout on a floor map, whose
/// walls and furniture leave gaps in any regular layout.
std::optional<std::vector<RobotSpec>> floor_layout(
    int count, const field::Bounds& area, double radius_mm, double spacing_mm,
    const std::function<bool(const Eigen::Vector2d&)>& on_floor, std::string& why);

}  // namespace swarm::world::detail
