#pragma once
// The engine's random numbers: std::mt19937_64 (its output sequence is fixed by the C++ standard)
// with the project's own distributions, so a seed means the same run on every standard library.
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>

namespace swarm::pso {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) : gen_(seed) {}
  void seed(std::uint64_t s) { gen_.seed(s); }

  /// Uniform in [0, 1) with 53 random bits.
  double u01() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * u01(); }
  /// Uniform integer in [0, n), n >= 1 (modulo; the bias for n <= 64 is below 2^-58).
  int below(int n) { return static_cast<int>(gen_() % static_cast<std::uint64_t>(n)); }
  /// Uniform point of the unit disc by rejection from the square (no trigonometry, exact).
  Eigen::Vector2d unit_disc() {
    for (;;) {
      const double a = 2.0 * u01() - 1.0;
      const double b = 2.0 * u01() - 1.0;
      if (a * a + b * b <= 1.0) return {a, b};
    }
  }

  /// The generator's full state as text (the standard's operator<< format) and back.
  std::string state() const;
  /// Returns false (and leaves the state alone) when `text` is not a valid state.
  bool set_state(const std::string& text);

 private:
  std::mt19937_64 gen_;
};

/// Seed of run `run` of a set seeded with `set_seed` (SplitMix64 of both): runs are independent
/// of each other and of the order or thread they are run in.
std::uint64_t run_seed(std::uint64_t set_seed, std::uint64_t run);

}  // namespace swarm::pso
