#pragma once
// A field chosen by JSON configuration, so every tool and service names its map the same way:
//   {"type": "default"}                                   the default synthetic map
//   {"type": "survey", "file": "x.csv", "grid_step_mm": 50, "method": "gaussian_kernel",
//    "neighbours": 16, "kernel_sigma_mm": 150, "idw_power": 2}      (file relative to base_dir)
//   {"type": "synthetic", "seed": 7, "width_mm": 5000, "height_mm": 5000, "source_x_mm": 2500,
//    "source_y_mm": 2500, "source_dbm": -28, "path_loss_exponent": 4, "reference_distance_mm":
//    1000, "shadowing_sigma_db": 2, "shadowing_correlation_mm": 500, "fading_sigma_db": 2,
//    "fading_correlation_mm": 150, "grid_step_mm": 50, "quantize": true, "source_margin_db": 1,
//    "source_plateau_radius_mm": 100}
//    (every key optional; defaults are the default map's, so {"type":"synthetic","seed":7} is the
//    default map's roughness with another seed)
//   {"type": "theoretical", "width_mm", "height_mm", "source_x_mm", "source_y_mm", "source_dbm",
//    "alpha": 2, "distance_unit_mm": 1000}
// Bounds start at (0, 0). Unknown keys and out-of-range values are InputErrors naming file, path
// and value.
#include <filesystem>

#include "swarm/core/config.hpp"
#include "swarm/field/field.hpp"

namespace swarm::field {

FieldPtr field_from_config(const swarm::ConfigNode& node, const std::filesystem::path& base_dir);

}  // namespace swarm::field
