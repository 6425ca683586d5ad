// Steering a replay: swarm-recorder replay --hold of a recorded search, paused, moved to an
// iteration, sped up, switched to source stamps from a page's WebSocket through the dashboard,
// and from the keys of the terminal it runs in (a pseudo-terminal). What it says on
// rt/swarm/replay/status must follow each command.
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <mutex>

#include "dashboard/dashboard_client.hpp"
#include "swarm/dds/endpoints.hpp"
#include "system/system_support.hpp"

namespace {

using namespace std::chrono_literals;
using swarm::test::ChildProcess;

/// The newest replay status on the test's domain.
class StatusWatch {
 public:
  explicit StatusWatch(int domain)
      : participant_(options(domain)),
        reader_(
            participant_, swarm::dds::topics::kReplayStatus,
            [this](const swarm::msg::ReplayStatus& s, const eprosima::fastdds::dds::SampleInfo&) {
              std::lock_guard<std::mutex> lock(mutex_);
              latest_ = s;
            }) {}
  /// Waits until the newest status satisfies `ok`; returns it (or the last seen) and whether it
  /// did.
  std::pair<swarm::msg::ReplayStatus, bool> until(
      const std::function<bool(const swarm::msg::ReplayStatus&)>& ok,
      std::chrono::seconds timeout = 15s) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    swarm::msg::ReplayStatus s;
    while (std::chrono::steady_clock::now() < end) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (latest_) s = *latest_;
        if (latest_ && ok(*latest_)) return {s, true};
      }
      std::this_thread::sleep_for(20ms);
    }
    return {s, false};
  }

 private:
  static swarm::dds::ParticipantOptions options(int domain) {
    swarm::dds::ParticipantOptions o;
    o.domain_id = domain;
    o.name = "replay-watch";
    return o;
  }
  swarm::dds::Participant participant_;
  std::mutex mutex_;
  std::optional<swarm::msg::ReplayStatus> latest_;
  swarm::dds::Reader<swarm::msg::ReplayStatus> reader_;
};

std::string recorded_search(swarm::test::TempDir& dir) {
  const auto run = swarm::test::run_launch(dir, swarm::test::default_launch(), 97);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return run.result.value("recording", "");
}

TEST(ReplaySteering, APagesCommandsThroughTheDashboardPauseSeekRateAndTimeBase) {
  swarm::test::TempDir dir;
  const auto recording = recorded_search(dir);
  ASSERT_FALSE(recording.empty());
  const int domain = swarm::test::test_domain();
  swarm::test::DashboardProcess dashboard(domain, dir.file("dashboard"));
  StatusWatch status(domain);
  ChildProcess replay({swarm::test::bin("swarm-recorder"), "replay", recording, "--hold", "--speed",
                       "0.5", "--domain", std::to_string(domain)},
                      {}, dir.file("replay"));
  auto [first, playing] = status.until([](const auto& s) { return s.position() > 0; });
  ASSERT_TRUE(playing) << replay.err();
  EXPECT_FALSE(first.paused());
  EXPECT_GT(first.iterations(), 5u);
  const auto iterations = first.iterations();

  swarm::test::WsClient page(dashboard.port(), "/ws",
                             "http://127.0.0.1:" + std::to_string(dashboard.port()));
  ASSERT_EQ(page.handshake_status, 101);
  auto send = [&](const std::string& command, double value) {
    ASSERT_TRUE(page.write_text(
        nlohmann::json{{"t", "replay"}, {"command", command}, {"value", value}}.dump()));
  };
  send("pause", 0);
  auto [paused, ok1] = status.until([](const auto& s) { return s.paused(); });
  ASSERT_TRUE(ok1) << replay.err() << dashboard.process().err();
  const auto held_at = paused.position();
  std::this_thread::sleep_for(700ms);
  EXPECT_EQ(status.until([](const auto&) { return true; }).first.position(), held_at);

  send("seek", 4);
  auto [sought, ok2] = status.until([](const auto& s) { return s.iteration() == 4; });
  EXPECT_TRUE(ok2) << sought.iteration();
  EXPECT_TRUE(sought.paused());
  send("step", -1);
  EXPECT_TRUE(status.until([](const auto& s) { return s.iteration() == 3; }).second);

  send("time_base", 1);
  EXPECT_TRUE(status.until([](const auto& s) { return s.time_base() == "source"; }).second);
  send("rate", 0);
  send("resume", 0);
  auto [end, ok3] = status.until([](const auto& s) { return s.finished(); });
  EXPECT_TRUE(ok3) << end.position() << "/" << end.messages();
  EXPECT_EQ(end.rate(), 0.0);
  EXPECT_EQ(end.iteration(), iterations - 1);
  EXPECT_TRUE(replay.running()) << "--hold keeps the replay at its end";
  EXPECT_EQ(swarm::test::stats(dashboard.port())["replay_commands"].get<int>(), 6);

  // A command that is not one closes that page's connection, and the replay does not care.
  swarm::test::WsClient bad(dashboard.port(), "/ws",
                            "http://127.0.0.1:" + std::to_string(dashboard.port()));
  ASSERT_TRUE(bad.write_text(R"({"t":"replay","command":"<script>","value":1})"));
  EXPECT_TRUE(bad.closed_by_server());
  replay.signal(SIGINT);
  EXPECT_EQ(replay.wait(15s), 0) << replay.err();
}

