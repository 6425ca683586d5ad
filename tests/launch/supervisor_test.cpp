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

// stop_together signals every child first and only then waits: all three have their SIGTERM
// before the first of them (each takes 300 ms to stop) is gone. Stopped one by one, each "term"
// line would follow the previous child's "exit".
TEST(Supervisor, StopsSeveralRolesTogetherNotOneAfterAnother) {
  swarm::test::TempDir dir;
  const auto events = dir.file("events.txt");
  swarm::launch::Supervisor supervisor({});
  std::vector<std::string> roles;
  for (const char* role : {"a", "b", "c"}) {
    swarm::launch::ChildSpec spec;
    spec.role = role;
    spec.program = "/bin/sh";
    spec.args = {"-c", std::string("trap 'echo term >> ") + events + "; sleep 0.3; echo exit >> " +
                           events + "; exit 0' TERM; echo up >> " + events +
                           "; while true; do sleep 0.02; done"};
    spec.log_file = dir.file(std::string(role) + ".log");
    supervisor.start(spec);
    roles.push_back(role);
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (swarm::test::read_file(events) != "up\nup\nup\n" && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(swarm::test::read_file(events), "up\nup\nup\n");
  supervisor.stop_together(roles, std::chrono::seconds(5));
  EXPECT_EQ(swarm::test::read_file(events), "up\nup\nup\nterm\nterm\nterm\nexit\nexit\nexit\n");
  for (const auto& r : roles) EXPECT_FALSE(supervisor.running(r)) << r;
}
