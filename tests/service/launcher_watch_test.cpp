// No service outlives its launcher (swarm/service/launcher_watch.hpp), not even one whose stop
// hangs: the kernel's SIGTERM starts the orderly stop, and the watcher ends the process when that
// stop takes longer than kOrderlyStopBound.
#include "swarm/service/launcher_watch.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

namespace {

using namespace std::chrono_literals;

/// True while `pid` runs (a zombie nobody reaped counts as gone).
bool running(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return false;
  const auto close = text.rfind(')');
  return close != std::string::npos && close + 2 < text.size() && text[close + 2] != 'Z';
}

TEST(LauncherWatch, AServiceThatIgnoresSigtermIsEndedWithin2sOfItsLaunchersDeath) {
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t launcher = ::fork();
  ASSERT_GE(launcher, 0);
  if (launcher == 0) {
    const pid_t service = ::fork();
    if (service == 0) {
      ::setenv(swarm::service::kLauncherPidEnv, std::to_string(::getppid()).c_str(), 1);
      swarm::service::stop_with_launcher();
      ::signal(SIGTERM, SIG_IGN);  // a stop that never comes
      const pid_t self = ::getpid();
      (void)!::write(ready[1], &self, sizeof self);
      for (;;) ::pause();
    }
    for (;;) ::pause();  // the launcher, until the test kills it
  }
  pid_t service = -1;
  ASSERT_EQ(::read(ready[0], &service, sizeof service), static_cast<ssize_t>(sizeof service));
  ::close(ready[0]);
  ::close(ready[1]);
  ASSERT_TRUE(running(service));
  ::kill(launcher, SIGKILL);
  int status = 0;
  ::waitpid(launcher, &status, 0);
  const auto killed = std::chrono::steady_clock::now();
  while (running(service) && std::chrono::steady_clock::now() - killed < 5s) {
    std::this_thread::sleep_for(10ms);
  }
  const auto took = std::chrono::duration_cast<std::chrono::milliseconds>(
      std::chrono::steady_clock::now() - killed);
  const bool outlived = running(service);
  if (outlived) ::kill(service, SIGKILL);  // leave nothing behind
  EXPECT_FALSE(outlived) << "the service outlived its launcher by 5 s";
  EXPECT_LT(took.count(), 2000);
  EXPECT_GE(took, swarm::service::kOrderlyStopBound) << "the orderly stop got its time";
  std::printf("a service that ignores SIGTERM ended %lld ms after its launcher's SIGKILL\n",
              static_cast<long long>(took.count()));
}

// The kernel sends the parent-death signal when the thread that forked the service ends, and
// hands the service to another thread of the launcher while one is left: getppid() then still
// names the launcher. A launcher killed with SIGKILL loses its threads one by one, so a service
// that asked only getppid() sometimes took the kernel's SIGTERM for an ordered stop (the recorder
// closed at once, before the gateway's last statuses came).
TEST(LauncherWatch, TheLauncherCountsAsGoneOnceItsForkingThreadHasEnded) {
  int report[2], armed[2];
  ASSERT_EQ(::pipe(report), 0);
  ASSERT_EQ(::pipe(armed), 0);
  const pid_t launcher = ::fork();
  ASSERT_GE(launcher, 0);
  if (launcher == 0) {
    std::thread([] {
      for (;;) ::pause();  // keeps the launcher alive after its main thread ends
    }).detach();
    const pid_t service = ::fork();
    if (service == 0) {
      sigset_t term;
      sigemptyset(&term);
      sigaddset(&term, SIGTERM);
      ::sigprocmask(SIG_BLOCK, &term, nullptr);
      const pid_t parent = ::getppid();
      ::setenv(swarm::service::kLauncherPidEnv, std::to_string(parent).c_str(), 1);
      swarm::service::stop_with_launcher();
      (void)!::write(armed[1], "a", 1);  // the parent-death signal is set: the launcher may go
      int sig = 0;
      ::sigwait(&term, &sig);  // the parent-death signal
      const char gone = swarm::service::launcher_gone() ? 'y' : 'n';
      const char parent_same = ::getppid() == parent ? 's' : 'o';
      const char out[2] = {gone, parent_same};
      (void)!::write(report[1], out, sizeof out);
      ::_exit(0);
    }
    char a = 0;
    (void)!::read(armed[0], &a, 1);
    // The forking (main) thread ends alone, as the first of a killed launcher's threads may: the
    // raw exit of one thread, without unwinding through the test framework.
    ::syscall(SYS_exit, 0);
  }
  char got[2] = {0, 0};
  ASSERT_EQ(::read(report[0], got, sizeof got), static_cast<ssize_t>(sizeof got));
  for (int fd : {report[0], report[1], armed[0], armed[1]}) ::close(fd);
  ::kill(launcher, SIGKILL);
  ::waitpid(launcher, nullptr, 0);
  EXPECT_EQ(got[1], 's') << "the service was not handed to the launcher's other thread";
  EXPECT_EQ(got[0], 'y') << "the parent-death signal came, but the launcher did not count as gone";
}

TEST(LauncherWatch, AProgramStartedByHandHasNoLauncher) {
  ::unsetenv(swarm::service::kLauncherPidEnv);
  swarm::service::stop_with_launcher();
  EXPECT_FALSE(swarm::service::launcher_gone());
}

}  // namespace
