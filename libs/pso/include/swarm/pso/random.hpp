#pragma once
// The engine's random numbers: wyrand (Wang Yi's generator: a Weyl sequence mixed by one 64x64->128
// bit multiply), with the project's own distributions, so a seed means the same run on every
// compiler and standard library.
// Not std::mt19937_64, the project's usual choice: its 312-word state costs about a microsecond
// to seed and to twist, which was a quarter of a whole 5-robot Monte-Carlo run, and the
// benchmark against pagmo needs every cycle. wyrand has a one-word state (free to seed per run,
// trivial to snapshot), a period of 2^64 (a run draws a few thousand numbers) and passes
// BigCrush and PractRand.
#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace swarm::pso {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) { this->seed(seed); }
  void seed(std::uint64_t s) { state_ = s; }
  /// The next 64 random bits.
  std::uint64_t next() {
    state_ += 0xa0761d6478bd642full;
    return mix(state_, state_ ^ 0xe7037ed1a0b428dbull);
  }

  /// Uniform in [0, 1) with 53 random bits.
  /// (Converted through int64: the value fits, and a signed conversion is one instruction where
  /// an unsigned one is a branchy sequence.)
  double u01() { return static_cast<double>(static_cast<std::int64_t>(next() >> 11)) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * u01(); }
  /// Uniform integer in [0, n), n >= 1 (modulo; the bias for n <= 64 is below 2^-58).
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  /// Uniform point of the unit disc by rejection from the square (no trigonometry, exact).
  Eigen::Vector2d unit_disc() {
    for (;;) {
      const double a = 2.0 * u01() - 1.0;
      const double b = 2.0 * u01() - 1.0;
      if (a * a + b * b <= 1.0) return {a, b};
    }
  }

  /// The generator's one-word state (state() as a number), for code that runs several
  /// generators side by side; seed(word()) continues the same stream.
  std::uint64_t word() const { return state_; }

  /// The generator's full state as text ("wyrand " and a 16-digit hex word) and back.
  std::string state() const;
  /// Returns false (and leaves the state alone) when `text` is not a valid state.
  bool set_state(const std::string& text);

 private:
  /// High word xor low word of the 128-bit product a * b.
  static std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
#if defined(__x86_64__) && defined(__GNUC__)
    // One mulq. Written as unsigned __int128, GCC 12 passes both halves of the product through
    // the stack when several draws are in flight (as in the velocity update): a store and a load
    // per half and draw, about a fifth of the engine's instructions. Same value.
    std::uint64_t lo = a, hi;
    __asm__("mulq %2" : "+a"(lo), "=d"(hi) : "r"(b) : "cc");
    return hi ^ lo;
#else
    __extension__ using u128 = unsigned __int128;
    const u128 t = static_cast<u128>(a) * b;
    return static_cast<std::uint64_t>(t >> 64) ^ static_cast<std::uint64_t>(t);
#endif
  }

  std::uint64_t state_ = 0;
};

/// Seed of run `run` of a set seeded with `set_seed` (SplitMix64 of both): runs are independent
/// of each other and of the order or thread they are run in.
std::uint64_t run_seed(std::uint64_t set_seed, std::uint64_t run);

}  // namespace swarm::pso
