#pragma once
// Keys typed in the terminal a replay runs in, one at a time (no Enter, no echo) while it runs:
// the terminal's mode is restored when this goes (RAII), and nothing changes when stdin is not
// a terminal (a replay started from a script or a test reads no keys).
#include <termios.h>

#include <chrono>
#include <optional>

namespace swarm::recorder {

class TerminalKeys {
 public:
  TerminalKeys();
  ~TerminalKeys();
  TerminalKeys(const TerminalKeys&) = delete;
  TerminalKeys& operator=(const TerminalKeys&) = delete;

  bool active() const { return active_; }
  /// The next key typed, waiting at most `timeout`; nothing when none came (or not a terminal).
  std::optional<char> next(std::chrono::milliseconds timeout);

 private:
  bool active_ = false;
  termios saved_{};
};

}  // namespace swarm::recorder
