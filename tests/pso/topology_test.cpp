// Informant counts of each topology, and the adaptive random topology's redraw rule.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "drive.hpp"

namespace swarm::pso {
namespace {

int count_informants(const Links& l, int k) {
  return l.informants_of[static_cast<std::size_t>(k)].count();
}

TEST(Topology, FullEveryoneInformsEveryone) {
  const Links l = full_links(12);
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(count_informants(l, k), 12);
    EXPECT_EQ(informed_by(l, 12, k), 12);
  }
}

TEST(Topology, RingThreeInformantsNeighboursAndSelf) {
  const Links l = ring_links(12);
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(count_informants(l, k), 3);
    EXPECT_EQ(informed_by(l, 12, k), 3);
    EXPECT_TRUE(l.informants_of[k].test(k));
    EXPECT_TRUE(l.informants_of[k].test((k + 1) % 12));
    EXPECT_TRUE(l.informants_of[k].test((k + 11) % 12));
  }
  EXPECT_EQ(count_informants(ring_links(2), 0), 2);
  EXPECT_EQ(count_informants(ring_links(1), 0), 1);
}

TEST(Topology, SwarmsBeyondOneWordOfParticles) {
  const int n = kMaxSwarmSize;
  const Links full = full_links(n);
  EXPECT_EQ(count_informants(full, n - 1), n);
  const Links ring = ring_links(n);
  EXPECT_TRUE(ring.informants_of[0].test(n - 1));
  EXPECT_TRUE(ring.informants_of[64].test(63));
  EXPECT_TRUE(ring.informants_of[64].test(65));
  EXPECT_EQ(informed_by(ring, n, 100), 3);
  Mask m = Mask::first(130);
  EXPECT_EQ(m.count(), 130);
  m.reset(64);
  std::vector<int> members;
  m.without(Mask::first(127)).for_each([&](int k) { members.push_back(k); });
  EXPECT_EQ(members, (std::vector<int>{127, 128, 129}));
}

TEST(Topology, AdaptiveRandomInformsItselfAndAtMostKOthers) {
  for (int k_links : {3, 6, 12}) {
    Rng rng(static_cast<std::uint64_t>(k_links));
    const int n = 12;
    double total = 0.0;
    const int draws = 20000;
    for (int t = 0; t < draws; ++t) {
      const Links l = random_links(n, k_links, rng);
      for (int i = 0; i < n; ++i) {
        EXPECT_TRUE(l.informants_of[i].test(i));  // informs itself
        const int out = informed_by(l, n, i);
        ASSERT_GE(out, 1);
        ASSERT_LE(out, k_links + 1);
        total += out;
      }
    }
    // K draws with replacement out of n: expected distinct others (n-1)(1 - (1 - 1/n)^K).
    const double expected = 1.0 + (n - 1) * (1.0 - std::pow(1.0 - 1.0 / n, k_links));
    EXPECT_NEAR(total / (draws * n), expected, 0.01 * expected) << "K = " << k_links;
  }
}

TEST(Topology, AdaptiveRandomRedrawnOnlyAfterAnIterationWithoutImprovement) {
  Params p = Params::spso(Variant::kSpso2011, Topology::kAdaptiveRandom);
  Engine e(p, Box{{0, 0}, {5000, 5000}}, 17);
  auto links_of = [&e] {
    std::vector<Mask> m;
    for (int k = 0; k < e.size(); ++k) m.push_back(e.informants_of(k));
    return m;
  };
  testing::step(e, [](const Eigen::Vector2d&) { return 10.0; });  // initial: Gbest from +inf
  const auto after_first = links_of();
  int counter = 0;  // strictly improving costs: Gbest improves every iteration
  testing::step(e, [&counter](const Eigen::Vector2d&) { return 5.0 - ++counter; });
  EXPECT_EQ(links_of(), after_first);
  std::set<std::vector<Mask>> seen{after_first};
  for (int i = 0; i < 5; ++i) {  // no improvement: a new draw each time
    testing::step(e, [](const Eigen::Vector2d&) { return 100.0; });
    seen.insert(links_of());
  }
  EXPECT_GE(seen.size(), 5u);
}

}  // namespace
}  // namespace swarm::pso
