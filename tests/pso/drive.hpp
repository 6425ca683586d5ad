#pragma once
// Test helper: runs an engine to the end with ideal robots (executed = target).
#include <functional>

#include "swarm/pso/engine.hpp"

namespace swarm::pso::testing {

using Cost = std::function<double(const Eigen::Vector2d&)>;

/// Tells every awaited particle its target and cost; returns after one completed iteration.
inline void step(Engine& e, const Cost& cost) {
  for (int k = 0; k < e.size(); ++k) {
    if (e.awaiting(k)) e.tell(k, e.target(k), cost(e.target(k)));
  }
}

inline void run_to_end(Engine& e, const Cost& cost) {
  while (!e.finished()) step(e, cost);
}

}  // namespace swarm::pso::testing
