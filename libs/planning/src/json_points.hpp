#pragma once
// A point in the planning JSON files (scenarios, plans): [x, y] in mm. Internal to swarm_planning.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string_view>
#include <vector>

#include "swarm/core/config.hpp"

namespace swarm::planning::detail {

inline nlohmann::json point_json(const Eigen::Vector2d& p) {
  return nlohmann::json::array({p.x(), p.y()});
}

/// parent[key] as [x, y], each coordinate within +-limit_mm; InputError otherwise.
inline Eigen::Vector2d read_point(const ConfigNode& parent, std::string_view key, double limit_mm) {
  const std::vector<double> xy = parent.numbers(key, -limit_mm, limit_mm);
  if (xy.size() != 2) parent.fail(key, "must be [x, y] in mm");
  return {xy[0], xy[1]};
}

}  // namespace swarm::planning::detail
