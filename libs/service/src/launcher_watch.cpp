#include "swarm/service/launcher_watch.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace swarm::service {

void stop_with_launcher() {
  const char* value = std::getenv(kLauncherPidEnv);
  if (!value || !*value) return;
  char* end = nullptr;
  const long launcher = std::strtol(value, &end, 10);
  if (*end != '\0' || launcher <= 1) return;
  // Our children (a service's own helpers) must not mistake us for their launcher.
  unsetenv(kLauncherPidEnv);
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  // The launcher may have died between our fork and the prctl: then no signal would ever come.
  if (getppid() != static_cast<pid_t>(launcher)) raise(SIGTERM);
}

std::optional<int> launcher_start_number() {
  const char* value = std::getenv(kStartNumberEnv);
  if (!value || !*value) return std::nullopt;
  char* end = nullptr;
  const long n = std::strtol(value, &end, 10);
  if (*end != '\0' || n < 0 || n > 1000000) return std::nullopt;
  return static_cast<int>(n);
}

}  // namespace swarm::service
