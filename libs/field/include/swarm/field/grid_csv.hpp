#pragma once
// Any field written out as a regular-grid survey CSV (x_mm,y_mm,rssi_dbm, one row per node, a
// comment header saying what it is), so other tools sample exactly the same field. Reading the
// file back with load_survey() gives the same values at the nodes (the grid is used as is).
#include <filesystem>

#include "swarm/field/field.hpp"

namespace swarm::field {

/// Nodes of GridGeometry::spanning(field.bounds(), step_mm), i.e. spacing <= step_mm with nodes on
/// all four edges; rows ordered by y then x; values in the shortest form that reads back
/// bit-identical. Throws InputError if the file cannot be written or step_mm is not positive.
void write_grid_csv(const Field& field, const std::filesystem::path& file, double step_mm);

}  // namespace swarm::field
