#include "swarm/launch/supervisor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "swarm/service/launcher_watch.hpp"

extern char** environ;

namespace swarm::launch {

std::filesystem::path own_bin_dir() {
  std::error_code ec;
  auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path(".") : self.parent_path();
}

namespace {

// `fd` as `target`, kept open across exec (dup2 onto itself would keep the close-on-exec flag).
void onto(int fd, int target) {
  if (fd == target) {
    ::fcntl(fd, F_SETFD, 0);
  } else {
    ::dup2(fd, target);
  }
}

// The child's side of spawn(), up to exec: async-signal-safe calls only.
[[noreturn]] void in_child(pid_t launcher, int null_in, int log_out, char* const* args,
                           char* const* env) {
  // Its own process group, so a Ctrl-C at the terminal reaches the launcher only, and the
  // launcher stops the children in order.
  ::setpgid(0, 0);
  // SIGTERM when the launcher dies, however it dies (SIGKILL included), set before exec so that
  // every program gets it, helpers such as fast-discovery-server too. The kernel sends it when the
  // forking thread ends: spawn() runs on the launcher's main thread, which lives as long as the
  // launcher. Should the launcher already be gone, no signal would ever come: stop now.
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != launcher) ::_exit(127);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  onto(null_in, 0);
  onto(log_out, 1);
  onto(log_out, 2);
  ::execve(args[0], args, env);
  ::_exit(127);  // the log says nothing; the launcher reports exit code 127
}

}  // namespace

Supervisor::~Supervisor() { stop_all(std::chrono::milliseconds(3000)); }

pid_t Supervisor::spawn(const ChildSpec& spec, int start_number) const {
  std::vector<std::string> argv{spec.program.string()};
  argv.insert(argv.end(), spec.args.begin(), spec.args.end());
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  std::vector<std::string> ours = extra_env_;
  // The child stops when this process dies, however it dies (swarm::service::stop_with_launcher).
  ours.push_back(std::string(swarm::service::kLauncherPidEnv) + "=" + std::to_string(getpid()));
  // A first start knows there is nothing of this run to resume (the optimizer skips its look).
  ours.push_back(std::string(swarm::service::kStartNumberEnv) + "=" + std::to_string(start_number));
  // The launcher's variables replace the inherited ones of the same name (getenv takes the first
  // of two, so an inherited SWARM_SECURE=0 would otherwise win over a secured run's).
  const auto name_of = [](const std::string& entry) { return entry.substr(0, entry.find('=')); };
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    const std::string entry(*e);
    if (std::none_of(ours.begin(), ours.end(),
                     [&](const std::string& o) { return name_of(o) == name_of(entry); }))
      env_strings.push_back(entry);
  }
  env_strings.insert(env_strings.end(), ours.begin(), ours.end());
  std::vector<char*> env;
  for (auto& e : env_strings) env.push_back(e.data());
  env.push_back(nullptr);

  // Opened before the fork: between fork and exec only async-signal-safe calls are allowed (DDS
  // threads of this process may hold any lock at the moment of the fork).
  const int null_in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const int log_out =
      ::open(spec.log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (null_in < 0 || log_out < 0) {
    if (null_in >= 0) ::close(null_in);
    if (log_out >= 0) ::close(log_out);
    throw std::runtime_error("cannot open the log of " + spec.role + ": " + spec.log_file.string());
  }
  const pid_t launcher = getpid();
  const pid_t pid = ::fork();
  if (pid == 0) in_child(launcher, null_in, log_out, args.data(), env.data());
  ::close(null_in);
  ::close(log_out);
  if (pid < 0) throw std::runtime_error("cannot start " + spec.program.string());
  return pid;
}

void Supervisor::start(const ChildSpec& spec) {
  Child c;
  c.spec = spec;
  c.pid = spawn(spec, 0);
  c.alive = true;
  children_.push_back(std::move(c));
}

std::vector<Supervisor::Event> Supervisor::poll() {
  std::vector<Event> events;
  for (auto& c : children_) {
    if (!c.alive) continue;
    int status = 0;
    if (waitpid(c.pid, &status, WNOHANG) != c.pid) continue;
    c.alive = false;
    Event e{c.spec.role, WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status), false, false};
    if (c.spec.restart && c.restarts < c.spec.max_restarts) {
      ++c.restarts;
      c.pid = spawn(c.spec, c.restarts);
      c.alive = true;
      e.restarted = true;
    } else {
      e.gave_up = true;
    }
    events.push_back(e);
  }
  return events;
}

bool Supervisor::running(const std::string& role) const {
  for (const auto& c : children_) {
    if (c.spec.role == role) return c.alive;
  }
  return false;
}

pid_t Supervisor::pid(const std::string& role) const {
  for (const auto& c : children_) {
    if (c.spec.role == role && c.alive) return c.pid;
  }
  return -1;
}

std::vector<int> Supervisor::terminate(const std::vector<Child*>& children,
                                       std::chrono::milliseconds grace) {
  std::vector<int> codes(children.size(), 0);
  std::vector<std::size_t> left;
  for (std::size_t i = 0; i < children.size(); ++i) {
    ::kill(children[i]->pid, SIGTERM);
    left.push_back(i);
  }
  const auto code_of = [](int status) {
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  };
  const auto end = std::chrono::steady_clock::now() + grace;
  while (!left.empty()) {
    for (auto it = left.begin(); it != left.end();) {
      int status = 0;
      Child& c = *children[*it];
      if (waitpid(c.pid, &status, WNOHANG) == c.pid) {
        c.alive = false;
        codes[*it] = code_of(status);
        it = left.erase(it);
      } else {
        ++it;
      }
    }
    if (left.empty()) break;
    if (std::chrono::steady_clock::now() >= end) {
      for (const auto i : left) {
        int status = 0;
        ::kill(children[i]->pid, SIGKILL);
        waitpid(children[i]->pid, &status, 0);
        children[i]->alive = false;
        codes[i] = code_of(status);
      }
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return codes;
}

int Supervisor::stop(const std::string& role, std::chrono::milliseconds grace) {
  for (auto& c : children_) {
    if (c.spec.role == role && c.alive) return terminate({&c}, grace).front();
  }
  return 0;
}

void Supervisor::stop_together(const std::vector<std::string>& roles,
                               std::chrono::milliseconds grace) {
  std::vector<Child*> stopping;
  for (auto& c : children_) {
    if (c.alive && std::find(roles.begin(), roles.end(), c.spec.role) != roles.end()) {
      stopping.push_back(&c);
    }
  }
  terminate(stopping, grace);
}

void Supervisor::stop_all(std::chrono::milliseconds grace) {
  for (auto it = children_.rbegin(); it != children_.rend(); ++it) {
    if (it->alive) stop(it->spec.role, grace);
  }
}

}  // namespace swarm::launch
