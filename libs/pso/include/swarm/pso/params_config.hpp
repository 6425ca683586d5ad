#pragma once
// PSO parameters from JSON configuration (experiment files, the optimizer service). Keys:
//   variant            "original" | "inertia" | "constriction" | "spso2006" | "spso2011" (required)
//   swarm_size         particles, [1, 1024]; default 12 for SPSO (10 + floor(2 sqrt(2))), else 5
//   c1, c2             original, inertia, constriction: default 2 and 2
//   phi                constriction only, > 4: sets c1 = c2 = phi / 2 (instead of c1, c2)
//   w                  inertia: initial weight w_1 (default 2); SPSO: fixed weight (0.721)
//   w_damping          inertia only: lambda in (0, 1] (default 0.95)
//   c                  SPSO only: acceleration (default 1.193)
//   topology           "full" | "ring" | "adaptive_random" (default "full")
//   informants         adaptive_random only: K (default 3)
//   v_max              mm per iteration, > 0 (default 500)
//   confinement        "paper" (Constraint 1) | "spso" (SPSO variants only); default "paper"
//   stall_iterations   default 20;  max_iterations  default 1000
// A key that does not apply to the chosen variant or topology is an error, not silently ignored.
#include <string_view>
#include <vector>

#include "swarm/core/config.hpp"
#include "swarm/pso/params.hpp"

namespace swarm::pso {

/// The keys above, for callers that reject unknown keys around their own.
const std::vector<std::string_view>& param_keys();

/// Reads the parameters from `layers`: each key comes from the first layer that has it (e.g. an
/// experiment set, then the file's defaults). Errors name the file, the JSON path and the value.
/// The search box is needed for the full validation (it comes from the field).
Params params_from_config(const std::vector<ConfigNode>& layers, const Box& box);

}  // namespace swarm::pso
