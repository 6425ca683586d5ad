#pragma once
// Child processes of a run: started with their configuration, output to a log file each, stopped
// with SIGTERM (SIGKILL after a grace period), restarted when the launch file says so.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace swarm::launch {

struct ChildSpec {
  std::string role;
  std::filesystem::path program;
  std::vector<std::string> args;
  std::filesystem::path log_file;
  bool restart = false;
  int max_restarts = 3;
};

class Supervisor {
 public:
  explicit Supervisor(std::vector<std::string> extra_env) : extra_env_(std::move(extra_env)) {}
  ~Supervisor();  ///< stops whatever still runs
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  /// Starts a child; throws std::runtime_error naming the program if it cannot be started.
  void start(const ChildSpec& spec);

  struct Event {
    std::string role;
    int exit_code;   ///< exit status, or -signal
    bool restarted;  ///< it was started again
    bool gave_up;    ///< it died and will not be restarted
  };
  /// Reaps children that ended since the last call; restarts those allowed to.
  std::vector<Event> poll();

  bool running(const std::string& role) const;
  pid_t pid(const std::string& role) const;
  /// SIGTERM to one role's child and wait up to `grace`, then SIGKILL. Returns its exit code.
  int stop(const std::string& role, std::chrono::milliseconds grace);
  /// SIGTERM to the children of all these roles at once, then waits for them together (up to
  /// `grace`, then SIGKILL): services that do not depend on each other's stopping stop in
  /// parallel instead of one after another.
  void stop_together(const std::vector<std::string>& roles, std::chrono::milliseconds grace);
  /// Stops every child in reverse start order.
  void stop_all(std::chrono::milliseconds grace);

 private:
  struct Child {
    ChildSpec spec;
    pid_t pid = -1;
    int restarts = 0;
    bool alive = false;
  };
  pid_t spawn(const ChildSpec& spec, int start_number) const;
  /// SIGTERM to each child, then reaps them together; SIGKILL to those left after `grace`.
  /// Their exit codes (or -signal), in order.
  std::vector<int> terminate(const std::vector<Child*>& children, std::chrono::milliseconds grace);
  std::vector<std::string> extra_env_;
  std::vector<Child> children_;
};

/// The folder holding this executable (where the other swarm-* programs are).
std::filesystem::path own_bin_dir();

}  // namespace swarm::launch
