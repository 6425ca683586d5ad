#include "swarm/pso/topology.hpp"

namespace swarm::pso {
namespace {
Mask bit(int i) { return Mask{1} << i; }
}  // namespace

Links full_links(int n) {
  Links links;
  const Mask all = n >= 64 ? ~Mask{0} : bit(n) - 1;
  for (int k = 0; k < n; ++k) links.informants_of[k] = all;
  return links;
}

Links ring_links(int n) {
  Links links;
  for (int k = 0; k < n; ++k) {
    links.informants_of[k] = bit(k) | bit((k + n - 1) % n) | bit((k + 1) % n);
  }
  return links;
}

Links random_links(int n, int k, Rng& rng) {
  Links links;
  draw_random_links(n, k, rng, links);
  return links;
}

void draw_random_links(int n, int k, Rng& rng, Links& links) {
  for (int i = 0; i < n; ++i) links.informants_of[i] = 0;
  for (int i = 0; i < n; ++i) {
    links.informants_of[i] |= bit(i);
    for (int draw = 0; draw < k; ++draw) links.informants_of[rng.below(n)] |= bit(i);
  }
}

Links make_links(Topology t, int n, int k, Rng& rng) {
  switch (t) {
    case Topology::full:
      return full_links(n);
    case Topology::ring:
      return ring_links(n);
    case Topology::adaptive_random:
      return random_links(n, k, rng);
  }
  return full_links(n);
}

int informed_by(const Links& links, int n, int i) {
  int count = 0;
  for (int k = 0; k < n; ++k) count += (links.informants_of[k] >> i & 1u) ? 1 : 0;
  return count;
}

}  // namespace swarm::pso
