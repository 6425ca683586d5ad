// The project's own random mappings (swarm/core/random.hpp): SplitMix64 against its published
// reference outputs, the uniform ranges at their extreme draws, Box-Muller against its formula
// and in distribution.
#include "swarm/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

using swarm::core::splitmix64;

/// An engine that returns a fixed sequence of words, to pin the mappings at chosen draws.
struct ScriptedRng {
  std::vector<std::uint64_t> words;
  std::size_t next = 0;
  std::uint64_t operator()() { return words.at(next++); }
};

TEST(SplitMix64, MatchesTheReferenceGeneratorSeededWithZero) {
  // SplitMix64 seeded with 0 (Vigna's splitmix64.c): the state advances by the golden gamma and
  // each output is the finaliser of the new state; splitmix64(state) is one such step.
  std::uint64_t state = 0;
  EXPECT_EQ(splitmix64(state), 0xe220a8397b1dcdafull);
  state += 0x9e3779b97f4a7c15ull;
  EXPECT_EQ(splitmix64(state), 0x6e789e6aa1b965f4ull);
  state += 0x9e3779b97f4a7c15ull;
  EXPECT_EQ(splitmix64(state), 0x06c45d188009454full);
  static_assert(splitmix64(0) == 0xe220a8397b1dcdafull, "usable in constant expressions");
}

TEST(Uniform, HalfOpenAndOpenLowRangesAtTheExtremeDraws) {
  ScriptedRng rng{{0, ~0ull, 0, ~0ull}};
  EXPECT_EQ(swarm::core::uniform01(rng), 0.0);
  EXPECT_LT(swarm::core::uniform01(rng), 1.0);
  EXPECT_EQ(swarm::core::uniform01_open_low(rng), 0x1.0p-53);
  EXPECT_EQ(swarm::core::uniform01_open_low(rng), 1.0);
}

TEST(StandardNormal, IsBoxMullerOfTwoOpenLowUniforms) {
  const std::uint64_t a = 0x4000000000000000ull, b = 0x2000000000000000ull;  // u ~ 1/4, 1/8
  ScriptedRng rng{{a, b, a, b}};
  const double u1 = ((a >> 11) + 1.0) * 0x1.0p-53, u2 = ((b >> 11) + 1.0) * 0x1.0p-53;
  const double r = std::sqrt(-2.0 * std::log(u1)), t = 2.0 * M_PI * u2;
  const auto [x, y] = swarm::core::standard_normal_pair(rng);
  EXPECT_DOUBLE_EQ(x, r * std::cos(t));
  EXPECT_DOUBLE_EQ(y, r * std::sin(t));
  EXPECT_EQ(swarm::core::standard_normal(rng), x);  // the first of the pair, two draws
  EXPECT_EQ(rng.next, 4u);
}

TEST(StandardNormal, HasZeroMeanAndUnitVarianceAndTheSameStreamForTheSameSeed) {
  std::mt19937_64 rng(7), again(7);
  const int n = 200000;
  double sum = 0.0, squares = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = swarm::core::standard_normal(rng);
    ASSERT_EQ(v, swarm::core::standard_normal(again));
    sum += v;
    squares += v * v;
  }
  const double mean = sum / n, variance = squares / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.01);      // standard error 1/sqrt(n) = 0.0022
  EXPECT_NEAR(variance, 1.0, 0.02);  // standard error sqrt(2/n) = 0.0032
}

}  // namespace
