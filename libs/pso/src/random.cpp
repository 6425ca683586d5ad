#include "swarm/pso/random.hpp"

#include <cstdio>

#include "swarm/core/random.hpp"

namespace swarm::pso {

namespace {
constexpr const char* kStatePrefix = "wyrand ";
}  // namespace

std::string Rng::state() const {
  char word[17];
  std::snprintf(word, sizeof word, "%016llx", static_cast<unsigned long long>(state_));
  return kStatePrefix + std::string(word);
}

bool Rng::set_state(const std::string& text) {
  const std::string prefix = kStatePrefix;
  if (text.size() != prefix.size() + 16 || text.compare(0, prefix.size(), prefix) != 0) {
    return false;
  }
  std::uint64_t w = 0;
  for (std::size_t j = prefix.size(); j < text.size(); ++j) {
    const char c = text[j];
    int digit;
    if (c >= '0' && c <= '9') {
      digit = c - '0';
    } else if (c >= 'a' && c <= 'f') {
      digit = c - 'a' + 10;
    } else {
      return false;
    }
    w = (w << 4) | static_cast<std::uint64_t>(digit);
  }
  state_ = w;
  return true;
}

std::uint64_t run_seed(std::uint64_t set_seed, std::uint64_t run) {
  // Two rounds of SplitMix64 over a combination of both, so consecutive runs get unrelated seeds
  // and (seed, run) and (seed + 1, run - golden) do not collide trivially. The offset is the
  // original formula's constant less SplitMix64's increment (unsigned, wraps by design).
  constexpr std::uint64_t kOffset = 0x632BE59BD9B4E019ull - 0x9E3779B97F4A7C15ull;
  return core::splitmix64(core::splitmix64(set_seed * 0x9E3779B97F4A7C15ull + run + kOffset));
}

}  // namespace swarm::pso
