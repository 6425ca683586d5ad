#pragma once
// A set of particles of one swarm (bit k: particle k), for swarms up to kMaxSwarmSize. Fixed
// width, so a mask is a plain value without allocations (the engine tests and updates masks on
// every tell); the operations touch every word, which at 1024 particles is 16 words.
#include <array>
#include <cstdint>

#include "swarm/pso/params.hpp"

namespace swarm::pso {

class Mask {
 public:
  static constexpr int kWords = (kMaxSwarmSize + 63) / 64;

  constexpr Mask() = default;
  /// {k}
  static Mask single(int k) {
    Mask m;
    m.set(k);
    return m;
  }
  /// {0, 1, ..., n - 1}
  static Mask first(int n) {
    Mask m;
    for (int w = 0; w < kWords; ++w) {
      const int bits = n - 64 * w;
      m.w_[static_cast<std::size_t>(w)] = bits >= 64  ? ~std::uint64_t{0}
                                          : bits <= 0 ? 0
                                                      : (std::uint64_t{1} << bits) - 1;
    }
    return m;
  }

  bool test(int k) const { return (word_of(k) >> (k & 63) & 1u) != 0; }
  void set(int k) { word_of(k) |= std::uint64_t{1} << (k & 63); }
  void reset(int k) { word_of(k) &= ~(std::uint64_t{1} << (k & 63)); }
  bool none() const {
    std::uint64_t any = 0;
    for (auto w : w_) any |= w;
    return any == 0;
  }
  bool any() const { return !none(); }
  int count() const {
    int c = 0;
    for (auto w : w_) c += __builtin_popcountll(w);
    return c;
  }
  /// Calls f(k) for every member k in increasing order.
  template <class F>
  void for_each(F&& f) const {
    for (int i = 0; i < kWords; ++i) {
      for (std::uint64_t m = w_[static_cast<std::size_t>(i)]; m != 0; m &= m - 1) {
        f(64 * i + __builtin_ctzll(m));
      }
    }
  }
  /// Word i (particles 64 i to 64 i + 63), for snapshots and 64-particle fast paths.
  std::uint64_t word(int i) const { return w_[static_cast<std::size_t>(i)]; }
  void set_word(int i, std::uint64_t bits) { w_[static_cast<std::size_t>(i)] = bits; }

  Mask& operator|=(const Mask& o) {
    for (int i = 0; i < kWords; ++i)
      w_[static_cast<std::size_t>(i)] |= o.w_[static_cast<std::size_t>(i)];
    return *this;
  }
  Mask& operator&=(const Mask& o) {
    for (int i = 0; i < kWords; ++i)
      w_[static_cast<std::size_t>(i)] &= o.w_[static_cast<std::size_t>(i)];
    return *this;
  }
  /// This set without the members of o.
  Mask without(const Mask& o) const {
    Mask m = *this;
    for (int i = 0; i < kWords; ++i)
      m.w_[static_cast<std::size_t>(i)] &= ~o.w_[static_cast<std::size_t>(i)];
    return m;
  }
  friend Mask operator&(Mask a, const Mask& b) { return a &= b; }
  friend Mask operator|(Mask a, const Mask& b) { return a |= b; }
  friend bool operator==(const Mask& a, const Mask& b) { return a.w_ == b.w_; }
  friend bool operator!=(const Mask& a, const Mask& b) { return !(a == b); }
  friend bool operator<(const Mask& a, const Mask& b) { return a.w_ < b.w_; }

 private:
  std::uint64_t& word_of(int k) { return w_[static_cast<std::size_t>(k >> 6)]; }
  const std::uint64_t& word_of(int k) const { return w_[static_cast<std::size_t>(k >> 6)]; }

  std::array<std::uint64_t, kWords> w_{};
};

}  // namespace swarm::pso
