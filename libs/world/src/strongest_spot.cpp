#include "swarm/world/strongest_spot.hpp"

#include <cmath>
#include <limits>

#include "swarm/core/error.hpp"
#include "swarm/field/grid_field.hpp"

namespace swarm::world {

field::StrongestSpot strongest_reachable_spot(const field::Field& field,
                                              const planning::PlanningProblem& problem) {
  field::StrongestSpot best{-std::numeric_limits<double>::infinity(), {}};
  auto consider = [&](const Eigen::Vector2d& p, double dbm) {
    if (dbm > best.dbm && problem.point_is_free(p)) {
      best = {dbm, p};
    }
  };
  if (const auto* grid = dynamic_cast<const field::GridField*>(&field)) {
    const auto& g = grid->geometry();
    for (int iy = 0; iy < g.ny; ++iy) {
      for (int ix = 0; ix < g.nx; ++ix) consider(g.node_mm(ix, iy), grid->node_value(ix, iy));
    }
  } else {
    constexpr double kStepMm = 20.0;
    const field::Bounds b = field.bounds();
    for (double y = b.min_y_mm; y <= b.max_y_mm; y += kStepMm) {
      for (double x = b.min_x_mm; x <= b.max_x_mm; x += kStepMm) {
        const Eigen::Vector2d p(x, y);
        consider(p, field.rssi_dbm(p));
      }
    }
  }
  if (!std::isfinite(best.dbm)) {
    throw_input_error(problem.map().source(), "",
                      "no point of the field (" + field.describe() + ") is reachable free floor");
  }
  return best;
}

field::StrongestSpot strongest_spot_of(const World& world) {
  if (!world.obstacles->floor()) return field::strongest_spot(*world.field);
  planning::PlanningOptions options;
  options.strategy = planning::StaticStrategy::kNone;
  options.collision_avoidance = true;
  options.robot_radius_mm = world.robot_radius_mm;
  return strongest_reachable_spot(*world.field,
                                  planning::PlanningProblem(*world.obstacles, options));
}

}  // namespace swarm::world
