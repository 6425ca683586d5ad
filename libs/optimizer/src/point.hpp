#pragma once
// A position of the engine (Eigen, mm) as the messages carry it.
#include <Eigen/Core>

#include "swarm/msg/types.hpp"

namespace swarm::optimizer::detail {

inline swarm::msg::Point2 point(const Eigen::Vector2d& p) {
  swarm::msg::Point2 q;
  q.x_mm(p.x());
  q.y_mm(p.y());
  return q;
}

}  // namespace swarm::optimizer::detail