TEST(ReplaySteering, KeysInTheTerminalPauseSeekAndQuit) {
  swarm::test::TempDir dir;
  const auto recording = recorded_search(dir);
  ASSERT_FALSE(recording.empty());
  const int domain = swarm::test::test_domain();
  StatusWatch status(domain);
  int terminal = -1;
  const std::string program = swarm::test::bin("swarm-recorder");
  const std::string domain_text = std::to_string(domain);
  const pid_t pid = forkpty(&terminal, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(program.c_str(), program.c_str(), "replay", recording.c_str(), "--hold", "--speed", "0.5",
          "--domain", domain_text.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  auto type = [&](const std::string& keys) {
    ASSERT_EQ(write(terminal, keys.data(), keys.size()), static_cast<ssize_t>(keys.size()));
  };
  ASSERT_TRUE(status.until([](const auto& s) { return s.position() > 0; }).second);
  type(" ");
  EXPECT_TRUE(status.until([](const auto& s) { return s.paused(); }).second);
  type("5\n");
  EXPECT_TRUE(status.until([](const auto& s) { return s.iteration() == 5; }).second);
  type("+");
  EXPECT_TRUE(status.until([](const auto& s) { return s.rate() == 1.0; }).second);
  type("t");
  EXPECT_TRUE(status.until([](const auto& s) { return s.time_base() == "source"; }).second);
  type("q");
  int wstatus = 0;
  pid_t done = 0;
  for (int i = 0; i < 300 && done == 0; ++i) {
    done = waitpid(pid, &wstatus, WNOHANG);
    if (done == 0) std::this_thread::sleep_for(50ms);
  }
  if (done == 0) kill(pid, SIGKILL), waitpid(pid, &wstatus, 0);
  EXPECT_EQ(done, pid) << "q did not stop the replay";
  EXPECT_TRUE(WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0) << wstatus;
  close(terminal);
}

// Options out of range are refused before the recording is opened: one line naming the option and
// the value, exit 2.
TEST(ReplaySteering, BadOptionsAreOneLineNamingTheOptionAndValue) {
  swarm::test::TempDir dir;
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"--speed", "-1"}, "--speed: must be >= 0 (got -1"},
      {{"--wait-for-subscribers", "-2"},
       "--wait-for-subscribers: must be 0 to 3600 seconds (got -2"},
      {{"--wait-for-subscribers", "nan"}, "--wait-for-subscribers: must be 0 to 3600 seconds"},
  };
  for (const auto& [args, expected] : cases) {
    std::vector<std::string> argv{swarm::test::bin("swarm-recorder"), "replay",
                                  dir.file("none.sqlite")};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildProcess p(argv, {}, dir.file("bad"));
    EXPECT_EQ(p.wait(10s), 2) << args.front() << ": " << p.err();
    const std::string err = p.err();
    EXPECT_NE(err.find(expected), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
}

}  // namespace
