// The supervisor's children learn from their environment whether this is their first start in the
// run (SWARM_START_NUMBER 0) or a restart (1, 2, ...): the optimizer looks for a swarm state to
// resume from only after a restart. A real child process (a shell) writes what it was given.
#include "swarm/launch/supervisor.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "support/process.hpp"

namespace {

TEST(Supervisor, TellsEachStartItsNumberFirstZeroThenOnePerRestart) {
  swarm::test::TempDir dir;
  const auto seen = dir.file("starts.txt");
  swarm::launch::ChildSpec spec;
  spec.role = "counter";
  spec.program = "/bin/sh";
  spec.args = {"-c", "echo \"$SWARM_START_NUMBER\" >> " + seen + "; exit 3"};
  spec.log_file = dir.file("counter.log");
  spec.restart = true;
  spec.max_restarts = 2;
  swarm::launch::Supervisor supervisor({});
  supervisor.start(spec);
  int gave_up = 0, restarted = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (gave_up == 0 && std::chrono::steady_clock::now() < end) {
    for (const auto& e : supervisor.poll()) {
      EXPECT_EQ(e.exit_code, 3);
      restarted += e.restarted ? 1 : 0;
      gave_up += e.gave_up ? 1 : 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(restarted, 2);
  EXPECT_EQ(gave_up, 1);
  EXPECT_EQ(swarm::test::read_file(seen), "0\n1\n2\n");
}

}  // namespace
