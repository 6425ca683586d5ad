#pragma once
// Shared by the tests that check one way of running against another (fast path, lanes): every
// figure of a run equal bit for bit, and the parameters of each variant as the paper sets them.
#include <gtest/gtest.h>

#include "swarm/experiment/runner.hpp"

namespace swarm::experiment::testing {

inline void expect_same_run(const RunResult& a, const RunResult& b) {
  EXPECT_EQ(a.gbest_db, b.gbest_db);
  EXPECT_EQ(a.gbest_mm, b.gbest_mm);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.total_distance_mm, b.total_distance_mm);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.stop, b.stop);
}

/// The paper's parameters of variant v (inertia with w1 = 4, constriction phi = 4.1, SPSO's
/// standard ones; original is inertia with w = 1), with topology t and confinement c.
inline pso::Params variant_params(pso::Variant v, pso::Topology t, pso::Confinement c) {
  using pso::Variant;
  pso::Params p = v == Variant::kConstriction ? pso::Params::constriction_factor(4.1, 500.0)
                  : v == Variant::kSpso2006 || v == Variant::kSpso2011
                      ? pso::Params::spso(v, t)
                      : pso::Params::inertia_weight(4.0);
  p.variant = v;
  p.topology = t;
  p.confinement = c;
  if (v == Variant::kOriginal) p.w = 1.0;
  return p;
}

}  // namespace swarm::experiment::testing
