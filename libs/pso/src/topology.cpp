#include "swarm/pso/topology.hpp"

namespace swarm::pso {

Links full_links(int n) {
  Links links;
  links.informants_of.assign(static_cast<std::size_t>(n), Mask::first(n));
  return links;
}

Links ring_links(int n) {
  Links links;
  links.informants_of.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    Mask& m = links.informants_of[static_cast<std::size_t>(k)];
    m.set(k);
    m.set((k + n - 1) % n);
    m.set((k + 1) % n);
  }
  return links;
}

Links random_links(int n, int k, Rng& rng) {
  Links links;
  draw_random_links(n, k, rng, links);
  return links;
}

void draw_random_links(int n, int k, Rng& rng, Links& links) {
  links.informants_of.assign(static_cast<std::size_t>(n), Mask{});
  for (int i = 0; i < n; ++i) {
    links.informants_of[static_cast<std::size_t>(i)].set(i);
    for (int draw = 0; draw < k; ++draw) links.informants_of[rng.below(n)].set(i);
  }
}

Links make_links(Topology t, int n, int k, Rng& rng) {
  switch (t) {
    case Topology::kFull:
      return full_links(n);
    case Topology::kRing:
      return ring_links(n);
    case Topology::kAdaptiveRandom:
      return random_links(n, k, rng);
  }
  return full_links(n);
}

int informed_by(const Links& links, int n, int i) {
  int count = 0;
  for (int k = 0; k < n; ++k)
    count += links.informants_of[static_cast<std::size_t>(k)].test(i) ? 1 : 0;
  return count;
}

}  // namespace swarm::pso
