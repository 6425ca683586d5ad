#pragma once
// Informant links: who tells whom its Pbest. A particle's Lbest is the best Pbest among its
// informants. Sets are particle masks (swarm/pso/particle_mask.hpp), one per particle.
#include <vector>

#include "swarm/pso/params.hpp"
#include "swarm/pso/particle_mask.hpp"
#include "swarm/pso/random.hpp"

namespace swarm::pso {

struct Links {
  /// informants_of[k] has bit i set when particle i informs particle k (always bit k itself);
  /// one entry per particle.
  std::vector<Mask> informants_of;
};

/// Everyone informs everyone.
Links full_links(int n);
/// Particle k is informed by k - 1, k and k + 1 (indices modulo n).
Links ring_links(int n);
/// Clerc's adaptive random topology: each particle informs itself and `k` particles drawn
/// uniformly with replacement (so at most k + 1 distinct particles, at least itself); the
/// random numbers are drawn particle by particle, k draws each.
Links random_links(int n, int k, Rng& rng);
/// The same draw into `links` (n entries, reusing its memory), for the hot loop.
void draw_random_links(int n, int k, Rng& rng, Links& links);
/// The links of a fixed topology, or a fresh draw of the adaptive random one.
Links make_links(Topology t, int n, int k, Rng& rng);

/// Number of particles particle i informs (the out-degree), for tests and logs.
int informed_by(const Links& links, int n, int i);

}  // namespace swarm::pso
