#pragma once
// The one rule for a test's DDS domain. Every DDS test runs in a process of its own (each gtest
// case is its own ctest test) and ctest runs two at once. A domain derived from the pid alone
// met its neighbour's about once in 99 pairs (two pids equal modulo 99): a DomainClaim test then
// found another test's swarm-launch on "its" domain. So each domain is claimed: an flock on a
// file of one folder per user, held until the test process ends (the kernel releases it even on
// a crash), starting from the pid-derived domain and taking the next free one. Domains 1-99 stay
// clear of 100-199, where swarm-launch picks its own domains when none is given, and keep every
// RTPS port (7400 + 250 * domain + ...) below Linux's ephemeral range (32768 and up), which other
// tests' sockets draw from. Domain 0 stays the by-hand runs'.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <map>
#include <mutex>
#include <string>

namespace swarm::test {

/// This test process's domain; `k` > 0 gives further domains for a test that needs several at
/// once or one after another (a loop over seeds). The same `k` gives the same domain for the
/// process's life; different `k` never share one.
inline int test_domain(int k = 0) {
  static std::mutex mutex;
  static std::map<int, int> claimed;  // k -> domain, its lock held (the descriptor left open)
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = claimed.find(k); it != claimed.end()) return it->second;
  const int start = static_cast<int>((getpid() + 37 * k) % 99);
  const std::string folder = "/tmp/swarm-test-domains-" + std::to_string(getuid());
  ::mkdir(folder.c_str(), 0700);  // EEXIST is fine
  for (int i = 0; i < 99; ++i) {
    const int domain = 1 + (start + i) % 99;
    const std::string file = folder + "/" + std::to_string(domain) + ".lock";
    const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
    if (fd < 0) break;
    // Per open file: a second claim in this process (another k) conflicts like another process's.
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return claimed[k] = domain;
    ::close(fd);
  }
  return claimed[k] = 1 + start;  // no lock folder, or all 99 taken: the old rule
}

}  // namespace swarm::test
