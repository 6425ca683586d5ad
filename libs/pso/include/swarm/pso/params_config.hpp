#pragma once
// PSO parameters from JSON configuration (experiment files, the optimizer service). The keys,
// their ranges and the variants that take them are the rows of swarm/pso/param_table.hpp; what a
// key not given defaults to is Params::defaults(variant). "variant" is required; a key that does
// not apply to the chosen variant, topology or acquisition is an error, not silently ignored.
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
