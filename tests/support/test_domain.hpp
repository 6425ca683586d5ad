#pragma once
// The one rule for a test's DDS domain. Every DDS test runs in a process of its own (each gtest
// case is its own ctest test) and ctest runs two at once, so a domain derived from the pid keeps
// neighbours apart. One helper for all: the per-file ranges it replaces overlapped one another
// (140 + pid % 40 met 150 + pid % 40), and some lay in 100-199, where swarm-launch picks its own
// domains when none is given. Domains 1-99 also keep every RTPS port (7400 + 250 * domain + ...)
// below Linux's ephemeral range (32768 and up), which other tests' sockets draw from. Domain 0
// stays the by-hand runs'.
#include <unistd.h>

namespace swarm::test {

/// This test process's domain; `k` > 0 gives further domains for a test that needs several at
/// once or one after another (a loop over seeds).
inline int test_domain(int k = 0) { return 1 + static_cast<int>((getpid() + 37 * k) % 99); }

}  // namespace swarm::test
