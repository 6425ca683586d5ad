#include "swarm/recorder/terminal_keys.hpp"

#include <poll.h>
#include <unistd.h>

#include <thread>

namespace swarm::recorder {

TerminalKeys::TerminalKeys() {
  if (!isatty(STDIN_FILENO) || tcgetattr(STDIN_FILENO, &saved_) != 0) return;
  termios raw = saved_;
  raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));  // keys one by one, unseen; ^C works
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  active_ = tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
}

TerminalKeys::~TerminalKeys() {
  if (active_) tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
}

std::optional<char> TerminalKeys::next(std::chrono::milliseconds timeout) {
  if (!active_) {
    std::this_thread::sleep_for(timeout);
    return std::nullopt;
  }
  pollfd in{STDIN_FILENO, POLLIN, 0};
  if (poll(&in, 1, static_cast<int>(timeout.count())) <= 0 || !(in.revents & POLLIN)) {
    return std::nullopt;
  }
  char c = 0;
  if (read(STDIN_FILENO, &c, 1) != 1) return std::nullopt;
  return c;
}

}  // namespace swarm::recorder
