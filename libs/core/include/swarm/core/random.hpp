#pragma once
// The project's own mappings from raw 64-bit random words to numbers: SplitMix64 to derive seeds,
// uniforms from the top 53 bits, normals by Box-Muller. They are defined here and not taken from
// <random>'s distributions, whose algorithms differ between standard libraries, so that a seed
// gives the same run on every build. `Rng` is any engine whose operator() returns 64 random bits
// (std::mt19937_64 in this project).
#include <cmath>
#include <cstdint>
#include <utility>

namespace swarm::core {

/// SplitMix64 (Steele, Lea, Flood 2014): one step of the generator from state x, i.e. the
/// finaliser applied to x + golden gamma. Mixes seeds so that neighbouring inputs give unrelated
/// outputs.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// Uniform in [0, 1): the top 53 bits of one draw.
template <typename Rng>
double uniform01(Rng& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Uniform in (0, 1]: never 0, so the logarithm in Box-Muller is finite.
template <typename Rng>
double uniform01_open_low(Rng& rng) {
  return (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53;
}

/// Two independent standard normal numbers by Box-Muller from two draws in (0, 1]:
/// r = sqrt(-2 ln u1), t = 2 pi u2, (r cos t, r sin t).
template <typename Rng>
std::pair<double, double> standard_normal_pair(Rng& rng) {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  const double r = std::sqrt(-2.0 * std::log(uniform01_open_low(rng)));
  const double t = kTwoPi * uniform01_open_low(rng);
  return {r * std::cos(t), r * std::sin(t)};
}

/// One standard normal number: the first of a Box-Muller pair (two draws; the second number is
/// dropped, so each call consumes the same number of draws).
template <typename Rng>
double standard_normal(Rng& rng) {
  return standard_normal_pair(rng).first;
}

}  // namespace swarm::core
