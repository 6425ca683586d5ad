// run_seed, now written over the shared SplitMix64, gives the seeds it gave before: the values
// below came from the original two-round formula, so every Monte-Carlo set keeps its runs.
#include <gtest/gtest.h>

#include <cstdint>

#include "swarm/pso/random.hpp"

namespace {

TEST(RunSeed, KeepsTheSeedsOfTheOriginalFormula) {
  struct Case {
    std::uint64_t set_seed, run, seed;
  };
  const Case cases[] = {{0ull, 0ull, 0xf5dd724ff3b8a536ull},
                        {1ull, 0ull, 0x88ce4b48a6765bfcull},
                        {1ull, 1ull, 0x2f54bb1b877443eeull},
                        {42ull, 7ull, 0x49ec6812312f6333ull},
                        {18446744073709551615ull, 3ull, 0xf7ffb7ecea483728ull}};
  for (const auto& c : cases) {
    EXPECT_EQ(swarm::pso::run_seed(c.set_seed, c.run), c.seed) << c.set_seed << ", " << c.run;
  }
}

}  // namespace
