// PrefaultedAllocator: large blocks come from populated mappings, small ones from the default
// allocator; either way a vector holds what was written through growth, copies and moves.
#include "swarm/pso/prefaulted_allocator.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace swarm::pso {
namespace {

using Doubles = std::vector<double, PrefaultedAllocator<double>>;

TEST(PrefaultedAllocator, LargeAndSmallBlocksKeepTheirContentsThroughGrowthAndCopies) {
  EXPECT_TRUE(detail::prefaulted(std::size_t{1} << 20) || !detail::kCanPrefault);
  EXPECT_FALSE(detail::prefaulted(1000));
  Doubles v;
  v.reserve(100);                                         // small: the default allocator
  for (int i = 0; i < 400000; ++i) v.push_back(i * 0.5);  // grows past 1 MB: mapped blocks
  ASSERT_EQ(v.size(), 400000u);
  for (int i = 0; i < 400000; i += 997) ASSERT_EQ(v[static_cast<std::size_t>(i)], i * 0.5);
  const Doubles copy = v;
  EXPECT_EQ(copy, v);
  Doubles moved = std::move(v);
  EXPECT_EQ(moved, copy);
  moved.clear();
  moved.shrink_to_fit();  // a mapped block given back, then a small one
  moved.push_back(1.0);
  EXPECT_EQ(moved.front(), 1.0);
}

}  // namespace
}  // namespace swarm::pso
