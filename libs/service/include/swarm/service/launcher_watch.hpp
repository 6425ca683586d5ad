#pragma once
// No service outlives the launcher that started it. swarm-launch puts its pid in the environment
// of every child (kLauncherPidEnv); a child asks the kernel for SIGTERM when that parent dies, by
// any signal, SIGKILL included, and then stops the way it stops on Ctrl-C: the gateway halts every
// robot before it exits, and the recorder closes its file. Without this, a killed launcher left
// every service running (they are in process groups of their own), and a lab's gateway would
// have kept driving robots.
#include <chrono>
#include <optional>

namespace swarm::service {

/// The variable swarm-launch sets in its children's environment: its own pid.
inline constexpr const char* kLauncherPidEnv = "SWARM_LAUNCHER_PID";

/// When kLauncherPidEnv is set and names this process's parent: SIGTERM on the parent's death.
/// When it is set but the parent is already gone (it died before this line ran): SIGTERM now.
/// Also a bound on that stop: a watcher thread notices the launcher's death (within 100 ms) and,
/// should the process still be running kOrderlyStopBound later (a stop that hangs, a SIGTERM
/// ignored), ends it with exit code 1, so no service outlives its launcher by more than 2 s.
/// Does nothing for a program started by hand. Called by guarded_main, so every program gets it.
void stop_with_launcher();

/// How long a service whose launcher died may take for its orderly stop before it is ended.
inline constexpr std::chrono::milliseconds kOrderlyStopBound{1500};

/// True when this process was started by swarm-launch (stop_with_launcher saw kLauncherPidEnv)
/// and that launcher is dying or gone: it is no longer our parent, or its main thread has exited
/// (the kernel sends the parent-death signal when the forking thread ends, and until the
/// launcher's last thread is gone we belong to another of its threads, so getppid() alone still
/// names it). The SIGTERM then came from the kernel, not from the launcher's ordered stop. Then
/// nobody stops the services one after another, so each does its last duties itself (the gateway
/// halts its robots and says so, the recorder waits a moment for those last messages before it
/// closes its file).
bool launcher_gone();

/// The variable swarm-launch also sets: how many times it has started this service before in
/// this run (0 the first time, 1 after the first restart, ...).
inline constexpr const char* kStartNumberEnv = "SWARM_START_NUMBER";

/// kStartNumberEnv's value, or nothing for a program started by hand (or a bad value).
std::optional<int> launcher_start_number();

/// The variable swarm-launch also sets: how many readers of the swarm state the run has that must
/// see it from its first iteration (every host's launcher and the recorder). The state is
/// kept-last-one transient local, so a reader matched after the first iterations only gets the
/// latest: the optimizer waits (bounded) for this many before it starts.
inline constexpr const char* kStateReadersEnv = "SWARM_STATE_READERS";

/// kStateReadersEnv's value, or nothing for a program started by hand (or a bad value).
std::optional<int> launcher_state_readers();

}  // namespace swarm::service
