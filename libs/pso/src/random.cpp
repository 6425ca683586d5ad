#include "swarm/pso/random.hpp"

#include <sstream>

namespace swarm::pso {

std::string Rng::state() const {
  std::ostringstream out;
  out << gen_;
  return out.str();
}

bool Rng::set_state(const std::string& text) {
  std::istringstream in(text);
  std::mt19937_64 candidate;
  in >> candidate;
  if (in.fail()) return false;
  in >> std::ws;
  if (!in.eof()) return false;  // trailing garbage: not a state we wrote
  gen_ = candidate;
  return true;
}

std::uint64_t run_seed(std::uint64_t set_seed, std::uint64_t run) {
  // SplitMix64 finaliser over a combination of both; consecutive runs get unrelated seeds.
  std::uint64_t z = set_seed * 0x9E3779B97F4A7C15ull + run + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  // A second round so that (seed, run) and (seed + 1, run - golden) do not collide trivially.
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace swarm::pso
