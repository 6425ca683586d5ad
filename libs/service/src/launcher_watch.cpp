#include "swarm/service/launcher_watch.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

namespace swarm::service {
namespace {

/// An environment variable's value as a whole decimal number, or nothing (unset, empty, other).
std::optional<long> env_number(const char* name) {
  const char* value = std::getenv(name);
  if (!value || !*value) return std::nullopt;
  char* end = nullptr;
  const long n = std::strtol(value, &end, 10);
  if (*end != '\0') return std::nullopt;
  return n;
}

/// The launcher's pid as stop_with_launcher found it (0: not started by swarm-launch).
pid_t started_by = 0;

}  // namespace

void stop_with_launcher() {
  const auto launcher = env_number(kLauncherPidEnv);
  if (!launcher || *launcher <= 1) return;
  // Our children (a service's own helpers) must not mistake us for their launcher.
  unsetenv(kLauncherPidEnv);
  started_by = static_cast<pid_t>(*launcher);
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  // The launcher may have died between our fork and the prctl: then no signal would ever come.
  if (getppid() != started_by) raise(SIGTERM);
  // The orderly stop the SIGTERM starts gets kOrderlyStopBound, no more: with nobody left to
  // SIGKILL a service whose stop hangs, it would otherwise outlive its launcher for good.
  std::thread([] {
    while (getppid() == started_by) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::this_thread::sleep_for(kOrderlyStopBound);
    static const char message[] =
        "launcher gone and this service's stop did not end in time: exiting\n";
    (void)!::write(2, message, sizeof message - 1);
    std::_Exit(1);
  }).detach();
}

namespace {

/// The state letter of /proc/<pid>/stat ('R', 'S', 'Z', ...), or 0 when there is no such process.
char process_state(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return 0;
  const auto close = text.rfind(')');  // the command name may hold spaces and parentheses
  return close != std::string::npos && close + 2 < text.size() ? text[close + 2] : 0;
}

}  // namespace

bool launcher_gone() {
  if (started_by == 0) return false;
  if (getppid() != started_by) return true;
  const char state = process_state(started_by);
  return state == 0 || state == 'Z' || state == 'X';
}

std::optional<int> launcher_start_number() {
  const auto n = env_number(kStartNumberEnv);
  if (!n || *n < 0 || *n > 1000000) return std::nullopt;
  return static_cast<int>(*n);
}

std::optional<int> launcher_state_readers() {
  const auto n = env_number(kStateReadersEnv);
  if (!n || *n < 1 || *n > 1000) return std::nullopt;
  return static_cast<int>(*n);
}

}  // namespace swarm::service
