#pragma once
// An allocator for the Gaussian-process model's large arrays (its Cholesky factor and V, several
// MB each): a large block is mapped with its pages already present, in one system call, instead
// of taking one page fault per 4 KB as the model fills it. A fault cost 13.6 us on the CI
// machine (a populated page 1.1 us), which added 0.2-0.5 ms to every iteration at 1000 samples.
// Small blocks, and systems without mmap, use the default allocator.
#include <cstddef>
#include <memory>

namespace swarm::pso {

namespace detail {
#if defined(__linux__)
constexpr bool kCanPrefault = true;
#else
constexpr bool kCanPrefault = false;
#endif
/// Blocks of at least this many bytes are mapped populated (where the system can).
constexpr bool prefaulted(std::size_t bytes) {
  return kCanPrefault && bytes >= (std::size_t{1} << 20);
}
/// A populated anonymous mapping of `bytes`; throws std::bad_alloc when there is none.
void* map_populated(std::size_t bytes);
void unmap_populated(void* p, std::size_t bytes) noexcept;
}  // namespace detail

template <class T>
struct PrefaultedAllocator {
  using value_type = T;
  PrefaultedAllocator() = default;
  template <class U>
  PrefaultedAllocator(const PrefaultedAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (detail::prefaulted(n * sizeof(T))) {
      return static_cast<T*>(detail::map_populated(n * sizeof(T)));
    }
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (detail::prefaulted(n * sizeof(T))) {
      detail::unmap_populated(p, n * sizeof(T));
    } else {
      std::allocator<T>().deallocate(p, n);
    }
  }
  friend bool operator==(const PrefaultedAllocator&, const PrefaultedAllocator&) { return true; }
  friend bool operator!=(const PrefaultedAllocator&, const PrefaultedAllocator&) { return false; }
};

}  // namespace swarm::pso
