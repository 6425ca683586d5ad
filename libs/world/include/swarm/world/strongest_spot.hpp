#pragma once
// The strongest spot of a field that robots can reach on a floor with walls: what a search on a
// floor map is judged against (the field's own maximum may lie in a wall, under furniture, or
// closer to a wall than a robot's radius).
#include "swarm/field/field.hpp"
#include "swarm/planning/problem.hpp"
#include "swarm/world/world.hpp"

namespace swarm::world {

/// The field's strongest point among those where a robot centre may stand in `problem` (free after
/// its clearance, on the floor region robots start on). A grid field is searched at its nodes
/// (its interpolation peaks at one), any other field every 20 mm. InputError naming the map when
/// no point of the field is reachable.
field::StrongestSpot strongest_reachable_spot(const field::Field& field,
                                              const planning::PlanningProblem& problem);

/// What a run in `world` is judged against: on a floor map, the strongest spot a robot of the
/// world's radius can reach (robots keep their radius from walls and furniture); else the field's
/// maximum.
field::StrongestSpot strongest_spot_of(const World& world);

}  // namespace swarm::world
