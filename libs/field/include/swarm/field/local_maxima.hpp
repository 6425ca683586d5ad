#pragma once
// Counting the local maxima of a field: how multimodal a map is, i.e. how many traps it sets for
// a swarm.
#include <vector>

#include "swarm/field/field.hpp"

namespace swarm::field {

struct LocalMaximum {
  Eigen::Vector2d position_mm;  ///< the plateau's node nearest to its centroid
  double value_dbm = 0.0;
  int plateau_nodes = 1;  ///< nodes sharing the value (quantized maps have plateaus)
};

/// Local maxima of the field sampled on the regular grid of about step_mm spacing spanning its
/// bounds (GridGeometry::spanning). A maximum is a plateau, a set of 8-connected nodes with equal
/// value, none of whose 8-neighbours is higher; on a quantized map a flat top of several nodes is
/// one maximum, not several. Sorted by value, strongest first. The global maximum is included.
std::vector<LocalMaximum> find_local_maxima(const Field& field, double step_mm);

/// find_local_maxima(field, step_mm).size().
int count_local_maxima(const Field& field, double step_mm);

}  // namespace swarm::field
