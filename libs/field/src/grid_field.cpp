#include "swarm/field/grid_field.hpp"

#include <cmath>
#include <string>

#include "swarm/core/error.hpp"

namespace swarm::field {

GridGeometry GridGeometry::spanning(const Bounds& b, double step_mm) {
  if (!(step_mm > 0.0) || !std::isfinite(step_mm)) {
    throw_input_error("grid", "step_mm", "must be a positive number", std::to_string(step_mm));
  }
  GridGeometry g;
  g.origin_x_mm = b.min_x_mm;
  g.origin_y_mm = b.min_y_mm;
  // Round up so the spacing never exceeds the requested step; at least one cell per axis.
  g.nx = std::max(2, static_cast<int>(std::ceil(b.width_mm() / step_mm - 1e-9)) + 1);
  g.ny = std::max(2, static_cast<int>(std::ceil(b.height_mm() / step_mm - 1e-9)) + 1);
  g.step_x_mm = b.width_mm() / (g.nx - 1);
  g.step_y_mm = b.height_mm() / (g.ny - 1);
  return g;
}

GridField::GridField(GridGeometry geometry, std::vector<double> values, std::string description)
    : geo_(geometry), values_(std::move(values)), description_(std::move(description)) {
  if (geo_.nx < 2 || geo_.ny < 2) {
    throw_input_error(description_, "grid", "needs at least 2 nodes along each axis",
                      std::to_string(geo_.nx) + " x " + std::to_string(geo_.ny));
  }
  if (!(geo_.step_x_mm > 0.0) || !(geo_.step_y_mm > 0.0)) {
    throw_input_error(description_, "grid", "step must be positive");
  }
  if (values_.size() != static_cast<std::size_t>(geo_.nx) * static_cast<std::size_t>(geo_.ny)) {
    throw_input_error(description_, "grid", "value count does not match nx * ny",
                      std::to_string(values_.size()));
  }
  bounds_ = geo_.bounds();
  inv_step_x_ = 1.0 / geo_.step_x_mm;
  inv_step_y_ = 1.0 / geo_.step_y_mm;
  max_fx_ = geo_.nx - 1;
  max_fy_ = geo_.ny - 1;
  std::size_t best = 0;
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (!std::isfinite(values_[i])) {
      throw_input_error(description_, "grid", "value is not finite", std::to_string(values_[i]));
    }
    if (values_[i] > values_[best]) best = i;
  }
  // Bilinear interpolation never exceeds its corner values, so the best node is the field's max.
  // If several nodes share it (a saturated plateau around a source), the argmax is the tied node
  // nearest to their centroid: the middle of the plateau, not its first row.
  max_dbm_ = values_[best];
  auto node_of = [this](std::size_t i) {
    return geo_.node_mm(static_cast<int>(i % geo_.nx), static_cast<int>(i / geo_.nx));
  };
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  int tied = 0;
  for (std::size_t i = best; i < values_.size(); ++i) {
    if (values_[i] == max_dbm_) centroid += node_of(i), ++tied;
  }
  centroid /= tied;
  argmax_mm_ = node_of(best);
  for (std::size_t i = best; i < values_.size(); ++i) {
    if (values_[i] == max_dbm_ &&
        (node_of(i) - centroid).squaredNorm() < (argmax_mm_ - centroid).squaredNorm()) {
      argmax_mm_ = node_of(i);
    }
  }
}

}  // namespace swarm::field
