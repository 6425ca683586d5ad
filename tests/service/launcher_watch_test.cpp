// No service outlives its launcher (swarm/service/launcher_watch.hpp), not even one whose stop
// hangs: the kernel's SIGTERM starts the orderly stop, and the watcher ends the process when that
// stop takes longer than kOrderlyStopBound.
#include "swarm/service/launcher_watch.hpp"

#include <gtest/gtest.h>
#include <signal.h>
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

TEST(LauncherWatch, AProgramStartedByHandHasNoLauncher) {
  ::unsetenv(swarm::service::kLauncherPidEnv);
  swarm::service::stop_with_launcher();
  EXPECT_FALSE(swarm::service::launcher_gone());
}

}  // namespace
