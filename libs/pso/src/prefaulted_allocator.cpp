#include "swarm/pso/prefaulted_allocator.hpp"

#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace swarm::pso::detail {

#if defined(__linux__)
void* map_populated(std::size_t bytes) {
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE,
                 -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  return p;
}
void unmap_populated(void* p, std::size_t bytes) noexcept { munmap(p, bytes); }
#else
void* map_populated(std::size_t) { throw std::bad_alloc(); }
void unmap_populated(void*, std::size_t) noexcept {}
#endif

}  // namespace swarm::pso::detail
